"""The examples in the module's docstrings run and print what they say."""

from __future__ import annotations

import doctest

import pytest

import afala

DOCUMENTED = [
    afala,
    afala.localize,
    afala.Tracker,
    afala.check,
    afala.check_many,
    afala.simulate,
    afala.sweep_shard,
]


@pytest.mark.parametrize("obj", DOCUMENTED, ids=lambda o: getattr(o, "__name__", "afala"))
def test_docstring_examples(obj):
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(verbose=False)
    test = parser.get_doctest(obj.__doc__ or "", {}, obj.__name__, None, 0)
    assert test.examples, f"{obj.__name__} has no example"
    runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0

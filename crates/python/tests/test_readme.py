"""The README's Python example runs as written."""

from __future__ import annotations

import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[3] / "README.md"


def test_readme_python_example_runs(capsys):
    text = README.read_text()
    section = text[text.index("## Python") :]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(code, str(README), "exec"), {})
    out = capsys.readouterr().out
    assert "verdict" in out and out.startswith("100 ")


PACKAGE_README = pathlib.Path(__file__).resolve().parents[1] / "README.md"


def test_package_readme_examples_run(capsys):
    blocks = re.findall(r"```python\n(.*?)```", PACKAGE_README.read_text(), re.S)
    assert len(blocks) >= 2
    scope: dict = {}
    for code in blocks:
        exec(compile(code, str(PACKAGE_README), "exec"), scope)
    assert "0 altitudes" in capsys.readouterr().out

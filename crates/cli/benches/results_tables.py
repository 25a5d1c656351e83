#!/usr/bin/env python3
"""The tables of docs/results.md from the CSVs `afala sweep` writes.

    crates/cli/benches/results_tables.py tables   docs/figures/fig5.csv ... > tables.md
    crates/cli/benches/results_tables.py accuracy docs/figures/fig5.csv ... > accuracy.md

`tables`: per figure and panel, each method's localized % / mean error /
flips / gross errors (the paper's metrics), and the totals per method.
`accuracy`: per figure and point, `afala`'s fraction, flips, the paper's
mean error, the RMS error after the rigid fit of all localized nodes, the
CRLB, the median and worst per-network RMS/CRLB, and nodes beyond r/2
after the fit.
"""
import csv
import sys
from collections import OrderedDict

METHODS = ["afala", "afala-grid", "tla", "sela", "robust-quad"]
XNAME = {"5": "δ", "6": "δ", "7": "n", "8": "d_max"}


def num(v):
    """Mean error in the style of the tables: 3 decimals below 10, else 1."""
    if v in ("", None):
        return "–"
    f = float(v)
    return f"{f:.3f}" if f < 10 else f"{f:.1f}"


def fmt(v, digits=3):
    return "–" if v in ("", None) else f"{float(v):.{digits}f}"


def panel_title(panel, triangle):
    p = panel.replace("=", " = ") + ", " if panel else ""
    return f"**{p}{triangle} triangle**"


def load(path):
    return list(csv.DictReader(open(path)))


def tables(paths):
    for path in paths:
        rows = load(path)
        fig = rows[0]["figure"]
        print(f"### Fig. {fig} tables (100 instances per point)\n")
        groups = OrderedDict()
        for r in rows:
            groups.setdefault((r["panel"], r["triangle"]), OrderedDict()).setdefault(r["x"], {})[r["method"]] = r
        for (panel, triangle), points in groups.items():
            print()
            print(f"{panel_title(panel, triangle)} — localized % / mean error (units) / flips (total over instances) / gross errors (total)\n")
            print(f"| {XNAME[fig]} | " + " | ".join(METHODS) + " |")
            print("|---|" + "---|" * len(METHODS))
            for x, by_method in points.items():
                cells = []
                for m in METHODS:
                    r = by_method.get(m)
                    if r is None:
                        cells.append("–")
                        continue
                    cell = f"{100 * float(r['fraction']):.1f} / {num(r['mean_error'])} / {r['flips']} / {r['gross']}"
                    if int(r["failed"]) > 0:
                        cell += f" ({r['failed']} no △)"
                    cells.append(cell)
                print(f"| {x} | " + " | ".join(cells) + " |")
        print(f"\n**Fig. {fig} totals over all points**\n")
        print("| method | flips | gross | localized non-initial nodes | mean localized % | method time (s, summed wall time of its runs) |")
        print("|---|---|---|---|---|---|")
        for m in METHODS:
            rs = [r for r in rows if r["method"] == m]
            if not rs:
                continue
            flips = sum(int(r["flips"]) for r in rs)
            gross = sum(int(r["gross"]) for r in rs)
            evaluated = sum(int(r["evaluated"]) for r in rs)
            frac = 100 * sum(float(r["fraction"]) for r in rs) / len(rs)
            secs = sum(float(r["method_seconds"]) for r in rs)
            print(f"| {m} | {flips} | {gross} | {evaluated} | {frac:.1f} | {secs:.1f} |")
        print()


def accuracy(paths, method="afala"):
    for path in paths:
        rows = [r for r in load(path) if r["method"] == method]
        if not rows:
            continue
        fig = rows[0]["figure"]
        print(f"### Fig. {fig}: `{method}` against the Cramér–Rao bound\n")
        print(f"![Fig. {fig} RMS/CRLB](figures/fig{fig}_rms_over_crlb.svg)\n")
        print(f"| panel | triangle | {XNAME[fig]} | localized | flips | mean error (paper) | RMS after fit | CRLB | RMS/CRLB median | worst | > r/2 after fit |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(
                f"| {r['panel'] or '–'} | {r['triangle']} | {r['x']} | {fmt(r['fraction'])} | {r['flips']} | "
                f"{fmt(r['mean_error'])} | {fmt(r['rms_fit'])} | {fmt(r['crlb'])} | "
                f"{fmt(r['ratio_median'])} | {fmt(r['ratio_worst'], 2)} | {r['gross_fit']} |"
            )
        print()


def main(argv):
    if len(argv) < 2 or argv[0] not in ("tables", "accuracy"):
        sys.exit(__doc__)
    (tables if argv[0] == "tables" else accuracy)(argv[1:])


if __name__ == "__main__":
    main(sys.argv[1:])

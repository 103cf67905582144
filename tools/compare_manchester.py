#!/usr/bin/env python3
"""compare_manchester.py -- compare two `wheelrail manchester` output folders.

usage: compare_manchester.py BEFORE_DIR AFTER_DIR [-v]

For a change that must not move the results (a speed-up, a refactoring):
run `wheelrail manchester --runs 0 --no-plot -o DIR` before and after and
compare.  For every CSV file present in both, and every numeric cell, prints
per file
  rel         the largest |a - b| / max(|a|, |b|) over the cells whose value
              is at least 1e-6 of its column's largest |value| (near-zero
              cells, e.g. a roll of 1e-12 mrad, would dominate otherwise),
  col-scaled  the largest |a - b| / (the column's largest |value|),
and the cell where each occurs with -v.  Text cells that differ and files
with different row counts are reported.  Exit status 0; the last line is the
overall maximum.
"""
import csv
import os
import sys


def numbers(rows):
    """Column maxima of |value| over the numeric cells."""
    width = max(len(r) for r in rows)
    colmax = [0.0] * width
    for r in rows:
        for j, v in enumerate(r):
            try:
                colmax[j] = max(colmax[j], abs(float(v)))
            except ValueError:
                pass
    return colmax


def compare(path_a, path_b, verbose):
    with open(path_a, newline="") as fa, open(path_b, newline="") as fb:
        ra, rb = list(csv.reader(fa)), list(csv.reader(fb))
    if len(ra) != len(rb):
        return None, f"row count {len(ra)} vs {len(rb)}"
    hdr, colmax = ra[0], numbers(ra[1:])
    worst_rel, worst_col, where_rel, where_col, ntext = 0.0, 0.0, None, None, 0
    for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=1):
        for j, (u, v) in enumerate(zip(x, y)):
            try:
                a, b = float(u), float(v)
            except ValueError:
                ntext += u != v
                continue
            d = abs(a - b)
            if d == 0.0:
                continue
            m = max(abs(a), abs(b))
            rel = d / m if m >= 1e-6 * colmax[j] else 0.0
            col = d / colmax[j] if colmax[j] > 0.0 else rel
            name = hdr[j] if j < len(hdr) else str(j)
            if rel > worst_rel:
                worst_rel, where_rel = rel, (i, name, u, v)
            if col > worst_col:
                worst_col, where_col = col, (i, name, u, v)
    line = f"rel {worst_rel:9.2e}  col-scaled {worst_col:9.2e}"
    if verbose:
        line += f"  rel at {where_rel}  col at {where_col}"
    if ntext:
        line += f"  ({ntext} text cells differ)"
    return (worst_rel, worst_col), line


def main():
    args = [a for a in sys.argv[1:] if a != "-v"]
    if len(args) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    before, after = args
    verbose = "-v" in sys.argv[1:]
    top_rel = top_col = 0.0
    for name in sorted(f for f in os.listdir(before) if f.endswith(".csv")):
        other = os.path.join(after, name)
        if not os.path.exists(other):
            print(f"{name:48s} missing in {after}")
            continue
        worst, line = compare(os.path.join(before, name), other, verbose)
        print(f"{name:48s} {line}")
        if worst is not None:
            top_rel, top_col = max(top_rel, worst[0]), max(top_col, worst[1])
    print(f"overall: rel {top_rel:.2e}, col-scaled {top_col:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

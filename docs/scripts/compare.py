#!/usr/bin/env python3
"""Compare two `bslip scan --csv` files of the same grid cell by cell, e.g.
the default method and `--method full`:

    python3 compare.py default.csv full.csv [--list]

Prints the cells per class (walking by peaks, s = symmetric, a = asymmetric;
running; none) in each file, the cells stable only in the first, only in the
second, and stable in both with a different class or fixed point (dx or y
apart by more than 1e-7 m), with the range of max |lambda| of the cells
stable only in one. --list also prints those cells. Standard library only."""
import collections
import csv
import sys

TOL = 1e-7  # m


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def label(row):
    if row["class"] == "none":
        return "none"
    if row["class"] == "running":
        return "running"
    name = f"{row['peaks']}-peak {'sym' if row['symmetric'] == 'true' else 'asym'}"
    return name if row["class"] == "walking" else f"{name} (+running)"


def num(s):
    return float(s) if s != "" else 0.0


def main():
    args = [a for a in sys.argv[1:] if a != "--list"]
    show = "--list" in sys.argv[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    a, b = read(args[0]), read(args[1])
    if len(a) != len(b):
        sys.exit(f"not the same grid: {len(a)} and {len(b)} cells")
    count_a, count_b = collections.Counter(), collections.Counter()
    only_a, only_b, differ = [], [], []
    for x, y in zip(a, b):
        cell = (x["alpha_deg"], x["k"], x["energy"])
        if cell != (y["alpha_deg"], y["k"], y["energy"]):
            sys.exit(f"not the same grid: cell {cell} against "
                     f"{(y['alpha_deg'], y['k'], y['energy'])}")
        count_a[label(x)] += 1
        count_b[label(y)] += 1
        sa, sb = x["stable"] == "true", y["stable"] == "true"
        if sa and not sb:
            only_a.append((cell, label(x), x["max_abs_eigenvalue"]))
        elif sb and not sa:
            only_b.append((cell, label(y), y["max_abs_eigenvalue"]))
        elif sa and sb:
            dist = max(abs(num(x["dx"]) - num(y["dx"])), abs(num(x["y"]) - num(y["y"])))
            if label(x) != label(y) or dist > TOL:
                differ.append((cell, label(x), label(y), dist))

    def key(name):
        if name in ("none", "running"):
            return (0 if name == "none" else 99, name)
        return (int(name.split("-")[0]), name)

    print(f"{len(a)} cells")
    print(f"| class | {args[0]} | {args[1]} |")
    print("|---|---|---|")
    for name in sorted(set(count_a) | set(count_b), key=key):
        print(f"| {name} | {count_a[name]} | {count_b[name]} |")

    def lam(rows):
        if not rows:
            return ""
        v = [float(r[2]) for r in rows]
        return f" (max |lambda| {min(v):.4f}-{max(v):.4f})"

    print(f"stable only in the first: {len(only_a)}{lam(only_a)}")
    print(f"stable only in the second: {len(only_b)}{lam(only_b)}")
    print(f"stable in both, different class or fixed point (> {TOL:g} m): {len(differ)}")
    if show:
        for name, rows in (("only in the first", only_a), ("only in the second", only_b)):
            for (al, k, e), cls, lm in rows:
                print(f"  {name}: alpha {al}, k {k}, Es {e}: {cls}, max |lambda| {lm}")
        for (al, k, e), c1, c2, dist in differ:
            print(f"  differ: alpha {al}, k {k}, Es {e}: {c1} / {c2}, fixed points {dist:.2e} m apart")


main()

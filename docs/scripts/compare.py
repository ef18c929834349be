#!/usr/bin/env python3
"""Compare two `bslip scan --json` files of the same grid cell by cell:
python3 compare.py continuation.json full.json. Prints the cells whose class
differs and those whose fixed point differs by more than 1e-7 m."""
import collections
import json
import sys

a = json.load(open(sys.argv[1]))["cells"]
b = json.load(open(sys.argv[2]))["cells"]
assert len(a) == len(b), "not the same grid"
classes = collections.Counter()
rows = []
moved = 0
for x, y in zip(a, b):
    assert (x["alpha_deg"], x["k"], x["energy"]) == (y["alpha_deg"], y["k"], y["energy"])
    if x["class"] != y["class"]:
        classes[(x["class"]["kind"], x["found_by"], y["class"]["kind"])] += 1
        rows.append((x["alpha_deg"], x["k"], x["class"], x["max_abs_eigenvalue"], y["class"]))
    elif x["stable"] and (abs(x["y"] - y["y"]) > 1e-7 or abs((x["dx"] or 0) - (y["dx"] or 0)) > 1e-7):
        moved += 1
        rows.append((x["alpha_deg"], x["k"], "fixed point", x["dx"], x["y"], y["dx"], y["y"]))
first = collections.Counter(c["found_by"] for c in a)
print(f"cells {len(a)}; first file decided by {dict(first)}")
print(f"class differs at {sum(classes.values())} cells; fixed point differs at {moved}")
for (k1, how, k2), n in classes.items():
    print(f"  {n} cells: {k1} ({how}) in the first, {k2} in the second")
for r in rows:
    print("  ", r)

#!/usr/bin/env python3
"""The paper's claim for Es = 816 J: small-amplitude solutions (like C) for
alpha > 75 deg, k > 17 kN/m; larger ones (like A, B) below. Reads a
`bslip scan --json` of one slice on stdin; splits the stable cells at a COM
excursion of 3 cm (the histogram of excursions has a gap there)."""
import json
import sys

cells = json.load(sys.stdin)["cells"]
st = [c for c in cells if c["stable"]]
hist = {}
for c in st:
    b = int(c["vertical_excursion"] / 0.005)
    hist[b] = hist.get(b, 0) + 1
print("COM excursion histogram (5 mm bins: cells):",
      " ".join(f"{5 * b}-{5 * b + 5}mm:{n}" for b, n in sorted(hist.items())))
small = [c for c in st if c["vertical_excursion"] < 0.03]
large = [c for c in st if c["vertical_excursion"] >= 0.03]


def box(cs):
    return (f"alpha {min(c['alpha_deg'] for c in cs):g}-{max(c['alpha_deg'] for c in cs):g} deg, "
            f"k {min(c['k'] for c in cs):g}-{max(c['k'] for c in cs):g} N/m")


print(f"stable cells: {len(st)}")
print(f"small amplitude (< 3 cm): {len(small)} cells, {box(small)}, "
      f"symmetric {sum(c['symmetric'] for c in small)}; "
      f"with alpha > 75 and k > 17000: {sum(c['alpha_deg'] > 75 and c['k'] > 17000 for c in small)}")
print(f"large amplitude (>= 3 cm): {len(large)} cells, {box(large)}, "
      f"symmetric {sum(c['symmetric'] for c in large)}; "
      f"with alpha < 75 and k < 17000: {sum(c['alpha_deg'] < 75 and c['k'] < 17000 for c in large)}")

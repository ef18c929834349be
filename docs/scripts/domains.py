#!/usr/bin/env python3
"""Summarise a `bslip scan --json` on stdin per energy: stable cells by class
(peaks, s = symmetric, a = asymmetric; running), speeds (mean, min, max) and
the extent in alpha and k. Standard library only."""
import collections
import json
import sys

cells = json.load(sys.stdin)["cells"]
by_energy = collections.defaultdict(list)
for c in cells:
    by_energy[c["energy"]].append(c)
print("energy_J stable classes speed_mean speed_min speed_max alpha_deg k_N_per_m")
for energy in sorted(by_energy):
    st = [c for c in by_energy[energy] if c["stable"]]
    if not st:
        print(f"{energy:g} 0 - - - - - -")
        continue
    classes = collections.Counter(
        "running" if c["class"]["kind"] == "running"
        else f"{c['peaks']}{'s' if c['symmetric'] else 'a'}"
        for c in st
    )
    names = ",".join(f"{k}:{v}" for k, v in sorted(classes.items()))
    v = [c["speed"] for c in st]
    a = [c["alpha_deg"] for c in st]
    k = [c["k"] for c in st]
    print(f"{energy:g} {len(st)} {names} {sum(v) / len(v):.2f} {min(v):.2f} {max(v):.2f} "
          f"{min(a):g}-{max(a):g} {min(k):g}-{max(k):g}")

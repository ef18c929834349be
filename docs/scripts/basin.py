#!/usr/bin/env python3
"""Do the stable walking cells of a scan attract a small push? Reads a
`bslip scan --json` on stdin; for every stable walking cell at energy ES it
starts `bslip step` from the fixed point pushed by EPS in both coordinates
(the four diagonal pushes +-EPS, +-EPS) and iterates the map:

    python3 basin.py ES EPS < scan.json

A push is attracted when it comes back within EPS/100 of the fixed point in
at most 1000 steps, escaped when a step fails or it gets 1 cm away, and
undecided otherwise; a push that is no apex state (below the touchdown
height y_TD, say) is left out. A cell counts as attracted when all its
valid pushes are.
Prints the counts per class (peaks, s = symmetric, a = asymmetric) and the
cells that are not attracted. Set BSLIP to the binary (default
target/release/bslip). Standard library only; about a minute per 100 cells."""
import collections
import json
import os
import subprocess
import sys

BSLIP = os.environ.get("BSLIP", "target/release/bslip")


class InvalidApex(Exception):
    pass


def step(c, s):
    out = subprocess.run(
        [BSLIP, "step", "--alpha", repr(c["alpha_deg"]), "--k", repr(c["k"]),
         "--energy", repr(c["energy"]), "--dx", repr(s[0]), "--y", repr(s[1]), "--json"],
        capture_output=True, text=True)
    if out.returncode == 2:  # not an apex state: a usage error
        raise InvalidApex(out.stderr.strip())
    out.check_returncode()
    r = json.loads(out.stdout)
    return (r["step"]["next_apex"]["dx"], r["step"]["next_apex"]["y"]) if r["ok"] else None


def push(c, eps, sx, sy, steps=1000):
    star = (c["dx"], c["y"])
    s = (star[0] + sx * eps, star[1] + sy * eps)
    for i in range(steps):
        try:
            s = step(c, s)
        except InvalidApex as e:
            if i == 0:
                return "invalid"
            print(f"  a step's next apex was refused as a start: {e}", file=sys.stderr)
            return "escaped"
        if s is None:
            return "escaped"
        d = max(abs(s[0] - star[0]), abs(s[1] - star[1]))
        if d < eps / 100:
            return "attracted"
        if d > 0.01:
            return "escaped"
    return "undecided"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    energy, eps = float(sys.argv[1]), float(sys.argv[2])
    cells = [c for c in json.load(sys.stdin)["cells"]
             if c["energy"] == energy and c["stable"] and c["dx"] is not None]
    table = collections.defaultdict(collections.Counter)
    for c in cells:
        verdict = "invalid"
        for sx, sy in ((1, 1), (-1, -1), (1, -1), (-1, 1)):
            v = push(c, eps, sx, sy)
            if v == "invalid":
                continue
            verdict = v
            if v != "attracted":
                break
        name = f"{c['peaks']}{'s' if c['symmetric'] else 'a'}"
        table[name][verdict] += 1
        if verdict != "attracted":
            print(f"  {verdict}: alpha {c['alpha_deg']:g}, k {c['k']:g}: {name}, "
                  f"max |lambda| {c['max_abs_eigenvalue']:.4f}", flush=True)
    print(f"Es = {energy:g} J, push {eps:g} m: "
          "class attracted/cells (escaped, undecided, no valid push)")
    total = collections.Counter()
    for name in sorted(table, key=lambda n: (int(n[:-1]), n)):
        t = table[name]
        total.update(t)
        print(f"{name} {t['attracted']}/{sum(t.values())} "
              f"({t['escaped']}, {t['undecided']}, {t['invalid']})")
    print(f"all {total['attracted']}/{sum(total.values())} "
          f"({total['escaped']}, {total['undecided']}, {total['invalid']})")


main()

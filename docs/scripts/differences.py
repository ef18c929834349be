#!/usr/bin/env python3
"""Central-difference eigenvalues of the walking apex return map at a fixed
point, as the stability verdicts were computed before the exact Jacobian
(docs/jacobian.md): steps of +-h in dx and in y, h = 1e-4 m, retried at h/10
and h/100 when a perturbed step fails. Uses `bslip step --json` only:

    python3 differences.py ALPHA K ENERGY DX Y [H ...]

First polishes (DX, Y) by Newton on R(s) - s with central differences of
step 1e-7 m (prints the fixed point and its residual), then prints max
|lambda| of the difference Jacobian for each step H (default 1e-4 1e-5 1e-6
1e-7). Compare with `bslip fixed-points` (exact Jacobian) at the same cell.
Set BSLIP to the binary (default target/release/bslip). Standard library only."""
import cmath
import json
import os
import subprocess
import sys

BSLIP = os.environ.get("BSLIP", "target/release/bslip")


class StepFailed(Exception):
    pass


def step(params, s):
    out = subprocess.run(
        [BSLIP, "step", *params, "--dx", repr(s[0]), "--y", repr(s[1]), "--json"],
        capture_output=True, text=True)
    if out.returncode != 0:
        raise StepFailed(out.stderr.strip())
    r = json.loads(out.stdout)
    if not r["ok"]:
        raise StepFailed(r["step"]["failure"])
    a = r["step"]["next_apex"]
    return a["dx"], a["y"]


def central(params, s, h):
    j = [[0.0, 0.0], [0.0, 0.0]]
    for col in range(2):
        plus, minus = list(s), list(s)
        plus[col] += h
        minus[col] -= h
        fp, fm = step(params, plus), step(params, minus)
        for row in range(2):
            j[row][col] = (fp[row] - fm[row]) / (2 * h)
    return j


def jacobian(params, s, h):
    """The old rule: h, then h/10, then h/100 when a perturbed step fails."""
    for attempt in range(3):
        try:
            return central(params, s, h), h
        except StepFailed:
            if attempt == 2:
                raise
            h /= 10


def eigenvalues(j):
    tr, det = j[0][0] + j[1][1], j[0][0] * j[1][1] - j[0][1] * j[1][0]
    d = cmath.sqrt(tr * tr / 4 - det)
    return sorted((tr / 2 + d, tr / 2 - d), key=abs, reverse=True)


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    alpha, k, energy = sys.argv[1:4]
    s = [float(sys.argv[4]), float(sys.argv[5])]
    steps = [float(h) for h in sys.argv[6:]] or [1e-4, 1e-5, 1e-6, 1e-7]
    params = ["--alpha", alpha, "--k", k, "--energy", energy]
    for _ in range(8):
        r = step(params, s)
        f = [r[0] - s[0], r[1] - s[1]]
        if max(map(abs, f)) < 1e-12:
            break
        j, _ = jacobian(params, s, 1e-7)
        a = [[j[0][0] - 1, j[0][1]], [j[1][0], j[1][1] - 1]]
        det = a[0][0] * a[1][1] - a[0][1] * a[1][0]
        s = [s[0] - (a[1][1] * f[0] - a[0][1] * f[1]) / det,
             s[1] - (-a[1][0] * f[0] + a[0][0] * f[1]) / det]
    r = step(params, s)
    res = max(abs(r[0] - s[0]), abs(r[1] - s[1]))
    print(f"alpha {alpha}, k {k}, energy {energy}: fixed point dx = {s[0]:+.9f} m, "
          f"y = {s[1]:.9f} m, residual {res:.1e} m")
    for h in steps:
        try:
            j, used = jacobian(params, s, h)
        except StepFailed as e:
            print(f"  h = {h:g} m: a perturbed step failed ({e})")
            continue
        lam = eigenvalues(j)
        note = "" if used == h else f" (retried at h = {used:g} m)"
        print(f"  h = {h:g} m: max |lambda| = {abs(lam[0]):.4f}  "
              f"eigenvalues {lam[0]:.4f}, {lam[1]:.4f}{note}")


main()

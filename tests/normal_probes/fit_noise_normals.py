#!/usr/bin/env python3
"""Fits bumps' and dents' normals to POV-Ray's own vector noise (DNoise, read through
vturbulence(2, 0.5, 1, p) at parse time) and scalar noise (f_noise_generator): for each model
n = normalize(N + a V(p)) the best amount factor a / amount and the RMS normal error.
Measured: bumps V = DNoise(p), dents V = DNoise(p) noise(p)^3, both with factor 1.000 and an
error of 3e-6 (the probe's precision), for noise_generator 1, 2 and 3 alike.

  fit_noise_normals.py [generator]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../scripts"))
from normal_probe import normals  # noqa: E402
from povprobe import probe  # noqa: E402

gen = int(sys.argv[1]) if len(sys.argv) > 1 else 2
amount = 0.3
extra = "global_settings { noise_generator %d }" % gen
exprs = ["sdl:vturbulence(2,0.5,1,<X,Y,Z>).%s" % c for c in "xyz"]
exprs.append("f_noise_generator(x,y,z,%d)" % gen)


def fit(ns, fields):
    best = None
    for k in range(1, 4000):
        a = k / 1000 * amount
        err = 0
        for n, v in zip(ns, fields):
            m = [a * v[0], 1 + a * v[1], a * v[2]]
            length = math.sqrt(sum(t * t for t in m))
            err += sum((p - q / length) ** 2 for p, q in zip(n, m))
        if best is None or err < best[0]:
            best = (err, a)
    return best[1] / amount, math.sqrt(best[0] / len(ns) / 3)


for pattern in ("bumps", "dents"):
    rows = normals("%s %g" % (pattern, amount), size=4.0, pixels=12, center=(0.37, 0.21),
                   extra=extra)
    pts = [(x, 0.0, z) for row in rows for (x, z, n) in row]
    ns = [n for row in rows for (x, z, n) in row]
    vals = probe(exprs, pts)
    for name, power in (("DNoise", 0), ("DNoise noise", 1), ("DNoise noise^2", 2),
                        ("DNoise noise^3", 3)):
        fields = [[c * v[3] ** power for c in v[:3]] for v in vals]
        factor, rms = fit(ns, fields)
        print(f"{pattern:6s} generator {gen}  V = {name:15s} factor {factor:.3f}  rms {rms:.2e}")

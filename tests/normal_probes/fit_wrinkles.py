#!/usr/bin/env python3
"""Recovers wrinkles' perturbation: with normals measured at two amounts a1, a2 at the same
points, n ~ (a Vx, 1 + a Vy, a Vz) gives V itself; each component is then regressed on a
constant and the absolute values of ten octaves of POV-Ray's vector noise |DNoise(p 2^i)|
(read through vturbulence(2, 0.5, 1, p 2^i) at parse time).
Measured: coefficients 1, 0.5, 0.25, ... 0.002, constant 0, residual 7e-5 (x, z; y, solved less
directly, 1.5e-3): V = sum over i < 10 of |DNoise(p 2^i)| / 2^i.

  fit_wrinkles.py
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../scripts"))
from normal_probe import normals  # noqa: E402
from povprobe import probe  # noqa: E402

A1, A2, OCTAVES = 0.1, 0.2, 10


def grab(a):
    rows = normals("wrinkles %g" % a, size=4.0, pixels=10, center=(0.37, 0.21))
    return [(x, z, n) for row in rows for (x, z, n) in row]


def lstsq(X, y):
    n = len(X[0])
    A = [[sum(r[i] * r[j] for r in X) for j in range(n)] for i in range(n)]
    b = [sum(r[i] * v for r, v in zip(X, y)) for i in range(n)]
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(A[r][i]))
        A[i], A[p], b[i], b[p] = A[p], A[i], b[p], b[i]
        for r in range(n):
            if r != i:
                f = A[r][i] / A[i][i]
                for c in range(i, n):
                    A[r][c] -= f * A[i][c]
                b[r] -= f * b[i]
    return [b[i] / A[i][i] for i in range(n)]


V, pts = [], []
for (x, z, n), (_, _, m) in zip(grab(A1), grab(A2)):
    # t = n.x / n.y = a Vx / (1 + a Vy) at both amounts gives Vy, then Vx and Vz.
    t1, t2, u1 = n[0] / n[1], m[0] / m[1], n[2] / n[1]
    den = A2 * (t2 - t1)
    if abs(den) < 1e-9:
        continue
    vy = (A2 * t1 / A1 - t2) / den
    V.append((t1 / A1 + t1 * vy, vy, u1 / A1 + u1 * vy))
    pts.append((x, 0.0, z))
exprs = ["sdl:vturbulence(2,0.5,1,<X,Y,Z>*%g).%s" % (2 ** i, c)
         for i in range(OCTAVES) for c in "xyz"]
octaves = probe(exprs, pts)
for ci, c in enumerate("xyz"):
    X = [[1.0] + [abs(o[3 * i + ci]) for i in range(OCTAVES)] for o in octaves]
    y = [v[ci] for v in V]
    coef = lstsq(X, y)
    res = [yy - sum(a * b for a, b in zip(coef, row)) for row, yy in zip(X, y)]
    print(c, "constant %.4f octaves" % coef[0], " ".join("%.4f" % t for t in coef[1:]),
          "residual %.1e" % math.sqrt(sum(r * r for r in res) / len(res)))

#!/usr/bin/env python3
"""Residual per iteration of the four radiosity solvers as an SVG line plot (log scale).

Usage: radiosity_plot.py OUT.svg NAME=FILE.tsv[:SCALE] ...   (SCALE divides the iteration
numbers, so shooting's shots can be shown per N shots, one sweep's worth of work)."""
import math
import sys


def read(path):
    rows = []
    with open(path) as f:
        next(f)
        for line in f:
            k, r = line.split('\t')
            if float(r) > 0:
                rows.append((int(k), float(r)))
    return rows


def main():
    out = sys.argv[1]
    series = []
    for arg in sys.argv[2:]:
        name, spec = arg.split('=', 1)
        path, _, scale = spec.partition(':')
        s = float(scale) if scale else 1.0
        series.append((name, [(k / s, r) for k, r in read(path)]))
    W, H, L, B, T, R = 640, 400, 70, 50, 20, 150
    xmax = max(p[0] for _, pts in series for p in pts)
    ymin = min(p[1] for _, pts in series for p in pts)
    ymax = max(p[1] for _, pts in series for p in pts)
    lo, hi = math.floor(math.log10(ymin)), math.ceil(math.log10(ymax))
    def x(v): return L + (W - L - R) * v / xmax
    def y(v): return T + (H - T - B) * (hi - math.log10(v)) / (hi - lo)
    colours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd']
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           'font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    for e in range(lo, hi + 1):
        svg.append(f'<line x1="{L}" x2="{W - R}" y1="{y(10**e):.1f}" y2="{y(10**e):.1f}" '
                   'stroke="#ddd"/>')
        svg.append(f'<text x="{L - 6}" y="{y(10**e) + 4:.1f}" text-anchor="end">1e{e}</text>')
    step = max(1, round(xmax / 8))
    for t in range(0, int(xmax) + 1, step):
        svg.append(f'<text x="{x(t):.1f}" y="{H - B + 18}" text-anchor="middle">{t}</text>')
    svg.append(f'<text x="{(L + W - R) / 2}" y="{H - 8}" text-anchor="middle">iteration '
               '(shooting: shots / elements)</text>')
    svg.append(f'<text x="16" y="{(T + H - B) / 2}" transform="rotate(-90 16 {(T + H - B) / 2})" '
               'text-anchor="middle">residual</text>')
    svg.append(f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" '
               'stroke="black"/>')
    for i, (name, pts) in enumerate(series):
        c = colours[i % len(colours)]
        # Thin the long shooting series to at most 2000 points.
        keep = pts[::max(1, len(pts) // 2000)]
        path = ' '.join(f'{x(k):.1f},{y(r):.1f}' for k, r in keep)
        svg.append(f'<polyline fill="none" stroke="{c}" stroke-width="1.5" points="{path}"/>')
        svg.append(f'<line x1="{W - R + 10}" x2="{W - R + 30}" y1="{T + 20 + 20 * i}" '
                   f'y2="{T + 20 + 20 * i}" stroke="{c}" stroke-width="2"/>')
        svg.append(f'<text x="{W - R + 36}" y="{T + 24 + 20 * i}">{name}</text>')
    svg.append('</svg>')
    with open(out, 'w') as f:
        f.write('\n'.join(svg) + '\n')


main()

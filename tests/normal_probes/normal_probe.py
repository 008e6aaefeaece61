#!/usr/bin/env python3
"""Measures the shading normal POV-Ray 3.7 gives a normal { } block, pixel by pixel.

A mirror plane y = 0 (or a given object) is seen from straight above by an orthographic camera;
the sky encodes each reflected direction r in its colour (r.x, r.y, r.z -> r, g, b, linear, 16
bit), so the normal is n = normalize(r - d) with d = <0, -1, 0>. Precision about 3e-5.

The renderer is povray, or the program named by $NORMAL_PROBE_RENDERER (Strale's strale takes
the same options), so both can be compared.

Usage as a module: normals(normal_block, size=2.0, pixels=64, center=(0, 0), extra='')
returns rows (z from +size/2 down) of (x, z, (nx, ny, nz)). As a script:
  normal_probe.py 'gradient x 1' [size] [pixels]   prints x z nx ny nz per pixel.
"""
import os
import subprocess
import sys
import tempfile

SCENE = """#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ orthographic location <{cx},10,{cz}> direction <0,-1,0> right <{s},0,0> up <0,0,{s}> }}
sky_sphere {{ pigment {{ average pigment_map {{
  [1 function {{ (x+1)/2 }} color_map {{ [0 rgb 0] [1 rgb <3,0,0>] }}]
  [1 function {{ (y+1)/2 }} color_map {{ [0 rgb 0] [1 rgb <0,3,0>] }}]
  [1 function {{ (z+1)/2 }} color_map {{ [0 rgb 0] [1 rgb <0,0,3>] }}] }} }} }}
{extra}
{obj} texture {{ pigment {{ rgb 0 }} finish {{ ambient 0 diffuse 0 reflection 1 }}
  normal {{ {normal} }} }} }}
"""


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ppm import read_ppm  # noqa: E402  (the probes' one PPM reader)


def read_ppm16(path):
    """Rows (top first) of pixels [r, g, b] in [0, 1]."""
    w, h, flat = read_ppm(path)
    return [[flat[(j * w + i) * 3:(j * w + i) * 3 + 3] for i in range(w)] for j in range(h)]


def normals(normal, size=2.0, pixels=64, center=(0.0, 0.0), extra='', obj='plane { y, 0'):
    # `obj`: the object's opening without its closing brace ("plane { y, 0"); the template
    # adds the texture and closes it.
    scene = SCENE.format(cx=center[0], cz=center[1], s=size, extra=extra, obj=obj,
                         normal=normal)
    with tempfile.TemporaryDirectory() as tmp:
        pov, out = os.path.join(tmp, 'p.pov'), os.path.join(tmp, 'p.ppm')
        with open(pov, 'w') as f:
            f.write(scene)
        renderer = os.environ.get('NORMAL_PROBE_RENDERER', 'povray')
        subprocess.run([renderer, '+I' + pov, '+O' + out, '+FP16', f'+W{pixels}', f'+H{pixels}',
                        '-A', '-D', '-V', 'File_Gamma=1.0', '+L/usr/share/povray-3.7/include'],
                       check=True, capture_output=True)
        px = read_ppm16(out)
    rows = []
    for j, row in enumerate(px):
        z = center[1] + size / 2 - (j + 0.5) * size / pixels
        out_row = []
        for i, c in enumerate(row):
            x = center[0] - size / 2 + (i + 0.5) * size / pixels
            r = [2 * v - 1 for v in c]
            m = [r[0], r[1] + 1, r[2]]
            l = sum(v * v for v in m) ** 0.5
            n = tuple(v / l for v in m) if l > 0 else (0.0, 0.0, 0.0)
            out_row.append((x, z, n))
        rows.append(out_row)
    return rows


if __name__ == '__main__':
    block = sys.argv[1]
    size = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
    pixels = int(sys.argv[3]) if len(sys.argv) > 3 else 8
    for row in normals(block, size, pixels):
        for x, z, n in row:
            print(f'{x:8.4f} {z:8.4f} {n[0]:9.5f} {n[1]:9.5f} {n[2]:9.5f}')

#!/usr/bin/env python3
"""Measures POV-Ray 3.7's primary rays for a camera, to check Strale's camera rules.

Usage: scripts/sdl-camera-probe.py "location <1,1,-7> look_at 0 angle 56" [sdl_dump]

POV-Ray renders a 3x3 image from inside a huge sphere (centred on the camera) whose colour
encodes the hit direction, once per axis, with 16-bit linear output; the rays of the centre,
right-middle and top-middle pixels (image points (0,0), (1/3,0), (0,1/3)) are printed. When the
path of build-*/tests/sdl/sdl_dump is given, Strale's rays for the same camera are printed too.
The results are the expectations in tests/sdl/camera_test.cpp. Perspective cameras only.
"""
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
from ppm import read_ppm  # noqa: E402  (samples in [0, 1])

W = 3
PIXELS = [("centre", (1, 1), (0, 0)), ("right", (1, 2), (1 / 3, 0)), ("top", (0, 1), (0, 1 / 3))]


def render_axis(cam, loc, axis, work):
    pov = os.path.join(work, "probe.pov")
    with open(pov, "w") as f:
        f.write(f"""global_settings {{ assumed_gamma 1 }}
camera {{ {cam} }}
sphere {{ 0, 1e4 inverse
  pigment {{ function {{ {axis} / 1e4 * 0.5 + 0.5 }} color_map {{ [0 rgb 0] [1 rgb 1] }} }}
  finish {{ ambient 1 diffuse 0 }} translate {loc} }}
""")
    subprocess.run(["povray", "+Iprobe.pov", "+Oprobe.ppm", "+FP16", "-D", f"+W{W}", f"+H{W}",
                    "File_Gamma=1.0"], cwd=work, capture_output=True, check=True)
    _, _, px = read_ppm(os.path.join(work, "probe.ppm"))
    return [px[k * 3] * 2 - 1 for k in range(W * W)]


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def main():
    cam = sys.argv[1]
    m = re.search(r"location\s*(<[^>]*>)", cam)
    loc = m.group(1) if m else "<0,0,0>"
    with tempfile.TemporaryDirectory() as work:
        xyz = [render_axis(cam, loc, a, work) for a in "xyz"]
        for name, (r, c), _ in PIXELS:
            k = r * W + c
            print("povray", name, "%.4f %.4f %.4f" % (xyz[0][k], xyz[1][k], xyz[2][k]))
        if len(sys.argv) > 2:
            scene = os.path.join(work, "c.pov")
            open(scene, "w").write("camera { " + cam + " }\n")
            out = subprocess.run([sys.argv[2], scene], capture_output=True, text=True).stdout
            vec = {}
            for line in out.splitlines():
                p = line.split()
                if p and p[0] in ("direction", "up", "right"):
                    vec[p[0]] = [float(t.strip("<>,")) for t in p[1:4]]
            d, u, rr = vec["direction"], vec["up"], vec["right"]
            for name, _, (pu, pv) in PIXELS:
                ray = normalize([d[i] + pu * rr[i] + pv * u[i] for i in range(3)])
                print("strale", name, "%.4f %.4f %.4f" % tuple(ray))


if __name__ == "__main__":
    main()

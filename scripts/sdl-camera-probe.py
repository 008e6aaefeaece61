#!/usr/bin/env python3
# Measures POV-Ray's primary-ray directions for a camera: renders a 3x3 image from inside a big
# sphere whose colour encodes the hit direction, once per axis, and prints the normalised
# directions of the centre, right-middle and top-middle pixels.
import subprocess, sys, os, tempfile
cam = sys.argv[1]
W = 3
def render(axis):
    d = tempfile.mkdtemp()
    pov = os.path.join(d, "m.pov")
    L = "CamLoc"
    open(pov, "w").write((f"""global_settings {{ assumed_gamma 1 }}
#declare Cam = camera {{ {cam} }}
camera {{ Cam }}
sphere {{ 0, 1e4 inverse pigment {{ function {{ {axis}/1e4*0.5+0.5 }} color_map {{ [0 rgb 0] [1 rgb 1] }} }} finish {{ ambient 1 diffuse 0 }} translate LOCATION }}
""").replace("LOCATION", os.environ.get("CAMLOC", "<0,0,0>")))
    # the location must be known: pass it as a declare
    loc = os.environ.get("CAMLOC", "<0,0,0>")
    subprocess.run(["povray", "+I" + pov, "+O" + d + "/m.ppm", "+FP16", "-D", f"+W{W}", f"+H{W}", "-GA",
                    "File_Gamma=1.0"] , capture_output=True)
    data = open(d + "/m.ppm", "rb").read()
    # skip header: P6, comments, dims, maxval
    parts = []
    i = 0
    while len(parts) < 4:
        while data[i:i+1].isspace(): i += 1
        if data[i:i+1] == b"#":
            while data[i:i+1] != b"\n": i += 1
            continue
        j = i
        while not data[j:j+1].isspace(): j += 1
        parts.append(data[i:j]); i = j
    i += 1
    px = data[i:]
    vals = []
    for k in range(W * W):
        v = (px[k*6] << 8 | px[k*6+1]) / 65535.0
        vals.append(v * 2 - 1)
    return vals
X, Y, Z = render("x"), render("y"), render("z")
def at(r, c): k = r * W + c; return (X[k], Y[k], Z[k])
for name, (r, c) in [("centre", (1, 1)), ("right", (1, 2)), ("top", (0, 1))]:
    print(name, "%.4f %.4f %.4f" % at(r, c))
# Strale's prediction from sdl_dump
import math
d = tempfile.mkdtemp()
open(d + "/c.pov", "w").write("camera { " + cam + " }\n")
out = subprocess.run(["/work/main/build-sdl/tests/sdl/sdl_dump", d + "/c.pov"], capture_output=True, text=True).stdout
vec = {}
for line in out.splitlines():
    p = line.split()
    if p and p[0] in ("location", "direction", "up", "right"):
        vec[p[0]] = [float(t.strip("<>,")) for t in p[1:4]]
def norm(v):
    l = math.sqrt(sum(c * c for c in v)); return [c / l for c in v]
D, U, R = vec["direction"], vec["up"], vec["right"]
for name, (u, v) in [("centre", (0, 0)), ("right", (1 / 3, 0)), ("top", (0, 1 / 3))]:
    ray = norm([D[i] + u * R[i] + v * U[i] for i in range(3)])
    print("strale", name, "%.4f %.4f %.4f" % tuple(ray))

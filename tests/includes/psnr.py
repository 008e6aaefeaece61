#!/usr/bin/env python3
"""PSNR of two binary PPM images (P6, 8 bit) and the tiles that differ.
Usage: psnr.py A.ppm B.ppm [COLUMNS]  -> "near match, PSNR x dB" when >= 50 dB."""
import math
import os
import sys


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ppm import read_ppm  # noqa: E402  (samples in [0, 1])


wa, ha, a = read_ppm(sys.argv[1])
wb, hb, b = read_ppm(sys.argv[2])
cols = int(sys.argv[3]) if len(sys.argv) > 3 else 1
if (wa, ha) != (wb, hb):
    print(f"sizes differ: {wa}x{ha} and {wb}x{hb}")
    sys.exit(0)
err = sum((p - q) ** 2 for p, q in zip(a, b))
tiles = set()
for i in range(0, len(a), 3):
    if a[i:i + 3] != b[i:i + 3]:
        px, py = (i // 3) % wa, (i // 3) // wa
        tiles.add((py // 32) * cols + px // 32)
psnr = math.inf if err == 0 else 10 * math.log10(len(a) / err)
label = "identical" if err == 0 else "near match" if psnr >= 50 else "mismatch"
print(f"{label}, PSNR {psnr:.1f} dB, differing tiles (row-major index): {sorted(tiles)[:30]}")

#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_rtri.c (tests/fuzz/corpus/seed-*): a few
hand-picked cases in every encoding.  Run from anywhere; overwrites seeds.
The corpus also holds cov-* files (a libFuzzer -merge=1 minimisation of a
few minutes of fuzzing, kept for coverage) and regress-* files (inputs that
once failed: keep them)."""
import os, struct
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
os.makedirs(here, exist_ok=True)
hit = [0.25, 0.25, -1,  0, 0, 1,  0, 0, 0,  1, 0, 0,  0, 1, 0]
edge = [0.5, 0.5, -1,  0, 0, 1,  0, 0, 0,  1, 0, 0,  0, 1, 0]
vertex = [1, 0, -1,  0, 0, 1,  0, 0, 0,  1, 0, 0,  0, 1, 0]
back = [0.25, 0.25, 1,  0, 0, -1,  0, 0, 0,  1, 0, 0,  0, 1, 0]
behind = [0.25, 0.25, 1,  0, 0, 1,  0, 0, 0,  1, 0, 0,  0, 1, 0]
graze = [-1, 0.3, 1e-6,  1, 0, -1e-6,  0, 0, 0,  1, 0, 0,  0, 1, 0]
far = [1e6 + 0.25, 1e6 + 0.25, -1,  0, 0, 1,  1e6, 1e6, 0,  1e6 + 1, 1e6, 0,  1e6, 1e6 + 1, 0]
huge = [1e38, 1e38, -3e38,  0, 0, 1,  -3e38, -3e38, 0,  3e38, -3e38, 0,  0, 3e38, 0]
tiny = [1e-44, 1e-44, -1e-40,  0, 0, 1,  0, 0, 0,  1e-40, 0, 0,  0, 1e-40, 0]
nan = [float("nan")] + hit[1:]
inf = hit[:4] + [float("inf")] + hit[5:]
zero_dir = hit[:3] + [0, 0, 0] + hit[6:]
repeated = hit[:9] + hit[6:9] + hit[12:]
collinear = hit[:6] + [0, 0, 0, 1, 1, 0, 2, 2, 0]
seeds = {
    "hit-f32": (0x00, "<15f", hit), "edge-f32": (0x00, "<15f", edge), "vertex-f32": (0x00, "<15f", vertex),
    "backface-cullback-f32": (0x04, "<15f", back), "frontface-cullfront-f32": (0x08, "<15f", hit),
    "behind-f32": (0x00, "<15f", behind), "behind-fullinterval-f32": (0x20, "<15f", behind),
    "grazing-f32": (0x00, "<15f", graze), "far-f32": (0x00, "<15f", far), "huge-f32": (0x00, "<15f", huge),
    "subnormal-f32": (0x00, "<15f", tiny), "nan-f32": (0x00, "<15f", nan), "inf-f32": (0x00, "<15f", inf),
    "zerodir-f32": (0x00, "<15f", zero_dir), "repeated-f32": (0x00, "<15f", repeated),
    "collinear-f32": (0x00, "<15f", collinear),
    "hit-f64": (0x01, "<15d", hit), "far-f64": (0x01, "<15d", far),
    "huge-f64": (0x01, "<15d", [x * 1e270 for x in huge]),
    "interval-f32": (0x10, "<17f", hit + [0.5, 0.75]), "interval-empty-f32": (0x10, "<17f", hit + [2.0, 0.5]),
    "interval-nan-f32": (0x30, "<16f", hit + [float("nan")]),
}
for name, (mode, fmt, vals) in seeds.items():
    with open(os.path.join(here, "seed-" + name), "wb") as f:
        f.write(bytes([mode]) + struct.pack(fmt, *vals))
# small-integer encodings (int8 / 8 and int8 * 2^(e/4))
with open(os.path.join(here, "seed-int8"), "wb") as f:
    f.write(bytes([0x02]) + bytes([2, 2, 0xF8, 0, 0, 8, 0, 0, 0, 8, 0, 0, 0, 8, 0]))
with open(os.path.join(here, "seed-int8-exp"), "wb") as f:
    f.write(bytes([0x03]) + bytes([2, 0, 2, 0, 0xF8, 0, 0, 0, 0, 0, 8, 0] + [0, 0] * 3 + [8, 0x50, 0, 0, 0, 0, 0, 0, 8, 0x50, 0, 0]))
print("wrote", len(seeds) + 2, "seeds to", here)

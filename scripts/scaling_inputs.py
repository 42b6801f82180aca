#!/usr/bin/python3
"""Inputs of the scaling benchmark (scripts/scaling.sh, docs/benchmarks.md "Scaling to a million
curves"), deterministic (fixed seeds), Python's standard library only:

    /usr/bin/python3 scripts/scaling_inputs.py OUTDIR [--sizes 1k,3k,10k] [--reading]

For every n (default 1k, 3k, 10k, 30k, 100k, 300k, 1M) it writes to OUTDIR:

- short-segments-N.curves: n short random segments (each from a random point, its end at most
  25 units away in x and y) in a square box whose side grows as sqrt(n) (10 sqrt(n): 1000 at
  10k, 10000 at 1M), so that the density, and the crossings per segment, stay the same: the
  number of crossings grows as n, as in bench_arrangement's "short segments" family;
- closed-polygons-N.curves: n segments forming closed hexagons (the last polygon takes the n mod 6
  extra sides), regular, of random centre, radius (2 to 10) and rotation, in a box whose side is
  5 sqrt(n): about as much hexagon area as box area, so that they overlap, at the same density
  for every n;
- star-N.svg: one SVG path of n straight segments (n - 1 lines and the closing Z), a star-shaped
  polygon without crossings: n vertices at equal angles around the centre, at random radii
  between 600 and 1000.

With --reading it also writes the inputs of the reading check (is reading linear in the size?):
reading-segments-{10,40}MB.curves (short segments), reading-path-{5,20}MB.svg (one path, a star,
its d attribute about that size) and reading-paths-{50k,200k}.svg (that many small squares, one
<path> each).
"""
import argparse
import math
import os
import random
import sys

SIZES = {"1k": 1000, "3k": 3000, "10k": 10000, "30k": 30000, "100k": 100000, "300k": 300000, "1M": 1000000}


def num(v):
    """Shortest decimal that reads back to the same double (as write_curves does)."""
    s = repr(v)
    return s[:-2] if s.endswith(".0") else s


def write_lines(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines))
        f.write("\n")


def short_segments(n, seed=1, length=25.0):
    r = random.Random(seed)
    box = 10 * math.sqrt(n)
    out = ["# arcsweep curves v1", f"# {n} short random segments, box {box:g}, seed {seed}"]
    for _ in range(n):
        x, y = r.uniform(0, box), r.uniform(0, box)
        out.append(f"S {num(x)} {num(y)} {num(x + r.uniform(-length, length))} {num(y + r.uniform(-length, length))}")
    return out


def closed_polygons(n, seed=2, m=6):
    r = random.Random(seed)
    box = 5 * math.sqrt(n)
    out = ["# arcsweep curves v1", f"# {n} segments: closed regular polygons ({m} sides, the last n mod {m} more), box {box:g}, seed {seed}"]
    polygons = max(1, n // m)
    for i in range(polygons):
        sides = m if i < polygons - 1 else n - m * (polygons - 1)
        cx, cy = r.uniform(0, box), r.uniform(0, box)
        rad, rot = r.uniform(2, 10), r.uniform(0, 2 * math.pi)
        p = [(num(cx + rad * math.cos(rot + 2 * math.pi * k / sides)), num(cy + rad * math.sin(rot + 2 * math.pi * k / sides)))
             for k in range(sides)]
        for k in range(sides):
            (x0, y0), (x1, y1) = p[k], p[(k + 1) % sides]
            out.append(f"S {x0} {y0} {x1} {y1}")
    return out


def star_svg(path, n, seed=3):
    """One path of n segments: n vertices at increasing angles, so no two sides cross."""
    r = random.Random(seed)
    c = 1000.0
    parts = []
    for k in range(n):
        t = 2 * math.pi * k / n
        rad = r.uniform(600, 1000)
        parts.append(f"{c + rad * math.cos(t):.6f} {c + rad * math.sin(t):.6f}")
    with open(path, "w") as f:
        f.write('<svg xmlns="http://www.w3.org/2000/svg" width="2000" height="2000" viewBox="0 0 2000 2000">\n')
        f.write(f"<!-- a star-shaped polygon of {n} segments, seed {seed} -->\n")
        f.write('<path fill="#000" d="M' + parts[0] + " L" + " ".join(parts[1:]) + ' Z"/>\n</svg>\n')


def squares_svg(path, n, seed=4):
    """n small squares of random position, one <path> element each."""
    r = random.Random(seed)
    box = 10 * math.sqrt(n)
    with open(path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{box:g}" height="{box:g}">\n')
        for _ in range(n):
            x, y, s = r.uniform(0, box), r.uniform(0, box), r.uniform(1, 5)
            f.write(f'<path fill="#000" d="M{x:.3f} {y:.3f}h{s:.3f}v{s:.3f}h-{s:.3f}z"/>\n')
        f.write("</svg>\n")


def main():
    ap = argparse.ArgumentParser(description="Inputs of scripts/scaling.sh (docs/benchmarks.md).")
    ap.add_argument("outdir")
    ap.add_argument("--sizes", default=",".join(SIZES), help="comma-separated, of " + ", ".join(SIZES))
    ap.add_argument("--reading", action="store_true", help="also the inputs of the reading check")
    a = ap.parse_args()
    os.makedirs(a.outdir, exist_ok=True)
    for name in a.sizes.split(","):
        n = SIZES[name]
        write_lines(os.path.join(a.outdir, f"short-segments-{name}.curves"), short_segments(n))
        write_lines(os.path.join(a.outdir, f"closed-polygons-{name}.curves"), closed_polygons(n))
        star_svg(os.path.join(a.outdir, f"star-{name}.svg"), n)
        print(f"{a.outdir}: {name} written", file=sys.stderr)
    if a.reading:
        # About 75 bytes a segment, 23 bytes a vertex of the path, 60 bytes a square.
        for mb in (10, 40):
            write_lines(os.path.join(a.outdir, f"reading-segments-{mb}MB.curves"), short_segments(mb * 1000000 // 75, seed=5))
        for mb in (5, 20):
            star_svg(os.path.join(a.outdir, f"reading-path-{mb}MB.svg"), mb * 1000000 // 23, seed=6)
        for name, n in (("50k", 50000), ("200k", 200000)):
            squares_svg(os.path.join(a.outdir, f"reading-paths-{name}.svg"), n)
        print(f"{a.outdir}: reading inputs written", file=sys.stderr)


if __name__ == "__main__":
    main()

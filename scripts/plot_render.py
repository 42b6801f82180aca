#!/usr/bin/python3
"""The pictures of docs/render.md, drawn by the built tool (Debian's python3 with python3-matplotlib):

    /usr/bin/python3 scripts/plot_render.py BUILD_DIR/tools/arcsweep docs

Runs `arcsweep demo --diff` on the bundled tiger (the five methods, the rsvg-convert reference and
where each differs from it) and `arcsweep render --piece-colours` on the high-winding spiral
(trapezoids and triangles, each piece its own colour), and lays the PNGs the tool wrote out side by
side: DIR/render-tiger-methods.png, DIR/render-tiger-diff.png, DIR/render-spiral-pieces.png.
Prints the demo's table. Made by hand, not by the tests.
"""
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

METHODS = ["stencil-arcs", "stencil-lines", "trapezoids", "triangles", "triangles-glu"]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def montage(panels, columns, path, scale=3.2):
    rows = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(scale * columns, scale * rows + 0.3))
    for ax in axes.flat:
        ax.axis("off")
    for ax, (png, title) in zip(axes.flat, panels):
        ax.imshow(mpimg.imread(png), interpolation="nearest")
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    tool, out = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        demo = subprocess.run([tool, "demo", "--out", tmp, "--size", "512", "--diff"], check=True,
                              capture_output=True, text=True).stdout
        print(demo)
        figures = {}
        for line in demo.splitlines():
            m = re.match(r"^(\S+)\s+(.+?)\s+([0-9.]+)\s+([0-9.]+ %)", line)
            if m and m.group(1) in METHODS:
                figures[m.group(1)] = (m.group(2), m.group(3), m.group(4))
        panels = [(os.path.join(tmp, "tiger-reference.png"), "rsvg-convert (reference)")]
        for method in METHODS:
            prims, ms, differ = figures[method]
            panels.append((os.path.join(tmp, f"tiger-{method}.png"), f"{method}\n{prims}; {differ} differ"))
        montage(panels, 3, os.path.join(out, "render-tiger-methods.png"))
        montage([(os.path.join(tmp, f"tiger-{m}-diff.png"), f"{m}: {figures[m][2]}") for m in METHODS], 5,
                os.path.join(out, "render-tiger-diff.png"), scale=2.6)
        spiral = os.path.join(ROOT, "data", "spiral-high-winding.svg")
        panels = []
        for method in ["trapezoids", "triangles"]:
            png = os.path.join(tmp, f"spiral-{method}.png")
            info = subprocess.run([tool, "render", spiral, "--method", method, "--size", "512", "--piece-colours",
                                   "--json", "-o", png], check=True, capture_output=True, text=True).stdout
            quads = re.search(r'"quads": (\d+)', info).group(1)
            triangles = re.search(r'"triangles": (\d+)', info).group(1)
            label = f"{quads} pseudo-trapezoids" if method == "trapezoids" else f"{triangles} triangles"
            panels.append((png, f"{method}: {label}"))
        montage(panels, 2, os.path.join(out, "render-spiral-pieces.png"), scale=4)


if __name__ == "__main__":
    main()

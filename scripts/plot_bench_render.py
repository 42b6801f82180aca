#!/usr/bin/python3
"""The plot of `arcsweep bench --plot OUT.png` (the seed study's Figure 5.1): ms per frame against
framebuffer size, one panel per input, one line per method, the fill-rate floor dashed.

    /usr/bin/python3 scripts/plot_bench_render.py BENCH.json OUT.png

BENCH.json is what `arcsweep bench --json` writes. Needs Debian's python3-matplotlib; the tool
runs this script for --plot.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {
    "stencil-arcs": "#d62728",
    "stencil-lines": "#ff7f0e",
    "trapezoids": "#2ca02c",
    "triangles": "#1f77b4",
    "triangles-glu": "#9467bd",
}


def main(path, out):
    data = json.load(open(path))
    results = data["results"]
    files = []
    for r in results:
        if r["file"] not in files:
            files.append(r["file"])
    fig, axes = plt.subplots(1, len(files), figsize=(5.2 * len(files), 4.6), squeeze=False)
    for ax, name in zip(axes[0], files):
        rows = [r for r in results if r["file"] == name]
        series = {}
        floor = {}
        for r in rows:
            label = r["method"] + ("" if r["batch"] else " (no batch)")
            series.setdefault(label, []).append((r["size"], r["ms"]))
            floor[r["size"]] = r["floor_ms"]
        for label, points in series.items():
            points.sort()
            method = label.split(" ")[0]
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", markersize=3,
                    color=COLOURS.get(method, "#333333"), linestyle=":" if "no batch" in label else "-", label=label)
        sizes = sorted(floor)
        ax.plot(sizes, [floor[s] for s in sizes], color="black", linestyle="--", label="fill-rate floor (one quad)")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(s) for s in sizes])
        ax.set_xlabel("framebuffer width = height (pixels)")
        ax.set_ylabel("ms per frame")
        ax.set_title(name.split("/")[-1], fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f'{data["renderer"]}, {data["version"]}; {data["msaa"]}x MSAA, timed by {data["timing"]}', fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/python3
"""Plots of bench_arrangement's CSV (bench/bench_arrangement --csv FILE) for docs/benchmarks.md.

    /usr/bin/python3 scripts/plot_bench_arrangement.py bench.csv docs/ [bench_thp.csv]

Writes bench_arrangement_ratio.png (CGAL time / arcsweep time per family, memory per vertex) and
bench_arrangement_scaling.png (arcsweep time against (n + k) log2 n). With a second CSV (a run
with both sides on huge pages, GLIBC_TUNABLES=glibc.malloc.hugetlb=1) its ratios are drawn
beside the first's. Run by hand with Debian's
python3 (python3-matplotlib); the plots are committed, nothing in the build runs this.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, outdir, thp_path=None):
    rows = list(csv.DictReader(open(path)))
    with_cgal = [r for r in rows if float(r["cgal_s"]) > 0]
    labels = [f'{r["family"]}\n{r["size"]}' for r in with_cgal]
    ratios = [float(r["cgal_s"]) / float(r["arcsweep_s"]) for r in with_cgal]
    mem = [(float(r["arcsweep_kb"]) * 1024 / int(r["vertices"]), float(r["cgal_kb"]) * 1024 / int(r["vertices"])) for r in with_cgal]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 4.8))
    thp = {}
    if thp_path:
        for r in csv.DictReader(open(thp_path)):
            if float(r["cgal_s"]) > 0:
                thp[(r["family"], r["size"])] = float(r["cgal_s"]) / float(r["arcsweep_s"])
    bw = 0.4 if thp else 0.8
    off = -bw / 2 if thp else 0
    ax1.bar([i + off for i in range(len(ratios))], ratios, bw, color="#3182bd", label="default memory settings")
    if thp:
        tr = [thp.get((r["family"], r["size"]), 0) for r in with_cgal]
        ax1.bar([i + bw / 2 for i in range(len(tr))], tr, bw, color="#9ecae1", label="both on huge pages (hugetlb=1)")
        for i, v in enumerate(tr):
            ax1.text(i + bw / 2, v + 0.1, f"{v:.1f}", ha="center", fontsize=7)
    ax1.axhline(10, color="#de2d26", linestyle="--", label="target 10x")
    ax1.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
    ax1.set_ylabel("CGAL time / arcsweep time")
    ax1.set_title("Build time, same inputs, same run")
    for i, v in enumerate(ratios):
        ax1.text(i + off, v + 0.1, f"{v:.1f}", ha="center", fontsize=7)
    ax1.set_ylim(0, 1.45 * max(ratios + list(thp.values()) + [10]))  # room for the legend
    ax1.legend(loc="upper left", fontsize=8)
    w = 0.4
    ax2.bar([i - w / 2 for i in range(len(mem))], [m[0] for m in mem], w, label="arcsweep", color="#3182bd")
    ax2.bar([i + w / 2 for i in range(len(mem))], [m[1] for m in mem], w, label="CGAL", color="#bdbdbd")
    ax2.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
    ax2.set_ylabel("peak memory growth / vertex (bytes)")
    ax2.set_title("Peak memory per vertex")
    ax2.legend()
    fig.tight_layout()
    fig.savefig(f"{outdir}/bench_arrangement_ratio.png", dpi=110)

    # Scaling: every run, time against (n + k) log2 n, where n = input curves, k = intersections
    # (vertices minus curve ends, about).
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    xs, ys = [], []
    for r in rows:
        n, v = int(r["curves"]), int(r["vertices"])
        x = (n + v) * math.log2(max(n, 2))
        xs.append(x)
        ys.append(float(r["arcsweep_s"]))
        ax.scatter([x], [ys[-1]], color="#3182bd" if "short" in r["family"] else "#9ecae1")
        ax.annotate(f'{r["family"]} {r["size"]}', (x, ys[-1]), fontsize=7, xytext=(3, -8), textcoords="offset points")
    # Fit the scaling family only (short segments, k about n, 10k..1M curves); the other families
    # have other constants per vertex (arcs, the exact stage of the integer grid).
    sel = [i for i, r in enumerate(rows) if "short" in r["family"]] or list(range(len(rows)))
    xs, ys = [xs[i] for i in sel], [ys[i] for i in sel]
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    slope = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
    lo, hi = min(xs), max(xs)
    ax.plot([lo, hi], [math.exp(my + slope * (math.log(lo) - mx)), math.exp(my + slope * (math.log(hi) - mx))],
            color="#de2d26", linestyle="--", label=f"short segments fit: time ~ ((n+k) log n)^{slope:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("(n + V) log2 n   (n curves, V vertices)")
    ax.set_ylabel("arcsweep build time (s)")
    ax.set_title("Cost grows as (n + k) log n")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{outdir}/bench_arrangement_scaling.png", dpi=110)
    print(f"slope {slope:.3f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else ".", sys.argv[3] if len(sys.argv) > 3 else None)

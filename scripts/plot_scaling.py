#!/usr/bin/python3
"""Plot of scripts/scaling.sh's CSV for docs/benchmarks.md ("Scaling to a million curves"):

    /usr/bin/python3 scripts/plot_scaling.py OUTDIR/scaling.csv docs/scaling.png

Two log-log panels against the input size n: CPU time (user + system) and peak resident memory,
one line per command, with a dashed n log n reference through arrange's largest n on the left and
a dashed start-up + c n reference on the right (memory linear in n); the dotted line is the floor (arrange of one segment: the
program's start and code). Run by hand with Debian's python3 (python3-matplotlib); the plot is
committed, nothing in the build runs this.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "arrange": "arrange, short segments",
    "decompose": "decompose, closed polygons",
    "approx": "approx --lines, star SVG",
    "decompose-svg": "decompose --lines, star SVG",
}
COLOURS = {"arrange": "#3182bd", "decompose": "#e6550d", "approx": "#31a354", "decompose-svg": "#756bb1"}


def main(path, png):
    rows = [r for r in csv.DictReader(open(path)) if r["status"] == "ok"]
    floor = [r for r in rows if r["command"] == "floor"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for cmd, label in LABELS.items():
        sel = sorted((r for r in rows if r["command"] == cmd), key=lambda r: int(r["n"]))
        if not sel:
            continue
        ns = [int(r["n"]) for r in sel]
        ax1.plot(ns, [float(r["cpu_s"]) for r in sel], marker="o", ms=4, color=COLOURS[cmd], label=label)
        ax2.plot(ns, [float(r["peak_rss_mb"]) for r in sel], marker="o", ms=4, color=COLOURS[cmd], label=label)
    arrange = sorted((r for r in rows if r["command"] == "arrange"), key=lambda r: int(r["n"]))
    if arrange:
        ns = [int(r["n"]) for r in arrange]
        top = arrange[-1]
        n1, t1, m1 = int(top["n"]), float(top["cpu_s"]), float(top["peak_rss_mb"])
        xs = [ns[0] * (ns[-1] / ns[0]) ** (k / 40) for k in range(41)]
        ax1.plot(xs, [t1 * x * math.log(x) / (n1 * math.log(n1)) for x in xs], "--", color="#636363", lw=1,
                 label="n log n (through arrange at the largest n)")
        m0 = float(floor[0]["peak_rss_mb"]) if floor else 0
        ax2.plot(xs, [m0 + (m1 - m0) * x / n1 for x in xs], "--", color="#636363", lw=1,
                 label="start-up + c n (through arrange at the largest n)")
    if floor:
        ax1.axhline(float(floor[0]["cpu_s"]), color="#969696", linestyle=":", label="one segment (start-up)")
        ax2.axhline(float(floor[0]["peak_rss_mb"]), color="#969696", linestyle=":", label="one segment (start-up, code)")
    for ax in (ax1, ax2):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("n (input curves)")
        ax.grid(True, which="major", color="#e0e0e0", lw=0.6)
        ax.legend(fontsize=8)
    ax1.set_ylabel("CPU time, user + system (s)")
    ax1.set_title("Time against n")
    ticks = [t for t in (50, 100, 200, 500, 1000, 2000, 5000) if t <= 1.5 * max(float(r["peak_rss_mb"]) for r in rows)]
    ax2.set_yticks(ticks, [str(t) for t in ticks])
    ax2.minorticks_off()
    ax2.set_ylabel("peak resident memory (MiB)")
    ax2.set_title("Peak memory against n")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "scaling.png")

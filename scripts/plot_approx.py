#!/usr/bin/python3
"""Reproduce the seed study's Figure 2.8: number of arcs against the allowed distance (log-log) for
its three unit-grid cubics (U, S, spike; data/../shared thesis SOURCES), by running the built tool:

    /usr/bin/python3 scripts/plot_approx.py BUILD_DIR/tools/arcsweep docs/approx_arcs_vs_tolerance.png

Plots the certified greedy biarcs (--biarc) and the seed's Algorithm 1 (--seed-biarc), prints the
counts and the fitted exponents (least squares of log arcs on log d). Made by hand, not by tests.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CUBICS = {
    "U": [(0, 1), (0, 0), (1, 0), (1, 1)],
    "S": [(0, 0), (1, 0), (0, 1), (1, 1)],
    "spike": [(0, 0), (1, 1), (0, 1), (1, 0)],
}
TOLERANCES = [10 ** (-k / 4) for k in range(4, 21)]  # 0.1 ... 1e-5


def arcs(tool, svg, method, tol, tmp):
    out = subprocess.run([tool, "approx", svg, method, "--tolerance", repr(tol), "-o", os.path.join(tmp, "o.curves"),
                          "--json"], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return j["arcs"] + j["segments"] - 1, j["max_error"]  # minus the closing segment of the path


def fit(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    tool, png = sys.argv[1], sys.argv[2]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    with tempfile.TemporaryDirectory() as tmp:
        for (name, pts), colour in zip(CUBICS.items(), ["C0", "C1", "C2"]):
            d = "M{} {} C{} {} {} {} {} {}".format(*[c for p in pts for c in p])
            svg = os.path.join(tmp, name + ".svg")
            with open(svg, "w") as f:
                f.write('<svg xmlns="http://www.w3.org/2000/svg"><path d="%s"/></svg>\n' % d)
            for method, style, label in [("--biarc", "-", "certified"), ("--seed-biarc", "--", "seed Alg. 1")]:
                counts, errs = zip(*[arcs(tool, svg, method, t, tmp) for t in TOLERANCES])
                k = fit(TOLERANCES, counts)
                print("%-6s %-13s exponent %.3f  arcs %s  max measured error/tol %.3f" %
                      (name, label, k, list(counts), max(e / t for e, t in zip(errs, TOLERANCES))))
                ax.loglog(TOLERANCES, counts, style, color=colour, marker="o", ms=3,
                          label="%s, %s (d^%.2f)" % (name, label, k))
            xs, ys = zip(*pts)
            ax2.plot(xs, ys, ":", color=colour, lw=0.8)
            ts = [i / 200 for i in range(201)]
            bx = [(1 - t) ** 3 * xs[0] + 3 * (1 - t) ** 2 * t * xs[1] + 3 * (1 - t) * t * t * xs[2] + t ** 3 * xs[3] for t in ts]
            by = [(1 - t) ** 3 * ys[0] + 3 * (1 - t) ** 2 * t * ys[1] + 3 * (1 - t) * t * t * ys[2] + t ** 3 * ys[3] for t in ts]
            ax2.plot(bx, by, color=colour, label=name)
    ax.set_xlabel("allowed distance d")
    ax.set_ylabel("number of arcs")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    ax2.set_aspect("equal")
    ax2.legend(fontsize=8)
    ax2.set_title("test cubics")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()

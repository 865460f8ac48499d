#!/usr/bin/env python3
"""Draws imbbop's Figure 2 (the paper's breakaway study) from reproduce.json.

usage: figure2.py REPRODUCE_JSON OUT_PNG

One panel per study (profile x budget): goalie strategies on the x axis, one bar per striker
strategy with its goal rate and Wilson 95% interval as error bars.
"""
import json
import os
import sys


def main():
    if len(sys.argv) != 3:
        sys.stderr.write("usage: figure2.py REPRODUCE_JSON OUT_PNG\n")
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("figure2.py: matplotlib is missing (Debian: python3-matplotlib)\n")
        return 3
    with open(sys.argv[1]) as f:
        data = json.load(f)
    studies = data["studies"]
    n = len(studies)
    cols = 2 if n > 1 else 1
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.4 * cols, 4.2 * rows), squeeze=False)
    colors = ["#1f4e9c", "#4f8fdc", "#9cc3f0", "#d9822b", "#f2b880"]
    for k, study in enumerate(studies):
        ax = axes[k // cols][k % cols]
        strikers = [s["label"] for s in study["strikers"]]
        goalies = [g["label"] for g in study["goalies"]]
        cells = {(c["striker"], c["goalie"]): c for c in study["cells"]}
        width = 0.8 / max(1, len(strikers))
        for i, s in enumerate(strikers):
            xs, ys, lo, hi = [], [], [], []
            for j, g in enumerate(goalies):
                c = cells[(s, g)]
                r = 100.0 * c["goal_rate"]
                xs.append(j + (i - (len(strikers) - 1) / 2.0) * width)
                ys.append(r)
                lo.append(r - 100.0 * c["wilson95"][0])
                hi.append(100.0 * c["wilson95"][1] - r)
            ax.bar(xs, ys, width * 0.92, yerr=[lo, hi], capsize=2,
                   color=colors[i % len(colors)], label=s, edgecolor="black", linewidth=0.4)
        ax.set_xticks(range(len(goalies)))
        ax.set_xticklabels(["goalie " + g for g in goalies])
        ax.set_ylim(0, 118)  # room above 100% for the legend
        ax.set_yticks(range(0, 101, 20))
        ax.set_ylabel("breakaways ending in a goal (%)")
        ax.set_title("%s, %s cycles per pairing" % (study["profile"],
                                                    format(study["cycles_per_pairing"], ",")),
                     fontsize=10)
        ax.grid(axis="y", alpha=0.3)
        ax.legend(title="striker", fontsize=8, title_fontsize=8, ncol=5, loc="upper center")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("imbbop: the breakaway study (Stone, Riley & Veloso 2000, Figure 2); "
                 "error bars: Wilson 95%", fontsize=11)
    fig.tight_layout()
    tmp = sys.argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Draws imbbop's Table 1 figure (the paper's games against CMUnited-98) from games.json.

usage: table1.py GAMES_JSON OUT_PNG

One panel per table (the paper's budget, and the scaled run if there is one): per row, a bar of
our goals per game with its t-based 95% interval as error bars, and beside it the paper's mean
± sd as a marker with error bars (the five versions only); the opponent's goals per game as a
thin bar.
"""
import json
import os
import sys


def main():
    if len(sys.argv) != 3:
        sys.stderr.write("usage: table1.py GAMES_JSON OUT_PNG\n")
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("table1.py: matplotlib is missing (Debian: python3-matplotlib)\n")
        return 3
    with open(sys.argv[1]) as f:
        data = json.load(f)
    tables = data["tables"]
    n = len(tables)
    fig, axes = plt.subplots(1, n, figsize=(max(8.0, 7.0 * n), 4.8), squeeze=False)
    for k, table in enumerate(tables):
        ax = axes[0][k]
        rows = table["rows"]
        labels = [r["label"].replace(" vs ", "\nvs ") for r in rows]
        xs = list(range(len(rows)))
        ours, lo, hi, theirs = [], [], [], []
        for r in rows:
            g = r["goals_for"]
            m = g["mean"]
            ours.append(m)
            ci = g["ci95"]
            lo.append(m - ci[0] if ci[0] is not None else 0.0)
            hi.append(ci[1] - m if ci[1] is not None else 0.0)
            theirs.append(r["goals_against"]["mean"])
        ax.bar([x - 0.18 for x in xs], ours, 0.34, yerr=[lo, hi], capsize=3, color="#1f4e9c",
               edgecolor="black", linewidth=0.4, label="ours (95% interval)")
        ax.bar([x + 0.05 for x in xs], theirs, 0.1, color="#d9822b", edgecolor="black",
               linewidth=0.3, label="opponent's goals")
        px, pm, ps = [], [], []
        for x, r in zip(xs, rows):
            if r["paper"] is not None:
                px.append(x + 0.22)
                pm.append(r["paper"]["mean"])
                ps.append(r["paper"]["sd"])
        if px:
            ax.errorbar(px, pm, yerr=ps, fmt="D", color="#b01c2e", capsize=3, markersize=5,
                        label="the paper (mean ± sd, 9 games)")
        ax.set_xticks(xs)
        ax.set_xticklabels(labels, fontsize=7)
        ax.set_ylabel("goals per game")
        ax.set_ylim(bottom=0)
        ax.set_title("%s games per row" % format(table["games_per_row"], ","), fontsize=10)
        ax.grid(axis="y", alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("imbbop: Table 1 (Stone, Riley & Veloso 2000)\nCMUnited-99's breakaway "
                 "strategies against CMUnited-98; error bars: ours t-based 95%, the paper's sd",
                 fontsize=10)
    fig.tight_layout()
    tmp = sys.argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())

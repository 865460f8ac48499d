#!/usr/bin/python3
"""Plots a learning curve with matplotlib: the cross-entropy method learning a linear shoot-or-
dribble rule on three features (shot-margin, cycles-to-steal, goal distance) against one goalie,
its mean policy's goal rate after each iteration (on 1,024 fresh trials) against the environment
steps used, beside the paper's strategy 1 (margin 1, steal 6) on as many trials.

  PYTHONPATH=build/python /usr/bin/python3 python/examples/learning_curve.py --out curve.png
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from thresholds import PAPER, cross_entropy, evaluate, linear_policy, wilson  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="learning_curve.png", help="the figure (PNG, SVG, PDF)")
    ap.add_argument("--goalie", default="g2", help="goalie strategy (default g2)")
    ap.add_argument("--profile", default="era1999", help="rcss19 or era1999 (default)")
    ap.add_argument("--iterations", type=int, default=12, help="iterations (default 12)")
    ap.add_argument("--population", type=int, default=16, help="policies per iteration (16)")
    ap.add_argument("--trials", type=int, default=128, help="trials per policy (default 128)")
    ap.add_argument("--check-trials", type=int, default=1024,
                    help="fresh trials measuring each iteration's mean policy (default 1024)")
    ap.add_argument("--seed", type=int, default=1, help="seed (default 1)")
    a = ap.parse_args(argv)
    if a.iterations < 1 or a.population < 2 or a.trials < 1 or a.check_trials < 1:
        raise ValueError("iterations, trials and check-trials must be >= 1, population >= 2")
    xs, ys, errs = [0], [], []

    def measure(w, k):
        g, n, _ = evaluate([w], a.check_trials, seed=a.seed * 7919 + k, goalie=a.goalie,
                           profile=a.profile, policy=linear_policy)
        lo, hi = wilson(int(g[0]), n)
        ys.append(g[0] / n)
        errs.append((g[0] / n - lo, hi - g[0] / n))

    measure(np.zeros(4), 0)  # the start: the mean of the first draw (never shoots before the end)
    print(f"{0:>12,} env steps: goal rate {ys[-1]:.3f} (the initial mean policy)")
    for k, (w, steps) in enumerate(cross_entropy(a.iterations, a.population,
                                                 max(1, a.population // 4), a.trials, a.seed,
                                                 a.goalie, a.profile), start=1):
        measure(w, k)
        xs.append(steps)
        print(f"{steps:>12,} env steps: goal rate {ys[-1]:.3f}, weights "
              + " ".join(f"{x:+.2f}" for x in w), flush=True)
    g, n, _ = evaluate([PAPER], a.check_trials, seed=a.seed * 7919 + 999, goalie=a.goalie,
                       profile=a.profile)
    fig, ax = plt.subplots(figsize=(6.4, 4))
    ax.errorbar(xs, ys, yerr=np.array(errs).T, marker="o", capsize=3,
                label=f"cross-entropy mean policy ({a.check_trials:,} fresh trials, 95%)")
    ax.axhline(g[0] / n, color="gray", ls="--",
               label=f"paper's strategy 1 (margin 1, steal 6): {g[0] / n:.3f}")
    ax.set_xlabel("environment steps (simulator cycles)")
    ax.set_ylabel(f"goal rate against {a.goalie} ({a.profile})")
    ax.set_title("Learning when to shoot on a breakaway")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"paper's strategy 1: goal rate {g[0] / n:.3f}\nwrote {a.out}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (ValueError, RuntimeError) as e:
        print(f"learning_curve: error: {e}", file=sys.stderr)
        sys.exit(2)

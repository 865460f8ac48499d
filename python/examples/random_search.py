#!/usr/bin/python3
"""Learns strategy 1's shot-margin and cycles-to-steal thresholds against one goalie by random
search on the vector breakaway environment, then compares them with the paper's (margin 1,
steal 6) on fresh trials. Under a minute on one core with the defaults.

  PYTHONPATH=build/python /usr/bin/python3 python/examples/random_search.py [--goalie g2]
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import imbbop  # noqa: E402
from thresholds import PAPER, evaluate, search, wilson  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--goalie", default="g2", help="goalie strategy (default g2)")
    ap.add_argument("--profile", default="era1999", help="rcss19 or era1999 (default)")
    ap.add_argument("--iterations", type=int, default=6, help="search iterations (default 6)")
    ap.add_argument("--candidates", type=int, default=48, help="candidates per iteration (default 48)")
    ap.add_argument("--trials", type=int, default=192, help="trials per candidate (default 192)")
    ap.add_argument("--final-trials", type=int, default=4096,
                    help="fresh trials comparing the result with the paper's (default 4096)")
    ap.add_argument("--seed", type=int, default=1, help="seed (default 1)")
    a = ap.parse_args(argv)
    if min(a.iterations, a.candidates, a.trials, a.final_trials) < 1:
        raise ValueError("iterations, candidates, trials and final-trials must be >= 1")
    imbbop.parse_strategy(a.goalie, "goalie")  # a clear error for a bad name, before the work
    start = time.time()
    best = None
    for it, (best, rate, steps) in enumerate(
            search(a.iterations, a.candidates, a.trials, a.seed, a.goalie, a.profile)):
        print(f"iteration {it + 1}: best margin {best[0]:6.2f}, steal {best[1]:6.2f} cycles, "
              f"goal rate {rate:.3f} ({steps:,} env steps, {time.time() - start:.1f} s)",
              flush=True)
    goals, n, _ = evaluate([best, PAPER], a.final_trials, seed=a.seed * 1000 + 999,
                           goalie=a.goalie, profile=a.profile)
    print(f"\nagainst {a.goalie} ({a.profile}), {n} fresh trials each:")
    print(f"{'':10} {'margin':>8} {'steal':>8} {'goal rate':>10}  95% interval")
    for name, (m, s), g in (("learned", best, goals[0]), ("paper", PAPER, goals[1])):
        lo, hi = wilson(g, n)
        print(f"{name:10} {m:8.2f} {s:8.2f} {g / n:10.3f}  [{lo:.3f}, {hi:.3f}]")
    print(f"({time.time() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (ValueError, RuntimeError) as e:
        print(f"random_search: error: {e}", file=sys.stderr)
        sys.exit(2)

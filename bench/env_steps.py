#!/usr/bin/python3
"""Environment steps per second through Python (the C++ side: bench/env_bench.cc).

Single BreakawayEnv (one step per call) and VectorBreakawayEnv with 1,024 worlds (1,024 steps
per call), high- and low-level actions, on one core. An env step is one simulator cycle of one
world (autoresets included).

  PYTHONPATH=build/python /usr/bin/python3 bench/env_steps.py [--seconds 2]
"""
import argparse
import time

import numpy as np

from imbbop import envs


def timed(fn, seconds):
    """Calls fn() (returning steps done) until `seconds` pass; steps per second."""
    fn()  # warm up
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        steps += fn()
    return steps / (time.perf_counter() - start)


def single(mode, features, seconds):
    env = envs.BreakawayEnv(action_mode=mode, model_features=features)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    if mode == "high":
        acts = list(rng.integers(0, 2, 1000))
    else:
        acts = [np.array([1.0, p, d]) for p, d in zip(rng.uniform(20, 100, 1000),
                                                       rng.uniform(-40, 40, 1000))]

    def run():
        for a in acts:
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()
        return len(acts)
    return timed(run, seconds)


def vector(mode, features, n, seconds):
    v = envs.VectorBreakawayEnv(n, action_mode=mode, model_features=features)
    v.reset(seed=1)
    rng = np.random.default_rng(1)
    if mode == "high":
        acts = [rng.integers(0, 2, n) for _ in range(8)]
    else:
        acts = []
        for _ in range(8):
            a = np.zeros((n, 3))
            a[:, 0] = 1.0
            a[:, 1] = rng.uniform(20, 100, n)
            a[:, 2] = rng.uniform(-40, 40, n)
            acts.append(a)

    def run():
        for a in acts:
            v.step(a)
        return len(acts) * n
    return timed(run, seconds)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=2.0, help="time per measurement")
    ap.add_argument("--worlds", type=int, default=1024, help="vectorised worlds (1024)")
    a = ap.parse_args()
    print(f"{'form':<34} {'steps/s':>12}")
    for mode, features in (("low", False), ("low", True), ("high", True)):
        label = f"{mode}, model_features={features}"
        print(f"{'single ' + label:<34} {single(mode, features, a.seconds):>12,.0f}", flush=True)
        print(f"{f'vector {a.worlds} ' + label:<34} "
              f"{vector(mode, features, a.worlds, a.seconds):>12,.0f}", flush=True)


if __name__ == "__main__":
    main()

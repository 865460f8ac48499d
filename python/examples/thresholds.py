"""The shared part of the examples: policies on the vector environment's features (strategy
1's two thresholds, a linear rule), evaluated over many trials, and a random search over the
thresholds.

Strategy 1 (the paper's "imbbop"): shoot when the shot-margin falls below `margin` cycles or
the goalie's cycles-to-steal below `steal` cycles; else dribble. The paper used margin 1 and
steal 6.
"""
import math

import numpy as np

from imbbop import envs

PAPER = (1.0, 6.0)  # the paper's margin and steal thresholds (cycles)


def threshold_policy(names):
    """Strategy 1 on the features: shoot iff shot_margin < margin or cycles_to_steal < steal,
    one (margin, steal) row per environment."""
    i_margin, i_steal = names.index("shot_margin"), names.index("cycles_to_steal")

    def shoot(obs, params):
        return (obs[:, i_margin] < params[:, 0]) | (obs[:, i_steal] < params[:, 1])
    return shoot


LINEAR_FEATURES = ("shot_margin", "cycles_to_steal", "goal_distance")
LINEAR_SCALE = np.array([10.0, 10.0, 30.0])


def linear_policy(names):
    """A linear rule on three features: shoot iff w . (shot_margin / 10, cycles_to_steal / 10,
    goal_distance / 30, 1) < 0, one weight row w (4 numbers) per environment."""
    idx = [names.index(f) for f in LINEAR_FEATURES]

    def shoot(obs, params):
        x = obs[:, idx] / LINEAR_SCALE
        return np.einsum("ij,ij->i", x, params[:, :3]) + params[:, 3] < 0.0
    return shoot


def evaluate(candidates, trials, seed, goalie="g2", profile="era1999", replicas=16,
             policy=threshold_policy):
    """Goal rate of each candidate (a (margin, steal) pair, or a row of the policy's
    parameters) over `trials` breakaways against goalie: `replicas` sub-environments per
    candidate, each playing trials / replicas trials from its own seeds. Returns (goals per
    candidate, trials per candidate, env steps)."""
    cand = np.asarray(candidates, dtype=np.float64)
    cand = cand.reshape(len(cand), -1)
    k = len(cand)
    per_env = math.ceil(trials / replicas)
    n = k * replicas
    v = envs.VectorBreakawayEnv(n, opponent=goalie, profile=profile)
    shoot_rule = policy(v.feature_names)
    params = np.repeat(cand, replicas, axis=0)
    obs, _ = v.reset(seed=seed)
    finished = np.zeros(n, dtype=np.int64)
    goals = np.zeros(n, dtype=np.int64)
    steps = 0
    while finished.min() < per_env:
        shoot = shoot_rule(obs, params)
        obs, reward, term, trunc, _ = v.step(shoot.astype(np.int64))
        steps += n
        counting = finished < per_env  # later trials of an env that is done are not counted
        ended = (term | trunc) & counting
        goals += (reward > 0) & counting
        finished += ended
    per_cand_goals = goals.reshape(k, replicas).sum(axis=1)
    return per_cand_goals, per_env * replicas, steps


def wilson(goals, n, z=1.96):
    """The 95% Wilson interval of a rate goals / n."""
    p = goals / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return c - h, c + h


def search(iterations=6, candidates=48, trials=96, seed=1, goalie="g2", profile="era1999",
           margin_range=(-4.0, 10.0), steal_range=(0.0, 15.0)):
    """Random search: the first iteration draws candidates uniformly over the ranges, each later
    one around the best so far (a normal step shrinking by half per iteration), always with the
    best so far re-evaluated on the new trials. Yields per iteration (best (margin, steal), its
    goal rate this iteration, env steps so far)."""
    rng = np.random.default_rng(seed)
    lo = np.array([margin_range[0], steal_range[0]])
    hi = np.array([margin_range[1], steal_range[1]])
    best = None
    scale = (hi - lo) / 4
    steps = 0
    for it in range(iterations):
        if best is None:
            cand = rng.uniform(lo, hi, size=(candidates, 2))
        else:
            cand = np.clip(best + rng.normal(size=(candidates, 2)) * scale, lo, hi)
            cand[0] = best
            scale = scale / 2
        goals, n, used = evaluate(cand, trials, seed=seed * 1000 + it, goalie=goalie,
                                  profile=profile)
        steps += used
        j = int(np.argmax(goals))
        best = cand[j]
        yield best.copy(), goals[j] / n, steps


def cross_entropy(iterations=12, population=16, elite=4, trials=128, seed=1, goalie="g2",
                  profile="era1999"):
    """The cross-entropy method on linear_policy's four weights, from a standard normal:
    each iteration draws `population` weight rows, keeps the `elite` best by goal rate and refits
    the mean and spread to them. Yields per iteration (the mean weights, env steps so far)."""
    rng = np.random.default_rng(seed)
    mean, sd = np.zeros(4), np.ones(4)
    steps = 0
    for it in range(iterations):
        w = mean + sd * rng.normal(size=(population, 4))
        goals, _, used = evaluate(w, trials, seed=seed * 1000 + it, goalie=goalie,
                                  profile=profile, policy=linear_policy)
        steps += used
        best = w[np.argsort(-goals, kind="stable")[:elite]]
        mean, sd = best.mean(axis=0), best.std(axis=0) + 0.05
        yield mean.copy(), steps

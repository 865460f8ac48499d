"""The Gymnasium-style environments (imbbop.envs): determinism, equality with the C++ study,
spaces, bad actions, the vector form's autoreset, the PettingZoo-style multi-agent form."""
import numpy as np
import pytest

import imbbop
from imbbop import envs


def threshold_policy(env, margin, steal):
    """The paper's strategy 1 on the features: shoot iff shot-margin < margin or the goalie's
    cycles-to-steal < steal, else dribble."""
    i_margin = env.feature_names.index("shot_margin")
    i_steal = env.feature_names.index("cycles_to_steal")

    def act(obs):
        return 1 if (obs[i_margin] < margin or obs[i_steal] < steal) else 0
    return act


def run_episode(env, seed, policy):
    obs, info = env.reset(seed=seed)
    total = 0.0
    while True:
        obs, r, term, trunc, info = env.step(policy(obs))
        total += r
        if term or trunc:
            return info, total


def test_reset_and_step_shapes_and_types():
    env = envs.BreakawayEnv()
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float64
    assert obs.shape == env.observation_space.shape == (len(env.feature_names),)
    assert info["seed"] == 1
    obs, r, term, trunc, info = env.step(0)
    assert isinstance(r, float) and isinstance(term, bool) and isinstance(trunc, bool)
    assert info["cycles"] == 1


def test_determinism_per_seed():
    def trajectory(seed):
        env = envs.BreakawayEnv(action_mode="low")
        env.action_space.seed(99)
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(5)
        out = [obs]
        for _ in range(150):
            kind = int(rng.integers(4))
            a = (kind, np.array([rng.uniform(0, 100), rng.uniform(-180, 180)]),
                 np.array([rng.uniform(-180, 180)]), np.array([rng.uniform(0, 100),
                                                               rng.uniform(-180, 180)]))
            obs, r, term, trunc, _ = env.step(a)
            out.append(obs)
            if term or trunc:
                obs, _ = env.reset()
                out.append(obs)
        return np.array(out)

    a, b, c = trajectory(11), trajectory(11), trajectory(12)
    assert np.array_equal(a, b)
    assert not np.array_equal(a[0], c[0])


@pytest.mark.parametrize("profile", ["era1999", "rcss19"])
def test_threshold_policy_equals_the_study_s1_trial_for_trial(profile):
    study = imbbop.run_study(strikers=["s1"], goalies=["g2"], cycles=30000, seed=3,
                             keep_trials=True, params=imbbop.Params.profile(profile))
    trials = study["trials"]
    n = len(trials["seed"])
    assert n >= 100
    env = envs.BreakawayEnv(opponent="g2", profile=profile)
    policy = threshold_policy(env, 1.0, 6.0)
    names = trials["cause_names"]
    goals = 0
    for k in range(n):
        info, reward = run_episode(env, int(trials["seed"][k]), policy)
        rec = info["trial"]
        assert rec["cause"] == names[int(trials["cause"][k])], k
        assert rec["cycles"] == int(trials["cycles"][k]), k
        assert rec["shot"] == bool(trials["shot"][k]), k
        if rec["shot"]:
            assert rec["shot_margin"] == trials["shot_margin"][k], k
            assert rec["shot_speed"] == trials["shot_speed"][k], k
        goals += reward
    assert goals == study["cells"][0]["goals"]


def test_shoot_executes_the_shot_the_features_rated():
    env = envs.BreakawayEnv(opponent="g1")
    i_margin = env.feature_names.index("shot_margin")
    i_speed = env.feature_names.index("shot_speed")
    i_kick = env.feature_names.index("ball_kickable")
    checked = 0
    for seed in range(30):
        obs, _ = env.reset(seed=seed)
        for _ in range(8):  # dribble a little, then shoot when the ball is at the foot
            obs, *_ = env.step(0)
        while obs[i_kick] < 1:
            obs, _, term, trunc, info = env.step(0)
            assert not (term or trunc)
        rated_margin, rated_speed = obs[i_margin], obs[i_speed]
        while True:
            obs, _, term, trunc, info = env.step(1)
            if term or trunc:
                break
        rec = info["trial"]
        if rec["shot"]:
            assert rec["shot_margin"] == pytest.approx(rated_margin, abs=0) or (
                rated_margin == imbbop.FEATURE_CLIP and not np.isfinite(rec["shot_margin"]))
            assert rec["model_shot_speed"] == rated_speed
            checked += 1
    assert checked >= 20


ENV_KINDS = [
    dict(),
    dict(action_mode="low"),
    dict(action_mode="low", model_features=False),
    dict(teammates=1),
    dict(teammates=1, action_mode="low"),
    dict(learner="goalie"),
    dict(learner="goalie", action_mode="low", opponent="s4"),
]


@pytest.mark.parametrize("kw", ENV_KINDS, ids=lambda kw: ",".join(f"{k}={v}" for k, v in kw.items()) or "default")
def test_random_actions_stay_in_the_spaces(kw):
    env = envs.BreakawayEnv(**kw)
    obs, _ = env.reset(seed=4)
    assert env.observation_space.contains(obs)
    ends = 0
    for _ in range(1500):
        a = env.action_space.sample()
        assert env.action_space.contains(a)
        obs, r, term, trunc, info = env.step(a)
        assert env.observation_space.contains(obs), dict(zip(env.feature_names, obs))
        assert r in (-1.0, 0.0, 1.0)
        if term or trunc:
            assert info["outcome"] in ("goal", "caught", "missed", "timeout")
            assert trunc == (info["outcome"] == "timeout")
            ends += 1
            obs, _ = env.reset()
    assert ends >= 3


def test_rewards_follow_the_outcome():
    striker = envs.BreakawayEnv(opponent="g1")
    goalie = envs.BreakawayEnv(learner="goalie", opponent="s1")
    seen = set()
    for seed in range(40):
        info, total = run_episode(striker, seed, lambda o: 0)
        assert total == (1.0 if info["outcome"] == "goal" else 0.0)
        info, total = run_episode(goalie, seed, lambda o: 1)
        assert total == {"goal": -1.0, "caught": 1.0}.get(info["outcome"], 0.0)
        seen.add(info["outcome"])
    assert {"goal", "caught"} <= seen


def test_bad_actions_are_refused_with_a_clear_message():
    env = envs.BreakawayEnv()
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="choice"):
        env.step(7)
    with pytest.raises(ValueError, match="choice"):
        env.step(0.5)
    with pytest.raises(ValueError, match="pass"):
        env.step(2)  # no teammate
    with pytest.raises(ValueError):
        env.step(np.nan)
    with pytest.raises(ValueError, match="one integer"):
        env.step([0, 1])
    low = envs.BreakawayEnv(action_mode="low")
    low.reset(seed=1)
    with pytest.raises(ValueError, match="dash power 250"):
        low.step([1, 250.0, 0.0])
    with pytest.raises(ValueError, match="turn"):
        low.step([2, 500.0, 0.0])
    with pytest.raises(ValueError, match="catch"):
        low.step([4, 0.0, 0.0])  # a striker cannot catch
    with pytest.raises(ValueError):
        low.step([1, float("inf"), 0.0])
    with pytest.raises(ValueError):
        low.step([1, 50.0])
    # the refused actions changed nothing: the trial goes on from cycle 0
    obs, r, term, trunc, info = low.step([1, 50.0, 0.0])
    assert info["cycles"] == 1


def test_bad_configuration_is_refused():
    with pytest.raises(imbbop.StrategyError, match="nosuch"):
        envs.BreakawayEnv(opponent="nosuch")
    with pytest.raises(imbbop.StrategyError):
        envs.BreakawayEnv(opponent="s1")  # a striker strategy as the goalie
    with pytest.raises(ValueError, match="learner"):
        envs.BreakawayEnv(learner="keeper")
    with pytest.raises(ValueError, match="mode"):
        envs.BreakawayEnv(action_mode="medium")
    with pytest.raises(ValueError):
        envs.BreakawayEnv(profile="rcss3000")
    with pytest.raises(ValueError, match="start_distance"):
        envs.BreakawayEnv(start_distance=float("nan"))
    with pytest.raises(ValueError, match="start_distance 500"):
        envs.BreakawayEnv(start_distance=500)
    with pytest.raises(ValueError, match="trial_cycle_limit"):
        envs.VectorBreakawayEnv(2, trial_cycle_limit=0)
    with pytest.raises(ValueError, match="options"):
        envs.BreakawayEnv().reset(seed=1, options={"x": 1})


def test_step_after_the_end_needs_reset():
    env = envs.BreakawayEnv(opponent="g1")
    run_episode(env, 3, lambda o: 1)
    with pytest.raises(ValueError, match="reset"):
        env.step(0)


def run_vector(n, steps, seed=21, width=8):
    """n sub-environments; every step's actions drawn for `width` and the first n used."""
    v = envs.VectorBreakawayEnv(n, action_mode="low", model_features=False)
    obs, _ = v.reset(seed=seed)
    rng = np.random.default_rng(0)
    hist, ended = [obs], []
    for _ in range(steps):
        a = np.zeros((width, 3))
        a[:, 0] = 1.0
        a[:, 1] = rng.uniform(20, 100, width)
        a[:, 2] = rng.uniform(-30, 30, width)
        obs, r, term, trunc, info = v.step(a[:n])
        hist.append(obs)
        ended.append(term | trunc)
    return np.array(hist), np.array(ended)


def test_vector_env_does_not_depend_on_batch_size():
    small, small_ends = run_vector(3, 800)
    large, large_ends = run_vector(7, 800)
    assert small_ends.sum() >= 5  # trials ended and were reset within the run
    assert np.array_equal(small, large[:, :3])
    assert np.array_equal(small_ends, large_ends[:, :3])
    other, _ = run_vector(3, 1, seed=22)
    assert not np.array_equal(other[0], small[0])


def test_vector_env_autoresets_on_the_next_step():
    n = 16
    v = envs.VectorBreakawayEnv(n, opponent="g1")
    obs, _ = v.reset(seed=8)
    pending = np.zeros(n, dtype=bool)
    resets = 0
    for _ in range(400):
        obs, r, term, trunc, info = v.step(np.ones(n, dtype=np.int64))  # always shoot
        assert np.all(r[pending] == 0.0)
        assert not np.any(term[pending] | trunc[pending])
        assert np.all(info["cycles"][pending] == 0)
        resets += int(pending.sum())
        ended = term | trunc
        if ended.any():
            assert set(info["outcome"][ended]) <= {"goal", "caught", "missed", "timeout"}
            assert np.array_equal(info["_outcome"], ended)
        pending = ended
    assert resets >= 30


def test_vector_env_matches_single_envs_on_the_same_trials():
    n = 4
    v = envs.VectorBreakawayEnv(n, opponent="g2")
    single = envs.BreakawayEnv(opponent="g2")
    policy = threshold_policy(single, 1.0, 6.0)
    obs, _ = v.reset(seed=2)
    starts = obs.copy()
    records = {}
    done = np.zeros(n, dtype=bool)
    for _ in range(400):
        acts = np.array([policy(o) for o in obs])
        obs, r, term, trunc, info = v.step(acts)
        for i in np.flatnonzero((term | trunc) & ~done):
            records[i] = v.record(i)
            done[i] = True
        if done.all():
            break
    assert done.all()
    for i in range(n):
        o, _ = single.reset(seed=records[i]["seed"])
        assert np.array_equal(o, starts[i])
        info, _ = run_episode(single, records[i]["seed"], policy)
        assert info["trial"] == records[i]


def test_vector_env_rejects_bad_actions():
    v = envs.VectorBreakawayEnv(4)
    v.reset(seed=1)
    with pytest.raises(ValueError, match="shape"):
        v.step(np.zeros(3, dtype=np.int64))
    with pytest.raises(ValueError, match="choice"):
        v.step(np.array([0, 0, 9, 0]))
    assert v.action_space.contains(v.action_space.sample())
    assert not v.action_space.contains(np.array([0, 0, 9, 0]))
    low = envs.VectorBreakawayEnv(2, action_mode="low")
    assert low.action_space.contains(low.action_space.sample())
    assert not low.action_space.contains(np.array([[1.0, 250.0, 0.0], [0.0, 0.0, 0.0]]))
    assert not low.action_space.contains(np.array([[4.0, 0.0, 0.0], [0.0, 0.0, 0.0]]))


def test_parallel_two_strikers_and_a_goalie():
    env = envs.BreakawayParallelEnv(strikers=2, learn_goalie=True)
    assert env.possible_agents == ["striker_0", "striker_1", "goalie"]
    results = []
    for seed in range(12):
        obs, infos = env.reset(seed=seed)
        assert set(obs) == set(env.agents) == set(env.possible_agents)
        for a in env.agents:
            assert env.observation_space(a).contains(obs[a])
        while env.agents:
            acts = {a: env.action_space(a).sample() for a in env.agents}
            obs, rew, terms, truncs, infos = env.step(acts)
            assert set(rew) == set(env.possible_agents)
            for a in obs:
                assert env.observation_space(a).contains(obs[a])
        outcome = infos["goalie"]["outcome"]
        results.append(outcome)
        if outcome == "goal":
            assert rew["striker_0"] == rew["striker_1"] == 1.0 and rew["goalie"] == -1.0
    with pytest.raises(RuntimeError):
        env.step({})
    env.reset(seed=1)
    with pytest.raises(ValueError, match="no action for striker_1"):
        env.step({"striker_0": 0, "goalie": 0})


def test_two_strikers_pass():
    env = envs.BreakawayEnv(teammates=1, opponent="g1")
    i_kick = env.feature_names.index("ball_kickable")
    passes_received = 0
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        passed = False
        while True:
            a = 2 if (obs[i_kick] > 0 and not passed) else 0
            passed = passed or a == 2
            obs, r, term, trunc, info = env.step(a)
            w = env.world
            if passed and w.kickable("left", 10):
                passes_received += 1
                break
            if term or trunc:
                break
    assert passes_received >= 5


def test_gymnasium_registration_when_available():
    gymnasium = pytest.importorskip("gymnasium")
    env = gymnasium.make("imbbop/Breakaway-v0")
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)


def test_registers_with_gymnasium_when_it_imports(monkeypatch):
    """Without the real package: a stand-in gymnasium module records what imbbop.envs
    registers on import, and the entry point names the environment class."""
    import importlib
    import sys
    import types
    calls = []
    fake = types.ModuleType("gymnasium")
    fake.register = lambda **kw: calls.append(kw)
    fake_spaces = types.ModuleType("gymnasium.spaces")
    monkeypatch.setitem(sys.modules, "gymnasium", fake)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", fake_spaces)
    try:
        importlib.reload(envs)
    finally:
        monkeypatch.undo()
        importlib.reload(envs)
    assert calls == [{"id": "imbbop/Breakaway-v0", "entry_point": "imbbop.envs:BreakawayEnv"}]
    module, name = calls[0]["entry_point"].split(":")
    assert getattr(importlib.import_module(module), name).__name__ == "BreakawayEnv"

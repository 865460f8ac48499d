"""The C++ library through imbbop._imbbop: Params, World, the models, the strategy registry, the
breakaway study and matches, checked against the imbbop CLI (env IMBBOP) where it has the same
computation."""
import copy
import json
import math
import os
import re
import subprocess
import tempfile

import numpy as np
import pytest

import imbbop

CLI = os.environ.get("IMBBOP")
needs_cli = pytest.mark.skipif(not CLI or not os.path.exists(CLI), reason="IMBBOP not set")


def run_cli(*args, check=True):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def cli_error(*args):
    """The message the CLI prints after 'imbbop: error: ' (exit 2)."""
    p = run_cli(*args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("imbbop: error: "), line
    return line[len("imbbop: error: "):]


# --- Params -----------------------------------------------------------------------------------

def test_params_names_and_properties():
    p = imbbop.Params()
    names = p.names()
    assert len(names) == len(set(names)) > 100
    assert p.profile == "rcss19"
    for n in names:
        v = p[n]
        assert getattr(p, n) == v == p["server::" + n]
        q = p.copy()
        q[n] = v + 1.0
        assert getattr(q, n) == v + 1.0
        setattr(q, n, v)
        assert q[n] == v
        info = p.info(n)
        assert set(info) >= {"name", "value", "rcss19_default", "doc", "check"}
        assert info["name"] == n and info["value"] == v and info["rcss19_default"] == v
    assert p.to_dict() == {n: p[n] for n in names}
    assert p.kickable_area() == pytest.approx(p.player_size + p.ball_size + p.kickable_margin)
    assert p.half_time_cycles() == 3000
    assert p.noise_model == "polar" and p.omni_dash is True
    assert "profile='rcss19'" in repr(p)


@needs_cli
@pytest.mark.parametrize("profile", ["rcss19", "era1999"])
def test_params_equal_cli(profile):
    text = run_cli("params", "--profile", profile).stdout
    values = dict(re.findall(r"^server::(\w+) = (\S+)$", text, re.M))
    p = imbbop.Params.profile(profile)
    for n in p.names():
        assert n in values, n
        v = {"true": 1.0, "false": 0.0}.get(values[n], values[n])
        assert float(v) == pytest.approx(p[n], rel=1e-12, abs=1e-15), n
    # read back through the same parser: the same bits
    back = imbbop.Params.from_server_conf(text, base=imbbop.Params.profile(profile))
    assert back.to_dict() == p.to_dict()
    assert back == p


def test_params_pickle_conf_and_options():
    import pickle
    e = imbbop.Params.profile("era1999")
    e.ball_decay = 0.9
    f = pickle.loads(pickle.dumps(e))
    assert f == e and f.profile == "era1999" and f.noise_model == "per_component"
    assert copy.copy(e) == e and copy.deepcopy(e) == e and e.copy() == e
    g = imbbop.Params()
    g.apply_option("ball_decay", "0.3")
    assert g.ball_decay == 0.30000000000000004  # as rcssserver's parser reads it
    g.apply_option("server::use_offside", "false")
    assert g.use_offside == 0.0
    with pytest.raises(ValueError):
        g.apply_option("ball_decay", "-1")
    with pytest.raises(KeyError):
        g.apply_option("server::no_such_key", "1")
    back = imbbop.Params.from_server_conf(g.to_server_conf())
    assert back == g


def test_profiles_differ():
    r, e = imbbop.Params.profile("rcss19"), imbbop.Params.profile("era1999")
    assert imbbop.Params.profile_names() == ["rcss19", "era1999"]
    assert r == imbbop.Params()
    assert e.profile == "era1999" and e.noise_model == "per_component" and not e.omni_dash
    assert e.ball_speed_max == 2.7 and e.ball_accel_max == 1.6 and e.player_speed_max == 1.0
    assert e.kick_power_rate == 0.016 and e.kick_rand == 0 and e.stamina_max == 3500
    assert r.ball_speed_max == 3.0 and r.kick_power_rate == 0.027 and r.stamina_max == 8000
    assert imbbop.ideal_shot(r)["kicks"] == 2 and imbbop.ideal_shot(r)["speed_m_per_cycle"] == 3.0
    assert imbbop.ideal_shot(e)["speed_m_per_cycle"] == pytest.approx(2.56, abs=0.03)


def test_params_errors():
    p = imbbop.Params()
    with pytest.raises(KeyError) as e:
        p["foo"]
    assert e.value.args[0] == "unknown parameter 'foo'"
    with pytest.raises(KeyError):
        p["foo"] = 1.0
    with pytest.raises(ValueError) as e:
        imbbop.Params.profile("era2000")
    assert str(e.value) == "unknown profile 'era2000' (known: rcss19, era1999)"
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError):
            p.ball_decay = bad
        with pytest.raises(ValueError):
            p["ball_decay"] = bad
    q = p.copy()
    q.ball_decay = -1.0  # stored; validate() refuses it
    assert p.ball_decay != q.ball_decay
    with pytest.raises(ValueError, match="ball_decay"):
        q.validate()
    with pytest.raises(ValueError):
        imbbop.World(q)
    with pytest.raises(ValueError):
        p.noise_model = "gaussian"


@needs_cli
def test_server_conf_errors_equal_cli(tmp_path):
    bad = tmp_path / "bad.conf"
    bad.write_text("server::ball_decay = -1\n")
    with pytest.raises(ValueError) as e:
        imbbop.Params.from_server_conf(str(bad))
    assert "--conf: " + str(e.value) == cli_error("params", "--conf", str(bad))
    good = tmp_path / "good.conf"
    good.write_text("server::ball_decay = 0.9\n")
    p = imbbop.Params.from_server_conf(good, base=imbbop.Params.profile("era1999"))
    assert p.ball_decay == 0.9 and p.ball_speed_max == 2.7
    missing = str(tmp_path / "missing.conf")
    with pytest.raises(ValueError) as e:
        imbbop.Params.from_server_conf(missing)
    assert "--conf: " + str(e.value) == cli_error("params", "--conf", missing)


# --- World ------------------------------------------------------------------------------------

def play(seed, cycles=60, params=None):
    w = imbbop.World(params or imbbop.Params(), seed=seed)
    w.add_player("left", 9, (20.0, 0.0))
    w.add_player("right", 1, (50.0, 0.0), body=180.0, goalie=True)
    w.change_mode("play_on")
    w.move_ball((20.5, 0.0))
    events = []
    for t in range(cycles):
        cmds = {("left", 9): ("kick", 100, 0) if w.kickable("left", 9) else ("dash", 100),
                player_slot("right", 1): [("dash", 60, 10 * (t % 3)), ("turn_neck", 5)]}
        events.append(w.step(cmds))
    return w, events


def player_slot(side, unum):
    return imbbop.player_slot(side, unum)


def test_world_basics():
    w = imbbop.World(imbbop.Params(), seed=1)
    assert w.time == 0 and w.play_mode == "before_kick_off" and w.score == (0, 0)
    assert w.players() == []
    assert w.add_player("left", 9, (20, 0)) == 8 == imbbop.player_slot("left", 9)
    assert imbbop.player_slot("right", 1) == 11
    p = w.player("left", 9)
    assert p["enabled"] and p["pos"] == (20.0, 0.0) and p["stamina"] == 8000.0
    assert [q["slot"] for q in w.players()] == [8]
    w.change_mode("play_on")
    w.move_ball((20.5, 0.0))
    assert w.kickable("left", 9)
    ev = w.step({("left", 9): ("kick", 100, 0)})
    assert ev["mode_before"] == ev["mode_after"] == "play_on" and ev["goal"] is None
    assert set(ev) == {"mode_before", "mode_after", "goal", "caught", "out_of_play",
                       "ball_hit_post"}
    assert w.time == 1 and w.ball["vel"][0] > 1.5
    w.move_player("left", 9, (0, 0), body=90.0, vel=(0.1, 0))
    assert w.player("left", 9)["body"] == pytest.approx(90.0)
    c = w.copy()
    assert c.hash() == w.hash()
    c.step()
    assert c.hash() != w.hash() and copy.deepcopy(w).hash() == w.hash()
    w.recover()
    w.start()


def test_world_goal_events():
    p = imbbop.Params()
    p.ball_rand = 0.0
    p.kick_rand = 0.0
    w = imbbop.World(p)
    w.add_player("left", 9, (45.0, 0.0))
    w.change_mode("play_on")
    w.move_ball((45.5, 0.0))
    w.step({("left", 9): ("kick", 100, 0)})
    goals = [w.step()["goal"] for _ in range(10)]
    assert "left" in goals and w.score == (1, 0)
    assert w.play_mode == "goal_l"


def test_world_determinism():
    a, ea = play(5)
    b, eb = play(5)
    assert a.hash() == b.hash() and ea == eb
    assert a.player("left", 9) == b.player("left", 9)
    c, _ = play(6)
    assert c.hash() != a.hash()  # the noise differs


def test_world_errors():
    w = imbbop.World(imbbop.Params())
    w.add_player("left", 9, (0, 0))
    bad_cmds = [
        ("dash",), ("kick", 100), ("turn", 1, 2), ("fly", 1), ("dash", float("nan")),
        ("dash", "fast"), (), "dash", ("tackle", 1, "yes"), ("catch", float("inf")),
    ]
    for cmd in bad_cmds:
        with pytest.raises(ValueError):
            w.step({("left", 9): cmd})
    for key in (22, -1, ("left", 12), ("up", 1), ("left", 3), "x"):
        with pytest.raises(ValueError):
            w.step({key: ("dash", 100)})
    with pytest.raises(ValueError):
        w.step({("left", 9): [("dash", 100), ("turn", 10)]})
    with pytest.raises(ValueError):
        w.add_player("left", 2, (float("nan"), 0))
    with pytest.raises(ValueError):
        w.add_player("left", 12, (0, 0))
    with pytest.raises(ValueError):
        w.add_player("middle", 2, (0, 0))
    with pytest.raises(ValueError):
        w.move_ball((0, float("inf")))
    with pytest.raises(ValueError):
        w.move_ball((0, 0, 0))
    with pytest.raises(ValueError) as e:
        w.change_mode("half_time_show")
    assert str(e.value) == "unknown play mode 'half_time_show'"
    assert w.time == 0  # nothing stepped


# --- models -----------------------------------------------------------------------------------

@needs_cli
def test_models_equal_cli_shot():
    j = json.loads(run_cli("shot", "--ball", "36,12", "--goalie", "51,3", "--teammate", "47,-5",
                           "--json").stdout)
    p = imbbop.Params()
    shot = imbbop.shot(p, (36, 12), (51, 3))
    assert shot == j["shot"]
    assert set(shot) == {"candidates", "chosen", "shot_target", "shot_margin_cycles",
                         "unstoppable"}
    assert shot["shot_margin_cycles"] == 4 and shot["chosen"] == 0
    assert shot["shot_target"] == [52.5, -6.31]
    c = shot["candidates"][0]
    assert set(c) == {"target", "goalie_best_case", "path_distance_m", "blocking_point",
                      "T_cycles", "t_cycles", "shot_margin_cycles", "reaches_target", "chosen"}
    assert (c["T_cycles"], c["t_cycles"]) == (8, 4)
    b = imbbop.better_shot(p, (36, 12), (51, 3), (47, -5), k=1)
    holder = b.pop("holder_shot")
    assert holder == shot and b.pop("threshold_cycles") == 5.0
    assert b == j["better_shot"][0] and b["better_shot"] is True
    # README's worked example: advantage t - T holder -4, teammate 6 (gain 10 > 5)
    assert (b["holder_advantage_cycles"], b["teammate_advantage_cycles"]) == (-4, 6)
    assert b["teammate_shot"]["shot_margin_cycles"] == -6
    assert imbbop.best_pass_target(p, (36, 12), (51, 3), [(47, -5)]) == 0
    assert j["best_pass_teammate"] == 1
    assert imbbop.best_pass_target(p, (36, 12), (51, 3), []) is None
    steal = imbbop.cycles_to_steal(p, (36, 12), (36, 12), (51, 3), opponent_name="goalie")
    assert steal == j["cycles_to_steal"]
    br = imbbop.our_breakaway(p, (36, 12), [(36, 12), (47, -5)], [(51, 3)],
                              opponent_name="goalie")
    assert br == j["breakaway"]
    assert set(br) == {"controlling_teammate", "goalie_controls", "opponents_in_cone",
                       "our_breakaway", "cone_vertex", "cone_half_angle_deg"}


@needs_cli
def test_models_options_equal_cli():
    args = ["--ball", "40,-8", "--goalie", "50,-2", "--profile", "era1999", "--rule", "first",
            "--bound", "dynamics", "--unseen", "2", "--speed", "2.2", "--goalie-body", "30",
            "--attack", "left"]
    j = json.loads(run_cli("shot", *args, "--json").stdout)
    e = imbbop.Params.profile("era1999")
    s = imbbop.shot(e, (40, -8), (50, -2), speed=2.2, goalie_age=2, rule="first_reachable",
                    bound="dynamics", goalie_body=30)
    assert s == j["shot"]
    r = json.loads(run_cli("shot", "--ball", "-40,8", "--goalie", "-50,2", "--attack", "right",
                           "--json").stdout)
    assert imbbop.shot(imbbop.Params(), (-40, 8), (-50, 2), attacking="right") == r["shot"]


def test_models_other():
    p = imbbop.Params()
    i = imbbop.ideal_intercept(p, (0, 0), (2, 0), (10, 3))
    assert set(i) == {"t_cycles", "reachable", "interception_point", "ball_velocity",
                      "player_best_case", "reach_m", "distance_m", "player_cycles"}
    assert i["reachable"] and i["reach_m"] == pytest.approx(p.kickable_area())
    g = imbbop.ideal_intercept(p, (0, 0), (2, 0), {"pos": (10, 3), "goalie": True,
                                                  "unseen_cycles": 2})
    assert g["t_cycles"] <= i["t_cycles"]
    never = imbbop.ideal_intercept(p, (0, 0), (0, 0), (50, 30), horizon=5)
    assert never["t_cycles"] is None and not never["reachable"]
    m = imbbop.pass_margin(p, (0, 0), 2.0, (10, 0), (12, 0), [(8, 3), (30, 20)])
    assert set(m) >= {"reception_point", "T_cycles", "opponents", "worst", "pass_margin_cycles",
                      "safe"}
    assert len(m["opponents"]) == 2 and m["worst"] == 0
    free = imbbop.pass_margin(p, (0, 0), 2.0, (10, 0), (12, 0), [])
    assert free["pass_margin_cycles"] is None and free["worst"] is None
    st = imbbop.cycles_to_steal(p, (0, 0), (0.5, 0), (10, 0))
    assert st["T_cycles"] == 3 and "opponent_best_case" in st


@needs_cli
def test_models_errors():
    p = imbbop.Params()
    with pytest.raises(ValueError):
        imbbop.shot(p, (float("nan"), 0), (51, 3))
    with pytest.raises(ValueError) as e:
        imbbop.shot(p, (60, 0), (51, 3))
    assert str(e.value).replace("ball (60, 0)", "--ball '60,0'") == cli_error(
        "shot", "--ball", "60,0", "--goalie", "51,3")
    for kw in ({"rule": "nearest"}, {"bound": "magic"}, {"attacking": "up"}, {"speed": 0.0},
               {"speed": float("inf")}, {"kick_cycles": 0}, {"goalie_age": -1}):
        with pytest.raises(ValueError):
            imbbop.shot(p, (36, 12), (51, 3), **kw)
    with pytest.raises(ValueError):
        imbbop.pass_margin(p, (0, 0), 2.0, (10, 0), (12, 0), [(1, 1)] * 12)
    with pytest.raises(ValueError):
        imbbop.ideal_intercept(p, (0, 0), (1, 0), {"pos": (1, 1), "speed": 3})
    with pytest.raises(ValueError):
        imbbop.our_breakaway(p, (0, 0), [(0, 0)], [(0, float("nan"))])


# --- strategies -------------------------------------------------------------------------------

def test_strategy_registry():
    s = imbbop.strategies()
    names = [x["name"] for x in s]
    assert names[:4] == ["imbbop", "steal", "margin", "distance"]
    assert {"wait", "runout"} <= set(names)
    first = s[0]
    assert first["role"] == "striker" and first["aliases"] == [
        {"alias": "s1", "spec": "imbbop(margin=1,steal=6)"}]
    assert set(first["params"][0]) == {"name", "default", "min", "max", "doc", "optional"}
    a = imbbop.aliases()
    assert a["s1"] == "imbbop(margin=1,steal=6)" and a["g2"] == "runout(at=24)"
    d = imbbop.parse_strategy("s1", "striker")
    assert d["name"] == "imbbop" and d["alias"] == "s1" and d["label"] == "s1"
    assert d["spec"] == "imbbop(margin=1,steal=6)" and d["params"]["margin"] == 1.0
    g = imbbop.parse_strategy("runout(at=30)", "goalie")
    assert g["alias"] is None and g["label"] == "runout(at=30)"
    lst = imbbop.parse_strategy_list(["all"], "striker")
    assert [x["label"] for x in lst] == ["s1", "s2", "s3", "s4", "s5"]
    sweep = imbbop.parse_strategy_list(["imbbop(margin=-1:1:1,steal=2:4:2)"], "striker")
    assert len(sweep) == 6
    with pytest.raises(ValueError):
        imbbop.parse_strategy("s1", "keeper")


@needs_cli
def test_strategy_errors_equal_cli():
    for text in ("foo", "imbbop(margin=99)", "imbbop(margin=1", "wait", "imbbop(x=1)"):
        with pytest.raises(imbbop.StrategyError) as e:
            imbbop.parse_strategy(text, "striker")
        assert isinstance(e.value, ValueError)
        assert "--striker: " + str(e.value) == cli_error("breakaway", "--striker", text,
                                                         "--cycles", "10")
        with pytest.raises(imbbop.StrategyError) as e2:
            imbbop.run_study(strikers=[text], cycles=10)
        assert str(e2.value) == str(e.value)
    with pytest.raises(imbbop.StrategyError) as e:
        imbbop.parse_strategy_list(["s1", "imbbop(margin=1,steal=6)"], "striker")
    with pytest.raises(imbbop.StrategyError) as e:
        imbbop.play_match("foo", "cmu98")
    assert "LEFT: " + str(e.value) == cli_error("match", "foo", "cmu98")
    with pytest.raises(imbbop.StrategyError) as e:
        imbbop.play_match("cmu99", "cmu99(breakaway=wait)")
    assert "RIGHT: " + str(e.value) == cli_error("match", "cmu99", "cmu99(breakaway=wait)")


# --- the breakaway study ----------------------------------------------------------------------

STUDY_KEYS = ("striker", "striker_spec", "goalie", "goalie_spec", "cycles", "attempts", "goals",
              "caught", "missed", "timeouts", "shots", "goal_rate", "causes")


@pytest.fixture(scope="module")
def study7():
    return imbbop.run_study(seed=7, cycles=3000, threads=1, keep_trials=True)


@needs_cli
def test_study_equals_cli(study7, tmp_path):
    run_cli("breakaway", "--seed", "7", "--cycles", "3000", "--threads", "2", "--out",
            str(tmp_path / "out"))
    j = json.loads((tmp_path / "out" / "breakaway.json").read_text())
    assert len(j["cells"]) == len(study7["cells"]) == 15
    assert study7["strikers"] == ["s1", "s2", "s3", "s4", "s5"]
    assert study7["goalies"] == ["g1", "g2", "g3"]
    for ours, theirs in zip(study7["cells"], j["cells"]):
        for k in STUDY_KEYS:
            assert ours[k] == theirs[k], k
        assert ours["trial_hash_hex"] == theirs["trial_hash"]
        assert ours["trial_hash"] == int(theirs["trial_hash"], 16)
        assert ours["mean_shot_distance"] == theirs["mean_shot_distance_m"]
        assert list(ours["wilson95"]) == theirs["wilson95"]
        cal = theirs["calibration"]
        assert [row["margin"] for row in cal] == study7["margin_bin_labels"]
        assert [row["shots"] for row in cal] == ours["margin_shots"].tolist()
        assert [row["goals"] for row in cal] == ours["margin_goals"].tolist()
        assert ours["margin_shots"].sum() == ours["shots"]


def test_study_threads_identical(study7):
    two = imbbop.run_study(seed=7, cycles=3000, threads=2, keep_trials=True)
    for a, b in zip(study7["cells"], two["cells"]):
        for k, v in a.items():
            if isinstance(v, np.ndarray):
                assert np.array_equal(v, b[k])
            else:
                assert v == b[k], k
    for k, v in study7["trials"].items():
        if isinstance(v, np.ndarray):
            assert np.array_equal(v, two["trials"][k], equal_nan=v.dtype.kind == "f"), k
    other = imbbop.run_study(seed=8, cycles=3000, strikers="s1", goalies=["g3"])
    assert other["cells"][0]["trial_hash"] != study7["cells"][2]["trial_hash"]


def test_study_trials(study7):
    t = study7["trials"]
    cells = study7["cells"]
    n = sum(c["attempts"] for c in cells)
    assert t["cause_names"] == study7["cause_names"] == [
        "goal", "caught_before_shot", "caught_from_shot", "caught_after_rebound", "wide", "post",
        "out_of_play", "timeout"]
    for k, v in t.items():
        if k != "cause_names":
            assert isinstance(v, np.ndarray) and len(v) == n, k
    assert np.array_equal(np.bincount(t["cell"], minlength=15),
                          [c["attempts"] for c in cells])
    for i, c in enumerate(cells):
        causes = np.bincount(t["cause"][t["cell"] == i], minlength=8)
        assert causes.tolist() == [c["causes"][name] for name in t["cause_names"]]
        assert int(t["shot"][t["cell"] == i].sum()) == c["shots"]
    # a trial replays from its seed alone
    for idx in (0, n // 2, n - 1):
        cell = cells[int(t["cell"][idx])]
        r = imbbop.replay_trial(cell["striker_spec"], cell["goalie_spec"], int(t["seed"][idx]),
                                start_time=int(t["start_time"][idx]))
        assert r["cause"] == t["cause_names"][int(t["cause"][idx])]
        assert r["cycles"] == t["cycles"][idx] and r["start_x"] == t["start_x"][idx]
        assert r["shot_speed"] == t["shot_speed"][idx]


def test_study_errors():
    for kw in ({"cycles": 0}, {"threads": 0}, {"threads": 1000}, {"start_distance": 5.0},
               {"start_distance": 51.0}, {"trial_cycle_limit": 0}, {"reset_cycles": -1}):
        with pytest.raises(ValueError):
            imbbop.run_study(cycles=kw.pop("cycles", 10), **kw)
    with pytest.raises(ValueError) as e:
        imbbop.run_study(cycles=0)
    assert str(e.value) == "cycles must be > 0"
    r = imbbop.run_study(strikers=["s4"], goalies="g1", cycles=500,
                         params=imbbop.Params.profile("rcss19"), reset_cycles=25)
    assert r["profile"] == "rcss19" and r["cells"][0]["cycles"] == 500


# --- matches and games ------------------------------------------------------------------------

@needs_cli
def test_match_equals_cli(tmp_path):
    m = imbbop.play_match("cmu99", "cmu98", seed=2)
    assert m == imbbop.play_match("cmu99", "cmu98", seed=2)
    out = tmp_path / "m.json"
    run_cli("match", "cmu99", "cmu98", "--seed", "2", "--json", str(out))
    j = json.loads(out.read_text())
    for k, v in m.items():
        assert j[k] == v, k
    assert set(m) >= {"left", "right", "seed", "score", "teams", "goals", "shots", "passes",
                      "breakaways", "cycles", "time_over"}
    other = imbbop.play_match("cmu99", "cmu98", seed=3, keep_records=False)
    assert other["shots"] == [] and other["seed"] == 3


def test_match_short_and_games():
    p = imbbop.Params.profile("era1999")
    p.nr_extra_halfs = 0
    p.penalty_shoot_outs = 0
    a = imbbop.play_match("cmu99(breakaway=s2)", "cmu98", seed=4, params=p, half_time=30)
    assert a["cycles"] < 1000 and a["time_over"]
    spec = imbbop.parse_team("cmu99(breakaway=s2)")["spec"]
    assert a["left"] == spec == "cmu99(breakaway=steal(steal=6))"
    with pytest.raises(ValueError):
        imbbop.play_match(half_time=0)
    g = imbbop.run_games(versions=["cmu99"], games=2, scale=1, self_play=False, half_time=30,
                         threads=2, seed=3)
    assert len(g["games"]) == 2
    g1 = imbbop.run_games(versions="cmu99", games=2, scale=1, self_play=False, half_time=30,
                          threads=1, seed=3)
    assert g1["games"] == g["games"]
    with pytest.raises(ValueError):
        imbbop.run_games(games=0)
    with pytest.raises(imbbop.StrategyError):
        imbbop.run_games(versions=["cmu2000"])

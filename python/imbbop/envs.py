"""Gymnasium-style environments on the paper's breakaway (README "Python").

One step is one simulator cycle. The trial starts as the breakaway study's does (striker and
ball 30 m out, the goalie on its line) and ends as the study judges it: a goal, a catch, the
ball out of play (terminated) or trial_cycle_limit cycles (truncated).

- BreakawayEnv: one learner, the striker (or the goalie), against any registered strategy;
  the Gymnasium API (reset(seed=, options=) -> (obs, info); step(a) -> (obs, reward,
  terminated, truncated, info)). Registered as "imbbop/Breakaway-v0" when gymnasium imports.
- VectorBreakawayEnv: N of them stepped in C++ per call, numpy in and out, Gymnasium's
  next-step autoreset.
- BreakawayParallelEnv: several learners (e.g. two strikers and the goalie), PettingZoo's
  parallel API (dicts keyed by agent name).

Actions. High level (action_mode="high"): a striker chooses 0 dribble, 1 shoot, 2 pass, 3 move
(pass and move only with a teammate); a goalie 0 guard, 1 intercept (it catches whenever it
can). Low level ("low"): Tuple(Discrete(kinds), Box dash (power, dir), Box turn (moment), Box
kick (power, dir)[, Box catch (dir) for the goalie]) as HFO's parameterised actions, kinds 0
noop, 1 dash, 2 turn, 3 kick, 4 catch; a flat [kind, a, b] is accepted too. rcssserver's units
(power, deg). An action outside the space raises ValueError with one line saying why.

Observations: float64 features in the simulator's units (feature_names lists them; README
"Python" documents each). Rewards: a striker +1 for a goal; the goalie +1 for a catch, -1 for a
goal; else 0.
"""
import numpy as np

from . import _imbbop
from . import spaces as _spaces

__all__ = ["BreakawayEnv", "VectorBreakawayEnv", "BreakawayParallelEnv", "make_config"]

_WIDTH = _imbbop._ACTION_WIDTH
_STRIKER_CHOICES = ("dribble", "shoot", "pass", "move")
_GOALIE_CHOICES = ("guard", "intercept")
_KINDS = ("noop", "dash", "turn", "kick", "catch")


def make_config(learners=(0,), strikers=1, striker="s1", goalie="g2", action_mode="high",
                profile="era1999", params=None, model_features=True, trial_cycle_limit=300,
                start_distance=30.0, teammate_offset=10.0):
    """An EnvConfig: seats 0..strikers-1 strikers, seat `strikers` the goalie; learners lists
    the seats that learn; scripted seats play `striker` / `goalie` (strategy specs). Raises
    ValueError / imbbop.StrategyError with one line if anything is invalid."""
    c = _imbbop.EnvConfig()
    c.params = params.copy() if params is not None else _imbbop.Params.profile(profile)
    c.strikers = int(strikers)
    c.learners = [int(s) for s in learners]
    c.striker = str(striker)
    c.goalie = str(goalie)
    c.mode = str(action_mode)
    c.model_features = bool(model_features)
    c.trial_cycle_limit = int(trial_cycle_limit)
    c.start_distance = float(start_distance)
    c.teammate_offset = float(teammate_offset)
    c.validate()
    return c


def _observation_space(config):
    b = np.array(_imbbop._observation_bounds(config), dtype=np.float64)
    return _spaces.box(b[:, 0], b[:, 1])


def _action_space(config, seat):
    """The single-learner action space of seat."""
    n = _imbbop._action_count(config, seat)
    if config.mode == "high":
        return _spaces.discrete(n)
    p = config.params
    parts = [_spaces.discrete(n),
             _spaces.box([p.min_dash_power, p.min_dash_angle], [p.max_dash_power, p.max_dash_angle]),
             _spaces.box([p.minmoment], [p.maxmoment]),
             _spaces.box([0.0, -180.0], [p.maxpower, 180.0])]
    if n > 4:
        parts.append(_spaces.box([p.min_catch_angle], [p.max_catch_angle]))
    return _spaces.tuple_space(parts)


def _flat_action(config, action, out):
    """Writes one learner's action as [kind or choice, a, b] into out (3 floats)."""
    if config.mode == "high":
        if isinstance(action, (int, np.integer)) and not isinstance(action, bool):
            out[0] = action
            out[1] = out[2] = 0.0
            return
        a = np.asarray(action)
        if a.shape not in ((), (1,)):
            raise ValueError(f"a high-level action is one integer choice, not {action!r}")
        out[0] = float(a.reshape(()))
        out[1] = out[2] = 0.0
        return
    if isinstance(action, tuple) and len(action) >= 2 and np.ndim(action[1]) == 1:
        kind = action[0]
        k = int(kind) if isinstance(kind, (int, np.integer)) and not isinstance(kind, bool) else -1
        if not 0 <= k < len(action) or k >= len(_KINDS):
            raise ValueError(f"action kind {kind!r} is not one of 0..{len(action) - 2}")
        out[0] = k
        params = np.asarray(action[k], dtype=np.float64).ravel() if k > 0 else np.zeros(0)
        out[1] = params[0] if params.size > 0 else 0.0
        out[2] = params[1] if params.size > 1 else 0.0
        return
    if isinstance(action, np.ndarray) and action.shape == (_WIDTH,):
        out[:] = action
        return
    a = np.asarray(action, dtype=np.float64).ravel()
    if a.size != _WIDTH:
        raise ValueError(f"a low-level action is (kind, dash, turn, kick[, catch]) or "
                         f"[kind, a, b], not {action!r}")
    out[:] = a


class BreakawayEnv:
    """The breakaway with one learner, the Gymnasium API.

    learner: "striker" (seat 0, with the ball) or "goalie"; opponent: the strategy of the other
    side (a goalie strategy for a striker learner, default "g2"; a striker strategy for a
    goalie learner, default "s1"); teammates: 0 or 1 (a second striker playing `teammate`,
    default "s1", through the support rule); action_mode "high" or "low"; profile / params:
    the simulator's parameters (default era1999, the paper's); model_features: compute the
    shot-margin, cycles-to-steal and better-shot features (False: zeros, faster).
    """

    metadata = {"render_modes": ["ansi"]}

    def __init__(self, learner="striker", opponent=None, teammates=0, teammate="s1",
                 action_mode="high", profile="era1999", params=None, model_features=True,
                 trial_cycle_limit=300, start_distance=30.0, render_mode=None):
        if learner not in ("striker", "goalie"):
            raise ValueError(f"learner must be \"striker\" or \"goalie\", not {learner!r}")
        if teammates not in (0, 1):
            raise ValueError(f"teammates must be 0 or 1, not {teammates!r}")
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode must be None or \"ansi\", not {render_mode!r}")
        strikers = 1 + teammates
        seat = 0 if learner == "striker" else strikers
        if learner == "striker":
            striker, goalie = teammate, (opponent if opponent is not None else "g2")
        else:
            striker, goalie = (opponent if opponent is not None else "s1"), "g2"
        self.config = make_config(learners=[seat], strikers=strikers, striker=striker,
                                  goalie=goalie, action_mode=action_mode, profile=profile,
                                  params=params, model_features=model_features,
                                  trial_cycle_limit=trial_cycle_limit,
                                  start_distance=start_distance)
        self.learner = learner
        self.seat = seat
        self.render_mode = render_mode
        self.observation_space = _observation_space(self.config)
        self.action_space = _action_space(self.config, seat)
        self.feature_names = _imbbop._feature_names(self.config, seat)
        self._env = _imbbop._Env(self.config)
        self._obs = np.zeros(len(self.feature_names))
        self._action = np.zeros(_WIDTH)
        self._reward = np.zeros(1)
        self._seeds = None
        self._started = False

    def reset(self, seed=None, options=None):
        """Starts a trial: with seed, the world seeded seed exactly (the breakaway study's
        trial seeds replay its trials), and later trials from a generator seeded by it;
        without, the next seed of that generator (a random one at first). options: none
        are taken (None or {})."""
        if options:
            raise ValueError(f"reset takes no options, not {sorted(options)!r}")
        if seed is not None:
            seed = int(seed)
            if not 0 <= seed < 2**64:
                raise ValueError(f"seed must be in [0, 2**64), not {seed}")
            self._seeds = np.random.default_rng(seed)
            trial = seed
        else:
            if self._seeds is None:
                self._seeds = np.random.default_rng()
            trial = int(self._seeds.integers(0, 2**63 - 1))
        self.action_space.seed(trial)
        self._env.reset(trial)
        self._started = True
        self._env.observe(self.seat, self._obs)
        return self._obs.copy(), {"seed": trial, "cycles": 0}

    def step(self, action):
        """One cycle: (obs, reward, terminated, truncated, info); info has cycles, and at the
        trial's end outcome, cause and trial (the study's record of it)."""
        if not self._started:
            raise RuntimeError("step before reset: call reset first")
        _flat_action(self.config, action, self._action)
        terminated, truncated = self._env.step(self._action, self._reward)
        self._env.observe(self.seat, self._obs)
        info = {"cycles": self._env.cycles}
        if terminated or truncated:
            rec = self._env.record()
            info.update(outcome=rec["outcome"], cause=rec["cause"], trial=rec)
        return self._obs.copy(), float(self._reward[0]), bool(terminated), bool(truncated), info

    @property
    def world(self):
        """A copy of the simulator's world (imbbop.World)."""
        return self._env.world()

    def render(self):
        """"ansi": one line of text with the cycle, the ball and the players."""
        if self.render_mode != "ansi":
            return None
        w = self._env.world()
        return _ansi(w, self._env.cycles)

    def close(self):
        """Nothing to release."""


def _ansi(w, cycles):
    b = w.ball
    parts = [f"cycle {cycles}: ball ({b['pos'][0]:.1f}, {b['pos'][1]:.1f})"]
    for p in w.players():
        parts.append(f"{p['side']} {p['unum']} ({p['pos'][0]:.1f}, {p['pos'][1]:.1f})")
    return ", ".join(parts)


class FlatActions:
    """The batched actions of a VectorBreakawayEnv: int choices (n,) in high mode, float
    [kind, a, b] rows (n, 3) in low mode, each row valid for the single action space."""

    def __init__(self, single, config, n):
        self.single = single
        self.config = config
        self.n = n
        self.shape = (n,) if config.mode == "high" else (n, _WIDTH)

    def seed(self, seed=None):
        self.single.seed(seed)
        return [seed]

    def sample(self):
        if self.config.mode == "high":
            return np.array([self.single.sample() for _ in range(self.n)], dtype=np.int64)
        out = np.zeros(self.shape)
        for i in range(self.n):
            _flat_action(self.config, self.single.sample(), out[i])
        return out

    def contains(self, x):
        x = np.asarray(x)
        if x.shape != self.shape or not np.all(np.isfinite(x)):
            return False
        if self.config.mode == "high":
            return bool(np.all((x == np.floor(x)) & (x >= 0) & (x < self.single.n)))
        kinds = self.single.spaces[0].n
        for kind, a, b in x:
            if kind != int(kind) or not 0 <= kind < kinds:
                return False
            if kind > 0:
                box = self.single.spaces[int(kind)]
                if not box.contains(np.array([a, b][:box.shape[0]])):
                    return False
        return True


class VectorBreakawayEnv:
    """num_envs breakaways stepped together in C++ (BreakawayEnv's arguments; one learner).

    Actions: int array (num_envs,) of choices (high) or float array (num_envs, 3) of [kind, a,
    b] rows (low). Autoreset: Gymnasium's next-step mode: the step after the one that ended
    environment i resets it (its action is ignored) and returns its new first observation,
    reward 0, not terminated, not truncated. Sub-environment i draws its trials' seeds from
    its own stream of the reset seed, so results never depend on num_envs' batching.
    infos: "cycles" (num_envs,), and where a trial ended in this step "outcome" with its mask
    "_outcome" (Gymnasium's vector-info convention).
    """

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, num_envs, learner="striker", opponent=None, teammates=0, teammate="s1",
                 action_mode="high", profile="era1999", params=None, model_features=True,
                 trial_cycle_limit=300, start_distance=30.0):
        num_envs = int(num_envs)
        if num_envs < 1:
            raise ValueError(f"num_envs must be at least 1, not {num_envs}")
        single = BreakawayEnv(learner, opponent, teammates, teammate, action_mode, profile,
                              params, model_features, trial_cycle_limit, start_distance)
        self.config = single.config
        self.num_envs = num_envs
        self.seat = single.seat
        self.feature_names = single.feature_names
        self.single_observation_space = single.observation_space
        self.single_action_space = single.action_space
        d = len(self.feature_names)
        low = np.broadcast_to(single.observation_space.low, (num_envs, d))
        high = np.broadcast_to(single.observation_space.high, (num_envs, d))
        self.observation_space = _spaces.box(low, high)
        self.action_space = FlatActions(single.action_space, self.config, num_envs)
        self._v = _imbbop._VectorEnv(self.config, num_envs)
        self._obs = np.zeros((num_envs, d))
        self._actions = np.zeros((num_envs, _WIDTH))
        self._rewards = np.zeros(num_envs)
        self._term = np.zeros(num_envs, dtype=np.uint8)
        self._trunc = np.zeros(num_envs, dtype=np.uint8)
        self._cycles = np.zeros(num_envs, dtype=np.int64)
        self._started = False

    def reset(self, seed=None, options=None):
        """Resets all: (obs (num_envs, features), infos)."""
        if options:
            raise ValueError(f"reset takes no options, not {sorted(options)!r}")
        if seed is None:
            seed = int(np.random.default_rng().integers(0, 2**63 - 1))
        self._v.reset(int(seed), self._obs)
        self.action_space.seed(int(seed))
        self._started = True
        return self._obs.copy(), {"cycles": np.zeros(self.num_envs, dtype=np.int64)}

    def step(self, actions):
        """One cycle of all: (obs, rewards, terminations, truncations, infos)."""
        if not self._started:
            raise RuntimeError("step before reset: call reset first")
        a = np.asarray(actions)
        if self.config.mode == "high":
            if a.shape != (self.num_envs,):
                raise ValueError(f"actions must have shape ({self.num_envs},), not {a.shape}")
            self._actions[:, 0] = a
        else:
            if a.shape != (self.num_envs, _WIDTH):
                raise ValueError(
                    f"actions must have shape ({self.num_envs}, {_WIDTH}), not {a.shape}")
            self._actions[:] = a
        self._v.step(self._actions, self._obs, self._rewards, self._term, self._trunc,
                     self._cycles)
        term = self._term.astype(bool)
        trunc = self._trunc.astype(bool)
        ended = np.flatnonzero(term | trunc)
        infos = {"cycles": self._cycles.copy()}
        if ended.size:
            outcome = np.full(self.num_envs, "", dtype=object)
            for i in ended:
                outcome[i] = self._v.record(int(i))["outcome"]
            infos["outcome"] = outcome
            infos["_outcome"] = term | trunc
        return self._obs.copy(), self._rewards.copy(), term, trunc, infos

    def record(self, i):
        """Environment i's trial record (the study's; complete once its trial ended)."""
        return self._v.record(int(i))

    def close(self):
        """Nothing to release."""


class BreakawayParallelEnv:
    """Several learners in one breakaway, PettingZoo's parallel API: agents "striker_0",
    "striker_1" (strikers=2) and "goalie" (learn_goalie=True; else it plays `goalie`).

    reset(seed=, options=) -> (observations, infos); step(actions) -> (observations, rewards,
    terminations, truncations, infos), dicts keyed by agent; once the trial ends every agent is
    done and agents is empty until the next reset.
    """

    metadata = {"name": "imbbop_breakaway_v0", "render_modes": ["ansi"],
                "is_parallelizable": True}

    def __init__(self, strikers=2, learn_goalie=True, goalie="g2", striker="s1",
                 action_mode="high", profile="era1999", params=None, model_features=True,
                 trial_cycle_limit=300, start_distance=30.0, render_mode=None):
        if strikers not in (1, 2):
            raise ValueError(f"strikers must be 1 or 2, not {strikers!r}")
        seats = list(range(strikers)) + ([strikers] if learn_goalie else [])
        self.config = make_config(learners=seats, strikers=strikers, striker=striker,
                                  goalie=goalie, action_mode=action_mode, profile=profile,
                                  params=params, model_features=model_features,
                                  trial_cycle_limit=trial_cycle_limit,
                                  start_distance=start_distance)
        self.possible_agents = [f"striker_{i}" for i in range(strikers)] + (
            ["goalie"] if learn_goalie else [])
        self._seat = dict(zip(self.possible_agents, seats))
        self.agents = []
        self.render_mode = render_mode
        self._obs_space = _observation_space(self.config)
        self._act_space = {a: _action_space(self.config, s) for a, s in self._seat.items()}
        self.feature_names = {a: _imbbop._feature_names(self.config, s)
                              for a, s in self._seat.items()}
        self._env = _imbbop._Env(self.config)
        self._actions = np.zeros(len(seats) * _WIDTH)
        self._rewards = np.zeros(len(seats))
        self._seeds = None

    def observation_space(self, agent):
        """agent's observation space."""
        return self._obs_space

    def action_space(self, agent):
        """agent's action space."""
        return self._act_space[agent]

    def _observe(self):
        out = {}
        for a in self.possible_agents:
            o = np.zeros(len(self.feature_names[a]))
            self._env.observe(self._seat[a], o)
            out[a] = o
        return out

    def reset(self, seed=None, options=None):
        """Starts a trial (seeds as BreakawayEnv.reset)."""
        if options:
            raise ValueError(f"reset takes no options, not {sorted(options)!r}")
        if seed is not None:
            self._seeds = np.random.default_rng(int(seed))
            trial = int(seed)
        else:
            if self._seeds is None:
                self._seeds = np.random.default_rng()
            trial = int(self._seeds.integers(0, 2**63 - 1))
        self._env.reset(trial)
        self.agents = list(self.possible_agents)
        return self._observe(), {a: {"seed": trial} for a in self.agents}

    def step(self, actions):
        """One cycle with every agent's action."""
        if not self.agents:
            raise RuntimeError("step with no agents: the trial ended (or never began): reset")
        for i, a in enumerate(self.possible_agents):
            if a not in actions:
                raise ValueError(f"no action for {a}")
            _flat_action(self.config, actions[a], self._actions[i * _WIDTH:(i + 1) * _WIDTH])
        extra = set(actions) - set(self.possible_agents)
        if extra:
            raise ValueError(f"unknown agents {sorted(extra)!r}")
        terminated, truncated = self._env.step(self._actions, self._rewards)
        obs = self._observe()
        rewards = {a: float(self._rewards[i]) for i, a in enumerate(self.possible_agents)}
        info = {"cycles": self._env.cycles}
        if terminated or truncated:
            rec = self._env.record()
            info.update(outcome=rec["outcome"], cause=rec["cause"], trial=rec)
        infos = {a: dict(info) for a in self.agents}
        terms = {a: bool(terminated) for a in self.agents}
        truncs = {a: bool(truncated) for a in self.agents}
        if terminated or truncated:
            self.agents = []
        return obs, rewards, terms, truncs, infos

    def render(self):
        """"ansi": one line of text with the cycle, the ball and the players."""
        if self.render_mode != "ansi":
            return None
        return _ansi(self._env.world(), self._env.cycles)

    def close(self):
        """Nothing to release."""


def _register():
    try:
        import gymnasium
    except ImportError:
        return
    try:
        gymnasium.register(id="imbbop/Breakaway-v0", entry_point="imbbop.envs:BreakawayEnv")
    except Exception:  # already registered (a reload)
        pass


_register()

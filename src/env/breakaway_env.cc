#include "imbbop/env/breakaway_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "imbbop/model/ball.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/step.h"

namespace imbbop::env {
namespace {

constexpr double kMaxX = Params::kPitchLength * 0.5 + 5.0;  // m, 57.5
constexpr double kMaxY = Params::kPitchWidth * 0.5 + 5.0;   // m, 39
// m, the farthest the ball can be from a goal's centre within those bounds
const double kMaxGoalDistance = std::hypot(kMaxX + Params::kPitchLength * 0.5, kMaxY);

// The number of features per seat: self 7, ball 5, goal distance 1, model 6, others 6 each.
constexpr int kSelfFeatures = 7, kBallFeatures = 5, kModelFeatures = 6, kOtherFeatures = 6;
constexpr int kFixedFeatures = kSelfFeatures + kBallFeatures + 1 + kModelFeatures;

int Seats(const EnvConfig& c) {
  return c.strikers + 1;
}

bool IsLearner(const EnvConfig& c, int seat) {
  return std::find(c.learners.begin(), c.learners.end(), seat) != c.learners.end();
}

int SlotOfSeat(const EnvConfig& c, int seat) {
  return seat < c.strikers ? SlotOf(Side::kLeft, 9 + seat) : SlotOf(Side::kRight, 1);
}

// "%g" of v (for messages).
std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

[[noreturn]] void Bad(const std::string& what) {
  throw std::invalid_argument(what);
}

bool IsInteger(double v) {
  return std::isfinite(v) && v == std::floor(v);
}

// The names of the model block's features for a striker or a goalie.
constexpr const char* kStrikerModel[kModelFeatures] = {
    "shot_margin", "cycles_to_steal", "shot_speed", "shot_kicks", "at_end", "shooting"};
constexpr const char* kGoalieModel[kModelFeatures] = {"shot_margin", "cycles_to_steal", "model_2",
                                                      "model_3",     "model_4",         "holding"};

}  // namespace

void ValidateConfig(const EnvConfig& c) {
  c.params.Validate();
  if (c.strikers != 1 && c.strikers != 2) {
    Bad("env config: strikers is " + std::to_string(c.strikers) + ", not 1 or 2");
  }
  if (c.learners.empty()) Bad("env config: no learners (at least one seat must learn)");
  for (std::size_t i = 0; i < c.learners.size(); ++i) {
    const int s = c.learners[i];
    if (s < 0 || s > c.strikers) {
      Bad("env config: learner seat " + std::to_string(s) + " is outside [0, " +
          std::to_string(c.strikers) + "] (seats: strikers 0.." + std::to_string(c.strikers - 1) +
          ", goalie " + std::to_string(c.strikers) + ")");
    }
    if (i > 0 && s <= c.learners[i - 1]) {
      Bad("env config: learner seats must be ascending and distinct (seat " + std::to_string(s) +
          " after " + std::to_string(c.learners[i - 1]) + ")");
    }
  }
  if (c.mode != ActionMode::kHigh && c.mode != ActionMode::kLow) Bad("env config: bad mode");
  if (!std::isfinite(c.teammate_offset) || c.teammate_offset < 0.0 ||
      c.teammate_offset > Params::kPitchWidth) {
    Bad("env config: teammate_offset " + Num(c.teammate_offset) + " is outside [0, 68] m");
  }
  if (!std::isfinite(c.noise_z) || c.noise_z < 0.0 || c.noise_z > 5.0) {
    Bad("env config: noise_z " + Num(c.noise_z) + " is outside [0, 5]");
  }
  // the start as the study's command line allows it
  const experiment::TrialSetup& t = c.setup;
  if (!(t.start_distance > 5.0 && t.start_distance <= 50.0)) {
    Bad("env config: start_distance " + Num(t.start_distance) + " must be in (5, 50] m");
  }
  if (!(t.distance_jitter >= 0.0 && t.distance_jitter <= 5.0)) {
    Bad("env config: distance_jitter " + Num(t.distance_jitter) + " must be in [0, 5] m");
  }
  if (!(t.angle_jitter >= 0.0 && t.angle_jitter <= 60.0)) {
    Bad("env config: angle_jitter " + Num(t.angle_jitter) + " must be in [0, 60] deg");
  }
  if (!(t.goalie_depth >= 0.0 && t.goalie_depth <= 5.0)) {
    Bad("env config: goalie_depth " + Num(t.goalie_depth) + " must be in [0, 5] m");
  }
  if (c.setup.trial_cycle_limit < 1) {
    Bad("env config: trial_cycle_limit " + std::to_string(c.setup.trial_cycle_limit) +
        " is below 1");
  }
  bool scripted_striker = false;
  for (int s = 0; s < c.strikers; ++s) scripted_striker = scripted_striker || !IsLearner(c, s);
  if (scripted_striker) agent::ParseStrategy(c.striker, agent::Role::kStriker);
  if (!IsLearner(c, c.strikers)) agent::ParseStrategy(c.goalie, agent::Role::kGoalie);
}

std::vector<std::string> FeatureNames(const EnvConfig& config, int seat) {
  if (seat < 0 || seat > config.strikers) throw std::out_of_range("FeatureNames: bad seat");
  const bool striker = seat < config.strikers;
  std::vector<std::string> n = {"self_x",       "self_y",  "self_body_cos", "self_body_sin",
                                "self_vx",      "self_vy", "self_stamina",  "ball_x",
                                "ball_y",       "ball_vx", "ball_vy",       "ball_kickable",
                                "goal_distance"};
  for (const char* m : striker ? kStrikerModel : kGoalieModel) n.emplace_back(m);
  int k = 0;
  for (int s = 0; s < Seats(config); ++s) {
    if (s == seat) continue;
    const std::string p = "other" + std::to_string(k++) + "_";
    for (const char* f : {"x", "y", "vx", "vy", "better_shot_gain", "open"}) n.push_back(p + f);
  }
  return n;
}

int ObservationSize(const EnvConfig& config) {
  return kFixedFeatures + kOtherFeatures * (Seats(config) - 1);
}

std::vector<ActionBound> ObservationBounds(const EnvConfig& config) {
  const Params& p = config.params;
  const double pv = p.player_speed_max, bv = p.ball_speed_max, clip = kFeatureClip;
  std::vector<ActionBound> b = {{-kMaxX, kMaxX},
                                {-kMaxY, kMaxY},
                                {-1, 1},
                                {-1, 1},
                                {-pv, pv},
                                {-pv, pv},
                                {0, 1},
                                {-kMaxX, kMaxX},
                                {-kMaxY, kMaxY},
                                {-bv, bv},
                                {-bv, bv},
                                {0, 1},
                                {0, kMaxGoalDistance},
                                {-clip, clip},
                                {-clip, clip},
                                {0, bv},
                                {0, clip},
                                {0, 1},
                                {0, 1}};
  for (int s = 1; s < Seats(config); ++s) {
    b.insert(b.end(),
             {{-kMaxX, kMaxX}, {-kMaxY, kMaxY}, {-pv, pv}, {-pv, pv}, {-clip, clip}, {0, 1}});
  }
  return b;
}

int ActionCount(const EnvConfig& config, int seat) {
  const bool striker = seat < config.strikers;
  if (config.mode == ActionMode::kHigh) return striker ? (config.strikers > 1 ? 4 : 2) : 2;
  return striker ? 4 : 5;
}

std::vector<ActionBound> ActionBounds(const EnvConfig& config, int seat) {
  const double last = ActionCount(config, seat) - 1;
  if (config.mode == ActionMode::kHigh) return {{0.0, last}, {0.0, 0.0}, {0.0, 0.0}};
  const Params& p = config.params;
  const bool goalie = seat >= config.strikers;
  // each component's hull over the kinds that use it (a kind's own range still applies)
  double a_lo = std::min({p.min_dash_power, p.minmoment, 0.0});
  double a_hi = std::max({p.max_dash_power, p.maxmoment, p.maxpower});
  if (goalie) {
    a_lo = std::min(a_lo, p.min_catch_angle);
    a_hi = std::max(a_hi, p.max_catch_angle);
  }
  const double b_lo = std::min(p.min_dash_angle, -180.0);
  const double b_hi = std::max(p.max_dash_angle, 180.0);
  return {{0.0, last}, {a_lo, a_hi}, {b_lo, b_hi}};
}

struct BreakawayEnv::Impl {
  struct SeatInfo {
    int slot = -1;
    bool striker = false;
    bool learner = false;
    std::unique_ptr<agent::Agent> agent;  // scripted, or a high-level learner; null: low level
    agent::LearnerStriker* learner_striker = nullptr;  // high-level learner strikers
    agent::LearnerGoalie* learner_goalie = nullptr;    // a high-level learner goalie
    agent::BreakawayStriker* reporter = nullptr;       // a striker's shot reports
    std::string name;                                  // "learner 0 (striker, left 9)"
  };

  Impl(const EnvConfig& c, const Impl* share) {
    if (share != nullptr) {
      ideal = share->ideal;
      shots = share->shots;
    } else if (c.model_features) {  // (IdealShot is a search: only when the features need it)
      ideal = model::IdealShot(c.params);
      shots.emplace(c.params, ShotOptionsOf(ideal));
    }
  }

  static model::ShotOptions ShotOptionsOf(const model::KickPlan& ideal) {
    model::ShotOptions o;
    o.attacking = Side::kLeft;
    o.teammate_shot = ideal;
    return o;
  }

  model::KickPlan ideal;                  // the ideal shot (the goalie's shot-margin feature)
  std::optional<model::ShotModel> shots;  // the ideal goalie model against the left's shots
  std::vector<SeatInfo> info;
  std::vector<agent::Seat> seats;  // world models (and agents) by seat
  std::vector<int> learner_seats;  // config.learners
  std::vector<int> slots;          // the seats' player slots (the world's enabled players)
  std::vector<ActionBound> obs_bounds;
  int obs_size = 0;
  Commands commands{};
  experiment::TrialJudge judge;
};

BreakawayEnv::BreakawayEnv(const EnvConfig& config) : BreakawayEnv(config, nullptr) {}

BreakawayEnv::BreakawayEnv(const EnvConfig& config, const BreakawayEnv* share) : config_(config) {
  ValidateConfig(config_);
  impl_ = std::make_unique<Impl>(config_, share != nullptr ? share->impl_.get() : nullptr);
  Impl& m = *impl_;
  const Params& params = config_.params;
  const int seats = Seats(config_);
  m.obs_size = ObservationSize(config_);
  m.obs_bounds = ObservationBounds(config_);
  m.learner_seats = config_.learners;
  rewards_.assign(config_.learners.size(), 0.0);
  m.info.resize(static_cast<std::size_t>(seats));
  m.seats.reserve(static_cast<std::size_t>(seats));
  const bool high = config_.mode == ActionMode::kHigh;
  for (int s = 0; s < seats; ++s) {
    Impl::SeatInfo& si = m.info[static_cast<std::size_t>(s)];
    si.slot = SlotOfSeat(config_, s);
    si.striker = s < config_.strikers;
    si.learner = IsLearner(config_, s);
    const int teammate = config_.strikers > 1 ? SlotOfSeat(config_, 1 - s) : -1;
    if (si.learner) {
      const auto it = std::find(config_.learners.begin(), config_.learners.end(), s);
      si.name = "learner " + std::to_string(it - config_.learners.begin()) + " (" +
                (si.striker ? "striker, left " + std::to_string(9 + s) : "goalie, right 1") + ")";
      if (high && si.striker) {
        auto a = agent::MakeLearnerStriker(config_.noise_z);
        a->set_teammate(teammate);
        if (share != nullptr) {
          a->ShareModelsWith(*share->impl_->info[static_cast<std::size_t>(s)].learner_striker);
        }
        si.learner_striker = a.get();
        si.agent = std::move(a);
      } else if (high) {
        auto a = agent::MakeLearnerGoalie();
        si.learner_goalie = a.get();
        si.agent = std::move(a);
      }
      if (si.agent) si.agent->Start(params);
    } else if (si.striker) {
      auto a = agent::MakeStartedAgent(
          params, agent::ParseStrategy(config_.striker, agent::Role::kStriker));
      if (s == 1) {
        a = agent::MakeSupportStriker(std::move(a), teammate);
        a->Start(params);
      }
      si.agent = std::move(a);
    } else {
      si.agent = agent::MakeStartedAgent(
          params, agent::ParseStrategy(config_.goalie, agent::Role::kGoalie));
    }
    if (si.striker && si.agent) {
      si.reporter = dynamic_cast<agent::BreakawayStriker*>(si.agent.get());
    }
    m.seats.emplace_back(si.slot, si.agent.get());
    m.slots.push_back(si.slot);
  }
}

BreakawayEnv::~BreakawayEnv() = default;

int BreakawayEnv::slot(int seat) const {
  if (seat < 0 || seat > config_.strikers) throw std::out_of_range("slot: bad seat");
  return SlotOfSeat(config_, seat);
}

void BreakawayEnv::Reset(std::uint64_t seed) {
  Impl& m = *impl_;
  const Params& params = config_.params;
  // exactly the study's trial start (TrialRunner::Run), then the second striker beside the
  // first (no random draw)
  world_ = MakeWorld(params, seed);
  AddPlayer(params, world_, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
  AddPlayer(params, world_, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
  experiment::StartTrial(params, config_.setup, world_);
  if (config_.strikers > 1) {
    const Player& first = world_.player(Side::kLeft, 9);
    const double body = first.body;
    const Vec2 still{};
    const double dy = first.pos.y > 0.0 ? -config_.teammate_offset : config_.teammate_offset;
    const Vec2 pos{first.pos.x, first.pos.y + dy};
    AddPlayer(params, world_, Side::kLeft, 10, false, pos, body);
    TrainerMovePlayer(params, world_, SlotOf(Side::kLeft, 10), pos, &body, &still);
  }
  for (Impl::SeatInfo& si : m.info) {
    if (si.agent) si.agent->Reset();
  }
  for (agent::Seat& seat : m.seats) {
    seat.world_model.Forget();
    seat.world_model.UpdateFromFullState(world_);  // the first cycle's perception
  }
  m.judge.Begin(world_, seed);
  record_ = m.judge.record();
  std::fill(rewards_.begin(), rewards_.end(), 0.0);
  done_ = false;
}

namespace {

// Throws naming who for a value outside [lo, hi].
void CheckRange(const std::string& who, const char* what, double v, double lo, double hi) {
  if (v < lo || v > hi) {
    Bad(who + ": " + what + " " + Num(v) + " is outside [" + Num(lo) + ", " + Num(hi) + "]");
  }
}

}  // namespace

StepOutcome BreakawayEnv::Step(std::span<const double> actions) {
  if (done_) Bad("step after the trial ended: call reset");
  Impl& m = *impl_;
  const Params& params = config_.params;
  const std::size_t learners = m.learner_seats.size();
  if (actions.size() != learners * kActionWidth) {
    Bad("step: " + std::to_string(actions.size()) + " action values, expected " +
        std::to_string(learners * kActionWidth) + " (" + std::to_string(learners) + " learners x " +
        std::to_string(kActionWidth) + ")");
  }
  const bool high = config_.mode == ActionMode::kHigh;
  // validate every learner's action before anything changes
  for (std::size_t i = 0; i < learners; ++i) {
    const int seat = m.learner_seats[i];
    const Impl::SeatInfo& si = m.info[static_cast<std::size_t>(seat)];
    const double* a = actions.data() + i * kActionWidth;
    for (int k = 0; k < kActionWidth; ++k) {
      if (!std::isfinite(a[k])) {
        Bad(si.name + ": action component " + std::to_string(k) + " is not finite (" + Num(a[k]) +
            ")");
      }
    }
    const int count = ActionCount(config_, seat);
    const char* what = high ? "choice" : "kind";
    if (!IsInteger(a[0])) Bad(si.name + ": " + what + " " + Num(a[0]) + " is not an integer");
    if (high && si.striker && a[0] == 2.0 && config_.strikers < 2) {
      Bad(si.name + ": pass (choice 2) needs a teammate (strikers = 1)");
    }
    if (!high && si.striker && a[0] == kCatch) {
      Bad(si.name + ": catch (kind 4) is the goalie's only");
    }
    if (a[0] < 0.0 || a[0] >= count) {
      Bad(si.name + ": " + what + " " + Num(a[0]) + " is outside [0, " + std::to_string(count - 1) +
          "]");
    }
    if (high) continue;
    switch (static_cast<int>(a[0])) {
      case kDash:
        CheckRange(si.name, "dash power", a[1], params.min_dash_power, params.max_dash_power);
        CheckRange(si.name, "dash dir", a[2], params.min_dash_angle, params.max_dash_angle);
        break;
      case kTurn:
        CheckRange(si.name, "turn moment", a[1], params.minmoment, params.maxmoment);
        break;
      case kKick:
        CheckRange(si.name, "kick power", a[1], 0.0, params.maxpower);
        CheckRange(si.name, "kick dir", a[2], -180.0, 180.0);
        break;
      case kCatch:
        CheckRange(si.name, "catch dir", a[1], params.min_catch_angle, params.max_catch_angle);
        break;
      default:
        break;
    }
  }
  // decide: every seat's belief is of the current world (perceived after the last step)
  std::size_t li = 0;
  for (std::size_t s = 0; s < m.info.size(); ++s) {
    Impl::SeatInfo& si = m.info[s];
    const agent::Belief& belief = m.seats[s].world_model.belief();
    PlayerCommands& cmd = m.commands[static_cast<std::size_t>(si.slot)];
    if (si.learner) {
      const double* a = actions.data() + li * kActionWidth;
      ++li;
      if (high) {
        const int choice = static_cast<int>(a[0]);
        if (si.learner_striker != nullptr) {
          si.learner_striker->Choose(static_cast<agent::StrikerChoice>(choice));
        } else {
          si.learner_goalie->Choose(static_cast<agent::GoalieChoice>(choice));
        }
        cmd = si.agent->Act(belief);
      } else {
        cmd = PlayerCommands{};
        switch (static_cast<int>(a[0])) {
          case kDash:
            cmd.body = BodyCommand::Dash(a[1], a[2]);
            break;
          case kTurn:
            cmd.body = BodyCommand::Turn(a[1]);
            break;
          case kKick:
            cmd.body = BodyCommand::Kick(a[1], a[2]);
            break;
          case kCatch:
            cmd.body = BodyCommand::Catch(a[1]);
            break;
          default:
            break;
        }
      }
    } else {
      cmd = si.agent->Act(belief);
    }
  }
  const Events ev = imbbop::Step(params, world_, m.commands);
  // perceive: the next step's (and Observe's) beliefs
  for (agent::Seat& seat : m.seats) seat.world_model.UpdateFromFullState(world_, m.slots);
  // the strikers' shot: the latest decision of those that report one
  std::optional<agent::ShotRecord> shot;
  for (const Impl::SeatInfo& si : m.info) {
    if (si.reporter == nullptr) continue;
    std::optional<agent::ShotRecord> s = si.reporter->shot();
    if (s && (!shot || s->time > shot->time)) shot = s;
  }
  const bool over = m.judge.Observe(params, config_.setup, world_, ev, shot);
  record_ = m.judge.record();
  StepOutcome out;
  const experiment::Outcome outcome = experiment::OutcomeOf(record_.cause);
  for (std::size_t i = 0; i < learners; ++i) {
    double r = 0.0;
    if (over) {
      const bool striker = m.info[static_cast<std::size_t>(m.learner_seats[i])].striker;
      if (outcome == experiment::Outcome::kGoal) r = striker ? 1.0 : -1.0;
      if (outcome == experiment::Outcome::kCaught && !striker) r = 1.0;
    }
    rewards_[i] = r;
  }
  if (over) {
    done_ = true;
    out.truncated = record_.cause == experiment::Cause::kTimeout;
    out.terminated = !out.truncated;
  }
  return out;
}

void BreakawayEnv::Observe(int seat, std::span<double> out) const {
  const Impl& m = *impl_;
  if (seat < 0 || seat > config_.strikers) throw std::out_of_range("Observe: bad seat");
  if (out.size() < static_cast<std::size_t>(m.obs_size)) {
    Bad("Observe: out holds " + std::to_string(out.size()) + " values, needs " +
        std::to_string(m.obs_size));
  }
  const Params& params = config_.params;
  const Impl::SeatInfo& si = m.info[static_cast<std::size_t>(seat)];
  const agent::Belief& b = m.seats[static_cast<std::size_t>(seat)].world_model.belief();
  const agent::PlayerBelief& me = b.me();
  const agent::BallBelief& ball = b.ball();
  const double area = params.kickable_area();
  const Vec2 goal{Params::kPitchLength * 0.5, 0.0};  // attacked by the left, defended by right 1
  double* f = out.data();
  const double body = Deg2Rad(me.body);
  f[0] = me.pos.x;
  f[1] = me.pos.y;
  f[2] = std::cos(body);
  f[3] = std::sin(body);
  f[4] = me.vel.x;
  f[5] = me.vel.y;
  f[6] = b.stamina() / params.stamina_max;
  f[7] = ball.pos.x;
  f[8] = ball.pos.y;
  f[9] = ball.vel.x;
  f[10] = ball.vel.y;
  f[11] = ball.pos.dist2(me.pos) <= area * area ? 1.0 : 0.0;
  f[12] = ball.pos.dist(goal);
  double* model = f + kSelfFeatures + kBallFeatures + 1;
  std::fill(model, model + kModelFeatures, 0.0);
  double gain = 0.0, open = 0.0;  // for the striker's teammate
  const int teammate = si.striker && config_.strikers > 1 ? 1 - seat : -1;
  if (config_.model_features) {
    if (si.striker) {
      const agent::PlayerBelief* g = b.OpponentGoalie();
      bool rated = false;
      if (si.learner_striker != nullptr) {
        const agent::StrikerPreview p = si.learner_striker->Preview(b);
        model[5] = p.shooting ? 1.0 : 0.0;
        if (p.decision.rated) {
          rated = true;
          model[0] = p.decision.shot_margin;
          model[1] = p.decision.cycles_to_steal;
          model[2] = p.decision.shot_speed;
          model[3] = p.decision.shot_kicks;
          model[4] = p.decision.at_end ? 1.0 : 0.0;
          gain = p.teammate_gain;
          open = p.teammate_open ? 1.0 : 0.0;
        }
      }
      if (!rated) {
        // no rated shot (no ball, a shot under way, or a low-level or scripted seat): the
        // shot-margin "never", the goalie's cycles-to-steal from here
        model[0] = kFeatureClip;
        model[1] =
            g != nullptr
                ? model::CyclesToSteal(params, ball.pos, me.pos, g->estimate()).cycles_to_steal
                : kFeatureClip;
      }
    } else {
      // the ball holder: the striker nearest the ball
      const agent::PlayerBelief* holder = nullptr;
      double best = std::numeric_limits<double>::infinity();
      for (int s = 0; s < config_.strikers; ++s) {
        const agent::PlayerBelief& p =
            b.identified()[static_cast<std::size_t>(SlotOfSeat(config_, s))];
        if (p.known && p.pos.dist2(ball.pos) < best) {
          best = p.pos.dist2(ball.pos);
          holder = &p;
        }
      }
      model::ShotInput in;
      in.ball = ball.pos;
      in.speed = m.ideal.speed;
      in.kick_cycles = m.ideal.kicks;
      in.goalie = me.estimate();
      in.goalie_body = me.body;
      model[0] = m.shots->Evaluate(in).shot_margin();
      model[1] =
          holder != nullptr
              ? model::CyclesToSteal(params, ball.pos, holder->pos, me.estimate()).cycles_to_steal
              : kFeatureClip;
      model[5] = b.holding_ball() ? 1.0 : 0.0;
    }
  } else if (!si.striker) {
    model[5] = b.holding_ball() ? 1.0 : 0.0;  // (not a model value: kept)
  }
  double* o = model + kModelFeatures;
  for (int s = 0; s < Seats(config_); ++s) {
    if (s == seat) continue;
    const agent::PlayerBelief& p = b.identified()[static_cast<std::size_t>(SlotOfSeat(config_, s))];
    o[0] = p.pos.x;
    o[1] = p.pos.y;
    o[2] = p.vel.x;
    o[3] = p.vel.y;
    o[4] = s == teammate ? gain : 0.0;
    o[5] = s == teammate ? open : 0.0;
    o += kOtherFeatures;
  }
  for (int i = 0; i < m.obs_size; ++i) {
    const ActionBound& bd = m.obs_bounds[static_cast<std::size_t>(i)];
    f[i] = std::isnan(f[i]) ? 0.0 : std::clamp(f[i], bd.low, bd.high);
  }
}

VectorEnv::VectorEnv(const EnvConfig& config, int n) {
  if (n < 1) Bad("VectorEnv: n is " + std::to_string(n) + ", at least 1");
  envs_.reserve(static_cast<std::size_t>(n));
  // the first builds what depends on the parameters alone; the others share it
  envs_.push_back(std::make_unique<BreakawayEnv>(config));
  for (int i = 1; i < n; ++i) {
    envs_.push_back(std::unique_ptr<BreakawayEnv>(new BreakawayEnv(config, envs_[0].get())));
  }
  seeds_.resize(static_cast<std::size_t>(n));
  reset_next_.assign(static_cast<std::size_t>(n), 0);
}

namespace {

void CheckSize(const char* what, std::size_t got, std::size_t want) {
  if (got != want) {
    Bad(std::string("VectorEnv: ") + what + " holds " + std::to_string(got) + " values, expected " +
        std::to_string(want));
  }
}

}  // namespace

void VectorEnv::Reset(std::uint64_t seed, std::span<double> obs) {
  const std::size_t n = envs_.size();
  const EnvConfig& c = envs_[0]->config();
  const std::size_t learners = c.learners.size();
  const auto size = static_cast<std::size_t>(ObservationSize(c));
  CheckSize("obs", obs.size(), n * learners * size);
  for (std::size_t i = 0; i < n; ++i) {
    seeds_[i] = Rng::ForStream(seed, i);
    envs_[i]->Reset(seeds_[i].Next());
    reset_next_[i] = 0;
    for (std::size_t l = 0; l < learners; ++l) {
      envs_[i]->Observe(c.learners[l], obs.subspan((i * learners + l) * size, size));
    }
  }
}

void VectorEnv::Step(std::span<const double> actions, std::span<double> obs,
                     std::span<double> rewards, std::span<std::uint8_t> terminated,
                     std::span<std::uint8_t> truncated) {
  const std::size_t n = envs_.size();
  const EnvConfig& c = envs_[0]->config();
  const std::size_t learners = c.learners.size();
  const auto size = static_cast<std::size_t>(ObservationSize(c));
  CheckSize("actions", actions.size(), n * learners * kActionWidth);
  CheckSize("obs", obs.size(), n * learners * size);
  CheckSize("rewards", rewards.size(), n * learners);
  CheckSize("terminated", terminated.size(), n);
  CheckSize("truncated", truncated.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    BreakawayEnv& e = *envs_[i];
    if (reset_next_[i] != 0 || e.done()) {
      // next-step autoreset: this step starts the next trial (its actions ignored)
      e.Reset(seeds_[i].Next());
      reset_next_[i] = 0;
      terminated[i] = truncated[i] = 0;
      for (std::size_t l = 0; l < learners; ++l) rewards[i * learners + l] = 0.0;
    } else {
      StepOutcome out;
      try {
        out = e.Step(actions.subspan(i * learners * kActionWidth, learners * kActionWidth));
      } catch (const std::invalid_argument& err) {
        Bad("sub-environment " + std::to_string(i) + ": " + err.what());
      }
      terminated[i] = out.terminated ? 1 : 0;
      truncated[i] = out.truncated ? 1 : 0;
      reset_next_[i] = out.terminated || out.truncated ? 1 : 0;
      for (std::size_t l = 0; l < learners; ++l) rewards[i * learners + l] = e.reward(int(l));
    }
    for (std::size_t l = 0; l < learners; ++l) {
      e.Observe(c.learners[l], obs.subspan((i * learners + l) * size, size));
    }
  }
}

}  // namespace imbbop::env

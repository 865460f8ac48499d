// The team's field player (unum 2..11): CMUnited-99's decisions with the ideal models (cmu99)
// or CMUnited-98's distance and count rules (cmu98), from its Belief only. Which rules are the
// paper's and which are ours: the comments at each rule, and README.md "Teams of eleven".
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/skills.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/kick.h"
#include "imbbop/model/pass.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/formulas.h"
#include "striker.h"
#include "team_internal.h"

namespace imbbop::agent::detail {

bool RaceQuery::SameAs(const RaceQuery& o) const {
  const auto same = [](const model::InterceptPlayer& a, const model::InterceptPlayer& b) {
    return a.estimate.pos == b.estimate.pos &&
           a.estimate.unseen_cycles == b.estimate.unseen_cycles && a.body == b.body &&
           a.goalie == b.goalie;
  };
  if (time != o.time || !(ball.pos == o.ball.pos) || !(ball.vel == o.ball.vel) ||
      mate_count != o.mate_count || opponent_count != o.opponent_count) {
    return false;
  }
  for (int i = 0; i < mate_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (mate_unums[k] != o.mate_unums[k] || !same(mates[k], o.mates[k])) return false;
  }
  for (int i = 0; i < opponent_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!same(opponents[k], o.opponents[k])) return false;
  }
  return true;
}

const model::InterceptRace& TeamMemo::Race(const RaceQuery& q) {
  if (valid_ && key_.SameAs(q)) {
    ++hits_;
    return value_;
  }
  ++misses_;
  key_ = q;
  value_ =
      intercept_.Race(std::span<const model::InterceptPlayer>(
                          key_.mates.data(), static_cast<std::size_t>(key_.mate_count)),
                      std::span<const model::InterceptPlayer>(
                          key_.opponents.data(), static_cast<std::size_t>(key_.opponent_count)),
                      key_.ball);
  valid_ = true;
  return value_;
}

namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;  // m
constexpr double kHalfWidth = Params::kPitchWidth * 0.5;    // m
// ours: cycles the set-play taker waits, once at the ball, for its teammates to position
constexpr int kSetPlayWait = 4;
// ours: cycles more it waits for a safe pass before a long ball (well before drop_ball_time)
constexpr int kSetPlayPassWait = 6;
// ours: the most pass receivers tried per cycle, and the most pass model evaluations (a
// receiver's reception at its place and a through ball ahead of it are one each)
constexpr int kMaxPassCandidates = 4;
constexpr int kMaxPassRatings = 8;
// ours: how far ahead of its receiver a through ball is aimed (m)
constexpr double kLeadDistance = 5.0;
// ours: the speed (m/cycle) a pass arrives with at its receiver
constexpr double kPassArrival = 2.0;
// ours: the fastest dribble kick (m/cycle; the skill's default 0.8, the breakaway's 1.2)
constexpr double kDribbleSpeed = 0.8;
// ours: cycles of the half's stamina capacity a player may spend ahead of the even rate
constexpr int kBudgetSlack = 150;
// ours: the least success probability of a tackle
constexpr double kTackleProbability = 0.8;
// ours: the distance kept from the ball at the opponents' set plays (9.15 m + a margin)
constexpr double kSetPlayClear = 10.0;
// ours: the shoot-out taker's spot behind the ball (m; the referee wants it within 2 m), the
// radii (m) its teammates (left side) and the other side's players wait on inside the centre
// circle (9.15 m less the player size), the distance (m) cmu98's taker shoots from (the
// penalty mark's 11 m), the distance cmu99's shoots from at the latest, and the cycles of
// penalty_taken left at which the taker shoots whatever the distance
constexpr double kPenaltyBehind = 0.7;
constexpr double kPenaltyCircleLeft = 3.5, kPenaltyCircleRight = 6.5;
constexpr double kPenaltyShotDistance = 11.0;
constexpr double kPenaltyLastDistance = 6.0;
constexpr int kPenaltyLastCycles = 30;
// ours: the shoot-out taker's dribble speed (m/cycle; the breakaway striker's) and the cycles
// within which a goalie able to steal the ball makes cmu99's taker shoot (the breakaway
// study's imbbop(steal=6))
constexpr double kPenaltyDribbleSpeed = 1.2;
constexpr double kPenaltySteal = 6.0;

// the side whose penalty of the shoot-out mode is (setup, ready or taken), else kNeutral
Side PenaltySide(PlayMode m) {
  switch (m) {
    case PlayMode::kPenaltySetupLeft:
    case PlayMode::kPenaltyReadyLeft:
    case PlayMode::kPenaltyTakenLeft:
      return Side::kLeft;
    case PlayMode::kPenaltySetupRight:
    case PlayMode::kPenaltyReadyRight:
    case PlayMode::kPenaltyTakenRight:
      return Side::kRight;
    default:
      return Side::kNeutral;
  }
}
bool IsPenaltySetup(PlayMode m) {
  return m == PlayMode::kPenaltySetupLeft || m == PlayMode::kPenaltySetupRight;
}
bool IsPenaltyReady(PlayMode m) {
  return m == PlayMode::kPenaltyReadyLeft || m == PlayMode::kPenaltyReadyRight;
}
bool IsPenaltyTaken(PlayMode m) {
  return m == PlayMode::kPenaltyTakenLeft || m == PlayMode::kPenaltyTakenRight;
}

model::ShotOptions ShotOptionsFor(const model::KickPlan& ideal, Side attacking) {
  model::ShotOptions o;
  o.attacking = attacking;
  o.teammate_shot = ideal;
  return o;
}

// the direction of target relative to me's body (deg)
double RelDir(const PlayerBelief& me, Vec2 target) {
  return NormalizeDeg((target - me.pos).th_deg() - me.body);
}

// the distance (m) from p to the segment a-b
double SegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = d.r2();
  const double s = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return p.dist(a + d * s);
}

// whether p lies inside the triangle a, b, c
bool InTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const auto cross = [](Vec2 o, Vec2 u, Vec2 v) {
    return (u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x);
  };
  const double d1 = cross(p, a, b), d2 = cross(p, b, c), d3 = cross(p, c, a);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

class FieldPlayer : public Agent, public TeamMember {
 public:
  FieldPlayer(const TeamConfig& config, int unum) : config_(config), unum_(unum) {}

  std::string Spec() const override { return config_.spec + "#" + std::to_string(unum_); }
  const TeamDecision& last_decision() const override { return dec_; }
  void Reset() override {
    dec_ = {};
    shooting_ = false;
    kicks_done_ = 0;
    in_breakaway_ = false;
    last_move_time_ = -100;
    mode_ = PlayMode::kNull;
    mode_cycles_ = 0;
    set_play_kicked_ = false;
    no_touch_ = false;
    budget_half_ = -1;
    spent_ = 0.0;
    pen_taker_ = 0;
    pen_taken_ = 0;
    if (striker_agent_ != nullptr) striker_agent_->Reset();
  }

 protected:
  void OnStart() override {
    const Params& p = params();
    if (config_.memo == nullptr) config_.memo = std::make_shared<TeamMemo>(p);
    planner_.emplace(p);
    shots_left_.emplace(p, ShotOptionsFor(model::IdealShot(p), Side::kLeft));
    shots_right_.emplace(p, ShotOptionsFor(shots_left_->teammate_shot(), Side::kRight));
    model::PassOptions po;
    po.safe_threshold = config_.pass_threshold;
    passes_.emplace(p, po);
    striker_options_ = StrikerOptionsOf(config_.breakaway);
    striker_agent_ = MakeStartedAgent(p, config_.breakaway);
    striker_ = dynamic_cast<BreakawayStriker*>(striker_agent_.get());
    if (striker_ != nullptr) striker_->RecordDecisions(config_.kind == TeamKind::kCmu99);
  }

  PlayerCommands Decide(const Belief& b) override {
    PlayerCommands out = DecideBody(b);
    Budget(b, out.body);
    return out;
  }
  PlayerCommands DecideBody(const Belief& b);

  // ours: the half's stamina_capacity spread over the half. The stamina a dash uses is, over
  // a half, what recovery takes from the capacity; once the dash powers sent this half run
  // ahead of capacity * (cycles into the half + kBudgetSlack) / half_time_cycles, every dash is
  // cut to 0.8 of that rate, so the player does not run out of capacity before the half ends.
  void Budget(const Belief& b, BodyCommand& body) {
    const Params& p = params();
    const int half = p.half_time_cycles();
    if (p.stamina_capacity < 0.0 || half <= 0) return;
    const int h = b.time() / half;
    if (h != budget_half_) {
      budget_half_ = h;
      spent_ = 0.0;
    }
    if (body.kind != BodyCommand::Kind::kDash) return;
    const double rate = p.stamina_capacity / half;  // per cycle
    const double allowed = rate * (b.time() - h * half + kBudgetSlack);
    if (spent_ > allowed) body.a = std::clamp(body.a, -0.4 * rate, 0.8 * rate);
    spent_ += body.a < 0.0 ? -2.0 * body.a : body.a;  // a backward dash costs double
  }

 private:
  // --- what the belief says ---
  bool Kickable(const Belief& b) const {
    const double area = params().kickable_area();
    return b.ball().pos.dist2(b.me().pos) <= area * area;
  }
  const model::ShotModel& Shots(const Belief& b) const {
    return b.side() == Side::kLeft ? *shots_left_ : *shots_right_;
  }
  // the known opponents (identified, then unidentified of their side), at most 11
  int Opponents(const Belief& b, std::array<const PlayerBelief*, 11>& out) const {
    int n = 0;
    const Side them = Opponent(b.side());
    for (int u = 1; u <= 11 && n < 11; ++u) {
      const PlayerBelief& p = b.player(them, u);
      if (p.known) out[static_cast<std::size_t>(n++)] = &p;
    }
    for (const PlayerBelief& p : b.unidentified()) {
      if (n < 11 && p.side == them) out[static_cast<std::size_t>(n++)] = &p;
    }
    return n;
  }
  // the offside line in the team's own frame (m): the second-last opponent's x
  double OffsideLine(const Belief& b) const {
    std::array<const PlayerBelief*, 11> opp{};
    const int n = Opponents(b, opp);
    double first = -kHalfLength, second = -kHalfLength;
    for (int i = 0; i < n; ++i) {
      const double x = GlobalToOwn(b.side(), opp[static_cast<std::size_t>(i)]->pos).x;
      if (x > first) {
        second = first;
        first = x;
      } else if (x > second) {
        second = x;
      }
    }
    return second;
  }
  // whether a teammate at own-frame p would be offside if passed to now
  bool Offside(const Belief& b, Vec2 own_p, double line) const {
    const double ball_x = GlobalToOwn(b.side(), b.ball().pos).x;
    return own_p.x > 0.0 && own_p.x > ball_x && own_p.x > line;
  }

  // ours: the dash power for a run of dist m (urgent: to the ball). Positioning runs are kept
  // slow enough that a half's running stays near what stamina_capacity can recover (130600
  // per 3000-cycle half: about 43 per cycle); a run for the ball is at full power while
  // stamina is high; near effort_dec_thr / recover_dec_thr it is cut to what one cycle
  // recovers, so that effort and recovery never decay.
  double DashPower(const Belief& b, bool urgent, double dist) const {
    const Params& p = params();
    const double share = b.stamina() / p.stamina_max;
    double power =
        urgent ? (share > 0.5 ? 100.0 : 70.0) : (dist > 10.0 ? 70.0 : (dist > 4.0 ? 45.0 : 25.0));
    if (share < 0.55 && !urgent) power = std::min(power, 40.0);
    // never let stamina fall to where effort and recovery decay (ours: 5% above the threshold)
    const double thr = std::max(p.effort_dec_thr, p.recover_dec_thr);
    if (share < thr + 0.08) power = std::min(power, p.stamina_inc_max);
    if (share < thr + 0.03) power = std::min(power, 10.0);  // (capacity may be spent)
    return power;
  }

  BodyCommand FaceBall(const Belief& b) const {
    const PlayerBelief& me = b.me();
    const double rel = RelDir(me, b.ball().pos);
    if (std::fabs(rel) < 10.0) return {};
    const Params& p = params();
    const double moment = rcss::TurnMomentFor(rel, me.vel.r(), p.inertia_moment);
    return BodyCommand::Turn(std::clamp(moment, p.minmoment, p.maxmoment));
  }

  // the skills' Intercept with a stamina-aware dash power
  BodyCommand Chase(const Belief& b) const {
    const Params& p = params();
    const Interception i = PredictInterception(p, b.me(), b.ball(), p.kickable_area() * 0.6);
    const Vec2 target = i.reachable ? i.point : b.ball().pos;
    const double d = b.me().pos.dist(target);
    return GoTo(p, b.me(), target, DashPower(b, true, d), d > 3.0 ? 20.0 : 10.0, 0.0);
  }

  // go to (global) spot, facing the ball once there
  void GoToSpot(const Belief& b, Vec2 spot, PlayerCommands& out) {
    const double d = b.me().pos.dist(spot);
    dec_.action = TeamAction::kPosition;
    dec_.target = spot;
    if (d < 1.0) {
      out.body = FaceBall(b);
      return;
    }
    out.body = GoTo(params(), b.me(), spot, DashPower(b, false, d), d > 5.0 ? 15.0 : 10.0, 0.5);
  }

  // the formation's spot (global), held onside for midfielders and forwards
  Vec2 FormationSpot(const Belief& b) const {
    const Vec2 ball_own = GlobalToOwn(b.side(), b.ball().pos);
    Vec2 own = config_.formation.Position(unum_, ball_own);
    const Line line = config_.formation.role(unum_).line;
    if (line == Line::kMidfield || line == Line::kForward) {
      const double limit = std::max(OffsideLine(b), ball_own.x) - 0.5;
      // forwards push up to push_up m ahead of the ball, onside (both teams)
      if (line == Line::kForward) {
        own.x = std::max(own.x, std::min(limit, ball_own.x + config_.push_up));
      }
      if (own.x > 0.0 && own.x > limit) own.x = std::max(limit, 0.0);
    }
    return OwnToGlobal(b.side(), own);
  }

  // --- the race: who goes for the ball ---
  // the unum of the field teammate who goes for the ball (0: none can), its cycles in *cycles
  int WhoGoes(const Belief& b, double* cycles) {
    if (config_.kind == TeamKind::kCmu98) {
      // cmu98: the field teammate nearest to where the ball will be in 3 cycles (no model)
      const Vec2 q = PredictBall(params(), b.ball(), 3);
      int best = 0;
      double best_d = 1e9;
      for (int u = 2; u <= 11; ++u) {
        const PlayerBelief& p = b.player(b.side(), u);
        if (!p.known || (u == unum_ && no_touch_)) continue;
        const double d = p.pos.dist(q);
        if (d < best_d) {
          best_d = d;
          best = u;
        }
      }
      return best;
    }
    // a field teammate holding the ball (within its kickable area) is the race's answer at
    // once (ideal time 0; ties to the lower unum, as the race breaks them): no race needed
    const double area = params().kickable_area();
    for (int u = 2; u <= 11; ++u) {
      const PlayerBelief& p = b.player(b.side(), u);
      if (!p.known || (u == unum_ && no_touch_)) continue;
      if (p.pos.dist2(b.ball().pos) <= area * area) {
        *cycles = 0.0;
        return u;
      }
    }
    RaceQuery& q = query_;
    q.time = b.time();
    q.ball = {b.ball().pos, b.ball().vel};
    q.mate_count = 0;
    for (int u = 2; u <= 11; ++u) {
      const PlayerBelief& p = b.player(b.side(), u);
      if (!p.known || (u == unum_ && no_touch_)) continue;
      const auto k = static_cast<std::size_t>(q.mate_count++);
      q.mates[k] = {p.estimate(), p.body, false};
      q.mate_unums[k] = u;
    }
    std::array<const PlayerBelief*, 11> opp{};
    q.opponent_count = Opponents(b, opp);
    for (int i = 0; i < q.opponent_count; ++i) {
      const PlayerBelief& p = *opp[static_cast<std::size_t>(i)];
      q.opponents[static_cast<std::size_t>(i)] = {p.estimate(), p.body, p.goalie};
    }
    const model::InterceptRace& r = config_.memo->Race(q);
    if (r.teammate.index < 0) return 0;
    *cycles = r.teammate.cycles;
    return q.mate_unums[static_cast<std::size_t>(r.teammate.index)];
  }

  // --- the ball holder's options ---
  struct Shot {
    bool valid = false;
    model::ShotPlan plan;
    Vec2 target;
    double margin = model::kNever;
    model::ShotInput input;
  };
  // the shot the player would make now at the goal shots attacks in at most max_kicks kicks,
  // rated as it would make it (striker.cc's ShotContext)
  Shot RateShot(const Belief& b, bool rate) const {
    return RateShotAt(b, Shots(b), rate, striker_options_.max_shot_kicks);
  }
  Shot RateShotAt(const Belief& b, const model::ShotModel& shots, bool rate, int max_kicks) const {
    Shot s;
    const PlayerBelief* g = b.OpponentGoalie();
    const Vec2 ball = b.ball().pos;
    const int chosen = g != nullptr ? shots.ChooseTarget(ball, g->pos) : (ball.y > 0.0 ? 0 : 1);
    s.target = shots.targets()[static_cast<std::size_t>(chosen)];
    if (striker_options_.noise_z > 0.0) {
      const Params& params = this->params();
      const double sd =
          model::LateralNoiseSd(params, shots.teammate_shot().speed, ball.dist(s.target));
      const double half = params.goal_width * 0.5;
      const double inset = std::min(
          half, Params::kGoalPostRadius + params.ball_size + striker_options_.noise_z * sd);
      const double y = std::copysign(half - inset, s.target.y);
      if (std::fabs(y) < std::fabs(s.target.y)) s.target.y = y;
    }
    s.plan = planner_->Plan(KickStateOf(b), s.target, max_kicks);
    s.valid = s.plan.valid;
    if (!s.valid || !rate || g == nullptr) return s;
    s.input.ball = s.plan.release;
    s.input.speed = s.plan.speed;
    s.input.kick_cycles = s.plan.kicks;
    s.input.goalie = g->estimate();
    s.input.goalie_body = g->body;
    s.margin = shots.ExplainAt(s.input, s.target).shot_margin();
    return s;
  }

  // Whether kick (a body command) releases the ball: the ball, as the belief predicts it after
  // the kick (rcssserver's kick and move, no noise), is out of the kicker's kickable area the
  // next cycle. A plan's final kick whose ball stays at the kicker's feet (a re-planned rest of
  // a shot after the ball was disturbed: the one kick left cannot send it off) releases nothing:
  // the kick after it that does is the shot's release.
  bool Releases(const Belief& b, const BodyCommand& kick) const {
    if (kick.kind != BodyCommand::Kind::kKick) return false;
    const Params& p = params();
    const PlayerBelief& me = b.me();
    const BallBelief& ball = b.ball();
    const Vec2 rel = ball.pos - me.pos;
    const double power = std::clamp(kick.a, p.minpower, p.maxpower);
    const double dir = std::clamp(kick.b, p.minmoment, p.maxmoment);
    const double eff =
        rcss::KickAccel(p, power, rcss::KickDirDiff(rel, me.body), rcss::KickDistBall(p, rel.r()));
    Vec2 accel = Vec2::FromPolarDeg(eff, me.body + dir);
    if (accel.r() > p.ball_accel_max) accel = accel.with_length(p.ball_accel_max);
    Vec2 vel = ball.vel + accel;
    if (vel.r() > p.ball_speed_max) vel = vel.with_length(p.ball_speed_max);
    const double area = p.kickable_area();
    return (ball.pos + vel).dist2(me.pos + me.vel) > area * area;
  }

  // starts the hard shot s (its first kick now; the rest over the next cycles)
  void StartShot(const Belief& b, const Shot& s, PlayerCommands& out) {
    out.body = BodyCommand::Kick(s.plan.first_power, s.plan.first_dir);
    committed_ = s.plan;
    shot_target_ = s.target;
    kicks_done_ = 1;
    shooting_ = s.plan.kicks > 1;
    dec_.action = TeamAction::kShoot;
    dec_.kicked = true;
    dec_.release = s.plan.kicks == 1 && Releases(b, out.body);
    dec_.target = s.target;
    dec_.speed = s.plan.speed;
    if (s.margin != model::kNever) dec_.shot_margin = s.margin;
    shot_margin_ = s.margin;
  }

  bool ContinueShot(const Belief& b, PlayerCommands& out) {
    model::ShotPlan plan;
    bool replanned = false;
    out.body = FollowShot(*planner_, b, committed_, kicks_done_, shot_target_, &plan, &replanned);
    if (!plan.valid) {
      shooting_ = false;
      return false;
    }
    if (replanned) {
      committed_ = plan;
      kicks_done_ = 0;
    }
    ++kicks_done_;
    dec_.action = TeamAction::kShoot;
    dec_.kicked = true;
    dec_.target = shot_target_;
    dec_.speed = plan.speed;
    dec_.shot_margin = shot_margin_;  // the shot's kicks carry the margin it was decided on
    if (plan.kicks == 1) {
      // the plan's final kick; the shot is over whether or not the ball leaves with it
      dec_.release = Releases(b, out.body);
      shooting_ = false;
    }
    return true;
  }

  // the speed (m/cycle) a pass over dist should leave with: it arrives at about kPassArrival
  double PassSpeed(double dist) const {
    const Params& p = params();
    return std::min(p.ball_speed_max, kPassArrival + dist * (1.0 - p.ball_decay));
  }

  struct PassChoice {
    bool found = false;
    int receiver = 0;
    Vec2 target;
    double speed = 0.0;
    double margin = model::kNever;
    BodyCommand kick;
  };

  // Sends the pass c (found): its kick, recorded as the pass releasing the ball to its receiver.
  void SendPass(const PassChoice& c, PlayerCommands& out) {
    out.body = c.kick;
    dec_.action = TeamAction::kPass;
    dec_.kicked = dec_.release = true;
    dec_.receiver = c.receiver;
    dec_.target = c.target;
    dec_.speed = c.speed;
  }

  // the one-kick pass to teammate unum at reception (global, m), rated by the ideal-opponent
  // pass model as it will be sent (the speed the kick achieves)
  PassChoice RatePass(const Belief& b, int unum, bool geometric) {
    return RatePassTo(b, unum, b.player(b.side(), unum).pos, geometric);
  }
  PassChoice RatePassTo(const Belief& b, int unum, Vec2 target, bool geometric) {
    PassChoice c;
    const PlayerBelief& r = b.player(b.side(), unum);
    const double dist = b.ball().pos.dist(target);
    double speed = 0.0;
    const BodyCommand kick =
        KickToward(params(), b.me(), b.ball(), target, PassSpeed(dist), &speed);
    if (speed < 1.0) return c;  // one kick cannot send it fast enough to rate it
    c.receiver = unum;
    c.target = target;
    c.speed = speed;
    c.kick = kick;
    std::array<const PlayerBelief*, 11> opp{};
    const int n = Opponents(b, opp);
    if (geometric) {
      // cmu98: no opponent within 3 m of the pass segment (ours)
      for (int i = 0; i < n; ++i) {
        if (SegmentDistance(opp[static_cast<std::size_t>(i)]->pos, b.ball().pos, target) < 3.0) {
          return c;
        }
      }
      c.found = true;
      return c;
    }
    std::array<model::InterceptPlayer, 11> ops{};
    for (int i = 0; i < n; ++i) {
      const PlayerBelief& p = *opp[static_cast<std::size_t>(i)];
      ops[static_cast<std::size_t>(i)] = {p.estimate(), p.body, p.goalie};
    }
    model::PassInput in;
    in.ball = b.ball().pos;
    in.speed = speed;
    in.kick_cycles = 1;
    in.reception = target;
    in.receiver = {r.estimate(), r.body, false};
    in.opponents = std::span<const model::InterceptPlayer>(ops.data(), static_cast<std::size_t>(n));
    const model::PassExplain e = passes_->Explain(in);
    c.margin = e.pass_margin;
    c.found = e.safe();
    return c;
  }

  // the best safe pass: candidates scored by forward progress (never the goalie, never an
  // offside receiver), at most kMaxPassCandidates rated; forward_only: only receivers ahead
  PassChoice BestPass(const Belief& b, bool geometric, bool backward_ok) {
    const Side side = b.side();
    const Vec2 ball_own = GlobalToOwn(side, b.ball().pos);
    const double line = OffsideLine(b);
    std::array<const PlayerBelief*, 11> opp{};
    const int no = Opponents(b, opp);
    std::array<std::pair<double, int>, 11> cand{};
    int n = 0;
    for (int u = 2; u <= 11; ++u) {
      if (u == unum_) continue;
      const PlayerBelief& p = b.player(side, u);
      if (!p.known) continue;
      const Vec2 own = GlobalToOwn(side, p.pos);
      const double d = own.dist(ball_own);
      if (d < 4.0 || d > 40.0) continue;
      if (Offside(b, own, line)) continue;
      const double progress = own.x - ball_own.x;
      if (!backward_ok && progress < -5.0) continue;
      // ours: forward progress, plus how open the receiver stands, less length beyond 25 m
      double open = 8.0;
      for (int i = 0; i < no; ++i) {
        open = std::min(open, opp[static_cast<std::size_t>(i)]->pos.dist(p.pos));
      }
      cand[static_cast<std::size_t>(n++)] = {progress + 2.0 * open - 0.2 * std::max(0.0, d - 25.0),
                                             u};
    }
    std::sort(cand.begin(), cand.begin() + n,
              [](const auto& a, const auto& c) { return a.first > c.first; });
    PassChoice best;
    int rated = 0;  // pass model evaluations (direct and through balls)
    for (int i = 0; i < std::min(n, kMaxPassCandidates) && rated < kMaxPassRatings; ++i) {
      const int u = cand[static_cast<std::size_t>(i)].second;
      const PassChoice c = RatePass(b, u, geometric);
      ++rated;
      if (c.found) return c;  // the best-scored safe one
      if (!best.found && best.receiver == 0) best = c;
      if (geometric) continue;
      // ours: a through ball into the space ahead of the receiver, away from its marker
      const PlayerBelief& r = b.player(side, u);
      const Vec2 own = GlobalToOwn(side, r.pos);
      Vec2 away{1.0, 0.0};
      if (const PlayerBelief* m = b.NearestOpponent(r.pos); m != nullptr) {
        const Vec2 from = own - GlobalToOwn(side, m->pos);
        if (from.r() > 1e-6) away = (away + from.with_length(1.0)).with_length(1.0);
      }
      Vec2 lead = own + away * kLeadDistance;
      lead.x = std::clamp(lead.x, -kHalfLength + 2.0, kHalfLength - 2.0);
      lead.y = std::clamp(lead.y, -kHalfWidth + 2.0, kHalfWidth - 2.0);
      if (Offside(b, lead, line) || lead.dist(ball_own) < 4.0) continue;
      if (rated >= kMaxPassRatings) break;
      const PassChoice l = RatePassTo(b, u, OwnToGlobal(side, lead), false);
      ++rated;
      if (l.found) return l;
    }
    best.found = false;
    return best;
  }

  // a clearing kick upfield, toward the side away from the opponents
  bool Clear(const Belief& b, PlayerCommands& out) {
    const Side side = b.side();
    const Vec2 ball_own = GlobalToOwn(side, b.ball().pos);
    std::array<const PlayerBelief*, 11> opp{};
    const int n = Opponents(b, opp);
    double best_score = -1e9;
    Vec2 best_target;
    for (const double dy : {-20.0, -10.0, 0.0, 10.0, 20.0}) {
      const Vec2 own{std::min(ball_own.x + 30.0, kHalfLength - 2.0),
                     std::clamp(ball_own.y + dy, -kHalfWidth + 4.0, kHalfWidth - 4.0)};
      const Vec2 g = OwnToGlobal(side, own);
      double clearance = 20.0;
      for (int i = 0; i < n; ++i) {
        clearance = std::min(
            clearance, SegmentDistance(opp[static_cast<std::size_t>(i)]->pos, b.ball().pos, g));
      }
      const double score = clearance - 0.05 * std::fabs(dy);
      if (score > best_score) {
        best_score = score;
        best_target = g;
      }
    }
    double speed = 0.0;
    const BodyCommand kick =
        KickToward(params(), b.me(), b.ball(), best_target, params().ball_speed_max, &speed);
    if (speed < 0.8) return false;
    out.body = kick;
    dec_.action = TeamAction::kClear;
    dec_.kicked = true;
    dec_.release = true;
    dec_.target = best_target;
    dec_.speed = speed;
    return true;
  }

  void Hold(const Belief& b, PlayerCommands& out) {
    // turn toward the attacked goal, keeping the ball (ours)
    dec_.action = TeamAction::kHold;
    const PlayerBelief& me = b.me();
    const double rel = RelDir(me, rcss::AttackedGoal(b.side()));
    const Params& p = params();
    out.body = BodyCommand::Turn(std::clamp(rcss::TurnMomentFor(rel, me.vel.r(), p.inertia_moment),
                                            p.minmoment, p.maxmoment));
  }

  // where a dribble heads: the goal when near it, else a point 10 m ahead
  Vec2 DribbleTarget(const Belief& b) const {
    const Vec2 goal = rcss::AttackedGoal(b.side());
    if (b.ball().pos.dist(goal) < 25.0) return goal;
    const Vec2 own = GlobalToOwn(b.side(), b.ball().pos);
    const Vec2 ahead{std::min(own.x + 10.0, kHalfLength - 5.0),
                     std::clamp(own.y * 0.85, -kHalfWidth + 5.0, kHalfWidth - 5.0)};
    return OwnToGlobal(b.side(), ahead);
  }

  void Dribbling(const Belief& b, PlayerCommands& out) {
    const Vec2 t = DribbleTarget(b);
    out.body = Dribble(params(), b, t, kDribbleSpeed);
    dec_.action = TeamAction::kDribble;
    dec_.kicked = out.body.kind == BodyCommand::Kind::kKick;
    dec_.target = t;
  }

  // A tackle of a ball an opponent controls, when rcssserver's success probability is at least
  // kTackleProbability and no opponent could make it a foul (FoulRef's checkFoul: an opponent
  // with the ball kickable between the tackler and the ball, facing within 90 deg of the
  // tackle's line); the ball pushed toward the attacked goal.
  bool Tackle(const Belief& b, PlayerCommands& out) {
    const Params& p = params();
    const PlayerBelief& me = b.me();
    const Vec2 ball = b.ball().pos;
    const double area = p.kickable_area();
    std::array<const PlayerBelief*, 11> opp{};
    const int n = Opponents(b, opp);
    bool controlled = false;
    const Vec2 line = ball - me.pos;
    const double ball_dist = line.r();
    for (int i = 0; i < n; ++i) {
      const PlayerBelief& o = *opp[static_cast<std::size_t>(i)];
      if (o.pos.dist(ball) > area) continue;
      controlled = true;
      // a foul risk: in front of the tackler, no farther than the ball, near the line
      const Vec2 rel = (o.pos - me.pos).rotated(-line.th());
      const bool facing = std::fabs(NormalizeDeg(o.body - line.th_deg())) <= 90.0 + 5.0;
      if (rel.x >= -0.1 && o.pos.dist(me.pos) <= ball_dist + 0.3 &&
          std::fabs(rel.y) <= 2.0 * p.player_size + 0.3 && facing) {
        return false;
      }
    }
    if (!controlled) return false;
    const Vec2 rel = line.rotated(-Deg2Rad(me.body));
    const double td = rel.x > 0.0 ? p.tackle_dist : p.tackle_back_dist;
    if (td <= 1e-5) return false;
    const double fail = std::pow(std::fabs(rel.x) / td, p.tackle_exponent) +
                        std::pow(std::fabs(rel.y) / p.tackle_width, p.tackle_exponent);
    if (1.0 - fail < kTackleProbability) return false;
    const double dir =
        std::clamp(RelDir(me, rcss::AttackedGoal(b.side())), p.minmoment, p.maxmoment);
    out.body = BodyCommand::Tackle(dir, false);
    dec_.action = TeamAction::kTackle;
    dec_.target = OwnToGlobal(b.side(), {kHalfLength, 0.0});
    return true;
  }

  bool Breakaway(const Belief& b, PlayerCommands& out);
  void WithBall99(const Belief& b, PlayerCommands& out);
  void WithBall98(const Belief& b, PlayerCommands& out);
  void SetPlay(const Belief& b, Side taker_side, PlayerCommands& out);
  bool FreeKickShot(const Belief& b, PlayerCommands& out);
  void Position(const Belief& b, PlayerCommands& out);
  int PenaltyCandidate(const Belief& b) const;
  void PenaltyModeChange(const Belief& b, PlayMode from, PlayMode to);
  void Penalty(const Belief& b, PlayerCommands& out);
  void TakePenalty(const Belief& b, PlayerCommands& out);

  TeamConfig config_;
  int unum_;
  TeamDecision dec_;
  // built by OnStart:
  std::optional<model::KickPlanner> planner_;
  std::optional<model::ShotModel> shots_left_, shots_right_;
  std::optional<model::PassModel> passes_;
  StrikerOptions striker_options_;
  std::unique_ptr<Agent> striker_agent_;
  BreakawayStriker* striker_ = nullptr;
  RaceQuery query_;
  // the shot being made
  bool shooting_ = false;
  model::ShotPlan committed_;
  int kicks_done_ = 0;
  Vec2 shot_target_;
  double shot_margin_ = model::kNever;  // the shot's rated margin when it was decided
  // the breakaway being played (its striker delegated to)
  bool in_breakaway_ = false;
  int breakaway_kicks_ = 0;                  // the striker's shot kicks sent, as of the last cycle
  int breakaway_time_ = -1;                  // the last cycle it delegated
  int breakaway_shot_time_ = -1;             // the decision time of the striker's shot record then
  double breakaway_margin_ = model::kNever;  // the striker's shot_margin when it decided to shoot
  Vec2 breakaway_aim_;                       // and its aim
  bool breakaway_shooting_ = false;  // that cycle's kick began or continued an unreleased shot
  // play modes
  int last_move_time_ = -100;
  PlayMode mode_ = PlayMode::kNull;
  int mode_cycles_ = 0;  // cycles (Decide calls) in mode_
  bool set_play_kicked_ = false;
  // after its set-play kick: the taker may not touch the ball before another player has
  bool no_touch_ = false;
  bool no_touch_fresh_ = false;  // no_touch_ began with the last cycle's kick
  BallBelief prev_ball_;
  // the penalty shoot-out: our taker of the current penalty (0: none) and the field players
  // who have taken one (bit unum; cleared once all ten have), as the referee counts them
  int pen_taker_ = 0;
  unsigned pen_taken_ = 0;
  // the stamina budget of the half
  int budget_half_ = -1;
  double spent_ = 0.0;  // dash power sent this half
};

bool FieldPlayer::Breakaway(const Belief& b, PlayerCommands& out) {
  const Params& p = params();
  std::array<Vec2, 11> mates{}, opps{};
  int nm = 0, me_index = -1;
  for (int u = 1; u <= 11; ++u) {
    const PlayerBelief& q = b.player(b.side(), u);
    if (!q.known) continue;
    if (u == unum_) me_index = nm;
    mates[static_cast<std::size_t>(nm++)] = q.pos;
  }
  std::array<const PlayerBelief*, 11> opp{};
  const int no = Opponents(b, opp);
  for (int i = 0; i < no; ++i)
    opps[static_cast<std::size_t>(i)] = opp[static_cast<std::size_t>(i)]->pos;
  const model::BreakawayExplain e = model::OurBreakaway(
      p, b.ball().pos, std::span<const Vec2>(mates.data(), static_cast<std::size_t>(nm)),
      std::span<const Vec2>(opps.data(), static_cast<std::size_t>(no)), b.side());
  const bool mine = e.breakaway() && e.controlling_teammate == me_index;
  // in the middle of the striker's multi-kick shot: keep delegating while the ball is kickable
  const bool mid_shot = in_breakaway_ && breakaway_shooting_ && breakaway_time_ == b.time() - 1;
  if (!mine && !mid_shot) {
    in_breakaway_ = false;
    return false;
  }
  if (!in_breakaway_) {
    striker_agent_->Reset();
    in_breakaway_ = true;
    breakaway_kicks_ = 0;
    breakaway_shot_time_ = -1;
  }
  breakaway_time_ = b.time();
  out = striker_agent_->Act(b);
  dec_.action = TeamAction::kBreakaway;
  dec_.breakaway = mine;
  dec_.kicked = out.body.kind == BodyCommand::Kind::kKick;
  const std::optional<ShotRecord> after = striker_ != nullptr ? striker_->shot() : std::nullopt;
  // a kick of the striker's shot: its record has a kick more than last cycle, or is a new
  // shot's (decided this cycle: a shot after one that did not get away starts at one kick)
  const bool new_shot = after.has_value() && after->time != breakaway_shot_time_;
  const int kicks = after.has_value() ? after->kicks : 0;
  const int release_time = after.has_value() ? after->release_time : -1;
  dec_.breakaway_shot = dec_.kicked && (new_shot ? kicks > 0 : kicks > breakaway_kicks_);
  // the release: the striker's final kick (release_time), if the ball gets away with it
  dec_.release = dec_.breakaway_shot && release_time == b.time() && Releases(b, out.body);
  if (dec_.breakaway_shot && after.has_value()) dec_.speed = after->model_speed;
  breakaway_kicks_ = kicks;
  breakaway_shot_time_ = after.has_value() ? after->time : -1;
  // the target: the shot's aim (cmu99's record) or the goal centre (the striker's dribble
  // point across the goal's front is its own); the shot's kicks carry the margin and the aim
  // of the cycle it decided to shoot (the striker records nothing in the middle of a shot)
  dec_.target = rcss::AttackedGoal(b.side());
  if (config_.kind == TeamKind::kCmu99 && striker_ != nullptr) {
    if (const DecisionRecord* r = striker_->last_decision(); r != nullptr) {
      dec_.shot_margin = r->shot_margin;
      if (r->shoot) {
        dec_.target = r->aim;
        breakaway_margin_ = r->shot_margin;
        breakaway_aim_ = r->aim;
      }
    } else if (dec_.breakaway_shot) {
      dec_.shot_margin = breakaway_margin_;
      dec_.target = breakaway_aim_;
    }
  }
  // the striker is between its shot's first and final kick
  breakaway_shooting_ = dec_.breakaway_shot && release_time != b.time();
  if (dec_.release) in_breakaway_ = false;  // the shot is away: a new breakaway starts afresh
  return true;
}

void FieldPlayer::WithBall99(const Belief& b, PlayerCommands& out) {
  const Vec2 goal = rcss::AttackedGoal(b.side());
  const double goal_dist = b.ball().pos.dist(goal);
  Shot shot;
  const bool near = goal_dist <= config_.shot_range;
  if (near) {
    // b) rate its own shot as it would make it; better-shot(k) over the field teammates
    shot = RateShot(b, true);
    dec_.shot_margin = shot.margin;
    if (shot.valid && shot.margin != model::kNever) {
      std::array<Vec2, 11> mates{};
      std::array<int, 11> unums{};
      int n = 0;
      const double line = OffsideLine(b);
      for (int u = 2; u <= 11; ++u) {
        const PlayerBelief& p = b.player(b.side(), u);
        if (u == unum_ || !p.known) continue;
        if (Offside(b, GlobalToOwn(b.side(), p.pos), line)) continue;
        mates[static_cast<std::size_t>(n)] = p.pos;
        unums[static_cast<std::size_t>(n++)] = u;
      }
      const int k = Shots(b).BestPass(
          shot.input, std::span<const Vec2>(mates.data(), static_cast<std::size_t>(n)),
          config_.better_shot_diff);
      if (k >= 0) {
        const int unum = unums[static_cast<std::size_t>(k)];
        dec_.better_shot = unum;
        const PassChoice c = RatePass(b, unum, false);
        dec_.pass_margin = c.margin;
        if (c.found) {
          SendPass(c, out);
          return;
        }
      }
      // shoot on shot-margin
      if (shot.margin < config_.shoot_margin) {
        StartShot(b, shot, out);
        return;
      }
    }
  }
  // c) dribble while cycles-to-steal says the nearest opponent cannot steal
  const PlayerBelief* opp = b.NearestOpponent(b.me().pos);
  bool can_dribble = true;
  if (opp != nullptr) {
    model::StealOptions so;
    so.kick_away_cycles = config_.kick_away;
    so.dribble_threshold = config_.dribble_threshold;
    const model::StealExplain s =
        model::CyclesToSteal(params(), b.ball().pos, b.me().pos, opp->estimate(), so);
    dec_.steal_margin = s.margin();
    can_dribble = s.margin() < config_.dribble_threshold;
  }
  if (can_dribble) {
    Dribbling(b, out);
    return;
  }
  // d) the pass the opponents cannot reach first
  const PassChoice c = BestPass(b, false, true);
  if (c.found) {
    SendPass(c, out);
    dec_.pass_margin = c.margin;
    return;
  }
  if (c.receiver != 0 && dec_.pass_margin == model::kNever) dec_.pass_margin = c.margin;
  // e) the shot it rated, else clear, else hold
  if (near && shot.valid) {
    StartShot(b, shot, out);
    return;
  }
  if (!Clear(b, out)) Hold(b, out);
}

void FieldPlayer::WithBall98(const Belief& b, PlayerCommands& out) {
  const Vec2 goal = rcss::AttackedGoal(b.side());
  const Vec2 ball = b.ball().pos;
  const double goal_dist = ball.dist(goal);
  // shots by distance, or by the number of opponents between ball and goal
  bool shoot = goal_dist <= config_.shot_distance;
  std::array<const PlayerBelief*, 11> opp{};
  const int n = Opponents(b, opp);
  if (!shoot && goal_dist <= config_.far_shot_distance) {
    const Params& p = params();
    const Vec2 post1{goal.x, p.goal_width * 0.5}, post2{goal.x, -p.goal_width * 0.5};
    int between = 0;
    for (int i = 0; i < n; ++i) {
      if (InTriangle(opp[static_cast<std::size_t>(i)]->pos, ball, post1, post2)) ++between;
    }
    shoot = between <= config_.max_between;
  }
  const bool near = goal_dist <= config_.shot_range;
  // dribble while no opponent is within dribble_clear
  bool clear_around = true;
  for (int i = 0; i < n; ++i) {
    if (opp[static_cast<std::size_t>(i)]->pos.dist(b.me().pos) < config_.dribble_clear) {
      clear_around = false;
    }
  }
  if (shoot || near) {
    if (!shoot && clear_around) {
      Dribbling(b, out);
      return;
    }
    const Shot s = RateShot(b, false);
    if (s.valid) {
      StartShot(b, s, out);
      return;
    }
    Dribbling(b, out);
    return;
  }
  if (clear_around) {
    Dribbling(b, out);
    return;
  }
  const PassChoice c = BestPass(b, true, true);
  if (c.found) {
    SendPass(c, out);
    return;
  }
  if (!Clear(b, out)) Hold(b, out);
}

void FieldPlayer::Position(const Belief& b, PlayerCommands& out) {
  Vec2 spot = FormationSpot(b);
  const Side sp = SetPlaySide(b.play_mode());
  if (sp != Side::kNeutral && sp != b.side()) {
    // the opponents' set play: keep clear of the ball
    const Vec2 ball = b.ball().pos;
    if (spot.dist(ball) < kSetPlayClear) {
      Vec2 away = spot - ball;
      if (away.r() < 1e-6) away = OwnToGlobal(b.side(), {-1.0, 0.0});
      spot = ball + away.with_length(kSetPlayClear);
      spot.x = std::clamp(spot.x, -kHalfLength, kHalfLength);
      spot.y = std::clamp(spot.y, -kHalfWidth, kHalfWidth);
    }
  }
  GoToSpot(b, spot, out);
}

void FieldPlayer::SetPlay(const Belief& b, Side taker_side, PlayerCommands& out) {
  const PlayMode mode = b.play_mode();
  if (taker_side != b.side()) {
    Position(b, out);
    return;
  }
  const Vec2 ball = b.ball().pos;
  // the goalie takes its goal kicks and its free kick after a catch
  const PlayerBelief& goalie = b.player(b.side(), 1);
  const bool goal_kick = mode == PlayMode::kGoalKickLeft || mode == PlayMode::kGoalKickRight;
  const bool free_kick = mode == PlayMode::kFreeKickLeft || mode == PlayMode::kFreeKickRight;
  if (goal_kick || (free_kick && goalie.known && goalie.pos.dist(ball) < 2.0 &&
                    std::fabs(GlobalToOwn(b.side(), ball).x) > kHalfLength - 17.0)) {
    Position(b, out);
    return;
  }
  const bool kick_off = mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight;
  // the taker: the formation's kick-off taker (unum 10), else the field player nearest the ball
  int taker = 10;
  if (!kick_off) {
    double best = 1e9;
    for (int u = 2; u <= 11; ++u) {
      const PlayerBelief& p = b.player(b.side(), u);
      if (!p.known) continue;
      const double d = p.pos.dist(ball);
      if (d < best - 1e-9) {
        best = d;
        taker = u;
      }
    }
  }
  if (taker != unum_) {
    Position(b, out);
    return;
  }
  dec_.set_play = true;
  if (set_play_kicked_) {
    // kicked already (the mode has not changed yet): stand
    dec_.action = TeamAction::kNone;
    return;
  }
  if (!Kickable(b)) {
    dec_.action = TeamAction::kIntercept;
    dec_.target = ball;
    out.body = GoTo(params(), b.me(), ball, DashPower(b, true, 10.0), 10.0, 0.0);
    return;
  }
  if (mode_cycles_ < kSetPlayWait) {
    dec_.action = TeamAction::kHold;
    out.body = FaceBall(b);
    return;
  }
  if (free_kick && FreeKickShot(b, out)) {
    set_play_kicked_ = true;
    no_touch_ = params().free_kick_faults != 0.0;
    no_touch_fresh_ = true;
    prev_ball_ = b.ball();
    return;
  }
  // one kick: a safe pass, else a long ball forward
  PassChoice c = BestPass(b, config_.kind == TeamKind::kCmu98, true);
  if (!c.found && kick_off) {
    // the kick-off: back or sideways to a teammate
    for (const int u : {7, 8, 6, 9, 3, 4}) {
      if (b.player(b.side(), u).known) {
        c = RatePass(b, u, true);
        c.found = c.receiver != 0;
        if (c.found) break;
      }
    }
  }
  if (!c.found && mode_cycles_ < kSetPlayWait + kSetPlayPassWait) {
    // no safe pass yet: wait a few cycles more for a receiver to get free
    dec_.action = TeamAction::kHold;
    out.body = FaceBall(b);
    return;
  }
  if (c.found) {
    SendPass(c, out);
    if (config_.kind == TeamKind::kCmu99) dec_.pass_margin = c.margin;
  } else if (!Clear(b, out)) {
    Hold(b, out);
    return;
  }
  dec_.kicked = dec_.release = true;
  set_play_kicked_ = true;
  no_touch_ = params().free_kick_faults != 0.0;
  no_touch_fresh_ = true;
  prev_ball_ = b.ball();
}

// A direct free kick near the opponent goal (ball within shot_range): the one-kick shot (a
// set play's taker kicks once: never a multi-kick shot, rcssserver's free_kick_faults) when
// cmu99's shot-margin, rated on exactly that kick, is below shoot_margin, or within cmu98's
// shot_distance. False (no kick) otherwise.
bool FieldPlayer::FreeKickShot(const Belief& b, PlayerCommands& out) {
  const double goal_dist = b.ball().pos.dist(rcss::AttackedGoal(b.side()));
  if (goal_dist > config_.shot_range) return false;
  const bool cmu99 = config_.kind == TeamKind::kCmu99;
  const Shot s = RateShotAt(b, Shots(b), cmu99, 1);
  if (cmu99) dec_.shot_margin = s.margin;
  if (!s.valid || s.plan.kicks != 1) return false;
  if (cmu99 ? !(s.margin < config_.shoot_margin) : goal_dist > config_.shot_distance) return false;
  StartShot(b, s, out);
  shooting_ = false;
  return true;
}

// our field player nearest the ball who has not taken a penalty (ties to the lower unum), 0
// for none: the referee's candidate taker (PenaltyRef::getCandidateTaker)
int FieldPlayer::PenaltyCandidate(const Belief& b) const {
  int best = 0;
  double best_d = 1e18;
  for (int u = 2; u <= 11; ++u) {
    const PlayerBelief& p = b.player(b.side(), u);
    if (!p.known || (pen_taken_ >> u & 1U) != 0) continue;
    const double d = p.pos.dist2(b.ball().pos);
    if (d < best_d) {
      best_d = d;
      best = u;
    }
  }
  return best;
}

// Our penalty's taker, chosen alike by every teammate from the same belief: at our setup the
// candidate (the one nearest the ball), kept while the others walk past the ball; at ready the
// one standing at the ball (the referee may have placed its own candidate there), and when
// the penalty is kicked (ready to taken) it has taken one.
void FieldPlayer::PenaltyModeChange(const Belief& b, PlayMode from, PlayMode to) {
  const Side side = PenaltySide(to);
  if (side != b.side()) {
    if (!IsPenaltyShootOut(to)) pen_taker_ = 0;
    return;
  }
  if (IsPenaltySetup(to)) {
    constexpr unsigned kAllField = 0xFFCU;  // bits 2..11
    if ((pen_taken_ & kAllField) == kAllField) pen_taken_ = 0;
    pen_taker_ = PenaltyCandidate(b);
  } else if (IsPenaltyReady(to)) {
    const PlayerBelief* t = pen_taker_ != 0 ? &b.player(b.side(), pen_taker_) : nullptr;
    if (t == nullptr || !t->known || t->pos.dist(b.ball().pos) > 2.0 + 1e-6) {
      pen_taker_ = PenaltyCandidate(b);
    }
  } else if (IsPenaltyTaken(to) && IsPenaltyReady(from) && pen_taker_ != 0) {
    pen_taken_ |= 1U << pen_taker_;
  }
}

// The shoot-out: our taker takes our penalty; everybody else waits in the centre circle (the
// referee's rule: only the taker may leave it, nobody else may kick).
void FieldPlayer::Penalty(const Belief& b, PlayerCommands& out) {
  const PlayMode mode = b.play_mode();
  if (PenaltySide(mode) == b.side() && pen_taker_ == unum_) {
    TakePenalty(b, out);
    return;
  }
  shooting_ = false;
  const double r = b.side() == Side::kLeft ? kPenaltyCircleLeft : kPenaltyCircleRight;
  GoToSpot(b, Vec2::FromPolarDeg(r, 36.0 * (unum_ - 2) + (b.side() == Side::kLeft ? 0.0 : 18.0)),
           out);
}

// The taker: at the ball in setup (no kick: a kick in setup is a foul), then from ready on it
// dribbles at the shoot-out's goal (the one on the ball's half) and shoots the shot it would
// make there (the same rated hard shot as in play): cmu99 when its shot-margin is below
// shoot_margin or the goalie coming out could steal the ball (or at kPenaltyLastDistance),
// cmu98 at kPenaltyShotDistance or with the goalie near, either at the latest
// kPenaltyLastCycles before pen_taken_wait runs out; one kick from the spot when the taker
// may kick only once (pen_allow_mult_kicks 0).
void FieldPlayer::TakePenalty(const Belief& b, PlayerCommands& out) {
  const Params& p = params();
  const PlayMode mode = b.play_mode();
  const Vec2 ball = b.ball().pos;
  const Vec2 goal{ball.x >= 0.0 ? kHalfLength : -kHalfLength, 0.0};
  if (IsPenaltySetup(mode)) {
    shooting_ = false;
    GoToSpot(b, ball + (ball - goal).with_length(kPenaltyBehind), out);
    dec_.set_play = true;
    return;
  }
  if (IsPenaltyTaken(mode) && p.pen_allow_mult_kicks == 0.0) {
    shooting_ = false;
    return;  // kicked: a second kick would be a foul
  }
  const bool kickable = Kickable(b);
  if (!kickable) {
    shooting_ = false;
    out.body = Chase(b);
    dec_.action = TeamAction::kIntercept;
    dec_.target = ball;
    return;
  }
  if (shooting_ && ContinueShot(b, out)) return;
  shooting_ = false;
  const model::ShotModel& shots = goal.x > 0.0 ? *shots_left_ : *shots_right_;
  const bool cmu99 = config_.kind == TeamKind::kCmu99;
  const bool once = p.pen_allow_mult_kicks == 0.0;
  const Shot s = RateShotAt(b, shots, cmu99, once ? 1 : striker_options_.max_shot_kicks);
  if (cmu99) dec_.shot_margin = s.margin;
  const double goal_dist = ball.dist(goal);
  const int left = IsPenaltyTaken(mode) ? static_cast<int>(p.pen_taken_wait) - mode_cycles_
                                        : static_cast<int>(p.pen_taken_wait);
  // the goalie coming out: cmu99 shoots once it could steal the ball within kPenaltySteal
  // cycles (cycles-to-steal, the paper's second breakaway condition), cmu98 once it is within
  // dribble_clear of the taker
  bool goalie_near = false;
  if (const PlayerBelief* g = b.OpponentGoalie(); g != nullptr) {
    goalie_near = cmu99 ? model::CyclesToSteal(p, ball, b.me().pos, g->estimate()).cycles_to_steal <
                              kPenaltySteal
                        : g->pos.dist(b.me().pos) < config_.dribble_clear;
  }
  const bool shoot =
      once || left <= kPenaltyLastCycles || goalie_near ||
      (cmu99 ? (goal_dist <= config_.shot_range && s.margin < config_.shoot_margin) ||
                   goal_dist <= kPenaltyLastDistance
             : goal_dist <= kPenaltyShotDistance);
  if (shoot && s.valid) {
    StartShot(b, s, out);
    return;
  }
  out.body = Dribble(p, b, goal, kPenaltyDribbleSpeed);
  dec_.action = TeamAction::kDribble;
  dec_.kicked = out.body.kind == BodyCommand::Kind::kKick;
  dec_.target = goal;
}

PlayerCommands FieldPlayer::DecideBody(const Belief& b) {
  PlayerCommands out;
  dec_ = {};
  dec_.time = b.time();
  const PlayMode mode = b.play_mode();
  if (mode != mode_) {
    PenaltyModeChange(b, mode_, mode);
    mode_ = mode;
    mode_cycles_ = 0;
    set_play_kicked_ = false;
    if (mode != PlayMode::kPlayOn) no_touch_ = false;
  } else {
    ++mode_cycles_;
  }
  if (mode != PlayMode::kPlayOn) {
    if (!IsPenaltyReady(mode) && !IsPenaltyTaken(mode)) shooting_ = false;  // (a taker's shot)
    in_breakaway_ = false;
  }
  // the taker's ban on a second touch ends when someone else touches the ball
  if (no_touch_ && mode == PlayMode::kPlayOn) {
    const Params& p = params();
    const Vec2 expected = prev_ball_.vel * p.ball_decay;
    const double tol = 0.1 + 0.1 * prev_ball_.vel.r();
    // (the first cycle after its own kick the ball's velocity is that kick's)
    bool touched = !no_touch_fresh_ && b.ball().vel.dist(expected) > tol;
    no_touch_fresh_ = false;
    const double near = p.kickable_area() + 0.2;
    for (int s = 0; s < kMaxPlayers && !touched; ++s) {
      const PlayerBelief& q = b.identified()[static_cast<std::size_t>(s)];
      if (!q.known || (q.side == b.side() && q.unum == unum_)) continue;
      if (q.pos.dist(b.ball().pos) <= near) touched = true;
    }
    if (touched) no_touch_ = false;
    prev_ball_ = b.ball();
  }

  if (mode == PlayMode::kBeforeKickOff || mode == PlayMode::kAfterGoalLeft ||
      mode == PlayMode::kAfterGoalRight) {
    // who kicks off next: before the first kick-off left, after half time right (the halves
    // alternate), after a goal the conceding side
    bool we_kick_off = false;
    if (mode == PlayMode::kBeforeKickOff) {
      const int half = std::max(1, params().half_time_cycles());
      const Side next = (b.time() / half) % 2 == 0 ? Side::kLeft : Side::kRight;
      we_kick_off = next == b.side();
    } else {
      const Side scorer = mode == PlayMode::kAfterGoalLeft ? Side::kLeft : Side::kRight;
      we_kick_off = scorer != b.side();
    }
    const Vec2 own = config_.formation.KickOffPosition(unum_, we_kick_off);
    const Vec2 me_own = GlobalToOwn(b.side(), b.me().pos);
    if (me_own.dist(own) > 0.5 && b.time() - last_move_time_ >= 3) {
      out.body = BodyCommand::Move(own.x, own.y);
      last_move_time_ = b.time();
      dec_.action = TeamAction::kMove;
      dec_.target = OwnToGlobal(b.side(), own);
    } else {
      out.body = FaceBall(b);
    }
    return out;
  }
  if (mode == PlayMode::kTimeOver) return out;
  if (IsPenaltyShootOut(mode)) {
    Penalty(b, out);
    return out;
  }
  const Side sp = SetPlaySide(mode);
  if (sp != Side::kNeutral) {
    SetPlay(b, sp, out);
    return out;
  }
  if (mode != PlayMode::kPlayOn) {
    Position(b, out);  // a stoppage: the ball is dead
    return out;
  }

  const bool kickable = Kickable(b) && !no_touch_;
  if (shooting_) {
    if (kickable && ContinueShot(b, out)) return out;
    shooting_ = false;
  }
  if (kickable) {
    if (Breakaway(b, out)) return out;
    if (config_.kind == TeamKind::kCmu99) {
      WithBall99(b, out);
    } else {
      WithBall98(b, out);
    }
    return out;
  }
  in_breakaway_ = false;
  if (!no_touch_ && Tackle(b, out)) return out;
  double cycles = model::kNever;
  const int goer = WhoGoes(b, &cycles);
  if (goer == unum_) {
    out.body = Chase(b);
    dec_.action = TeamAction::kIntercept;
    dec_.target = b.ball().pos;
    if (config_.kind == TeamKind::kCmu99) dec_.intercept_cycles = cycles;
    return out;
  }
  Position(b, out);
  return out;
}

}  // namespace

std::unique_ptr<Agent> MakeFieldPlayer(const TeamConfig& config, int unum) {
  if (unum < 2 || unum > 11) {
    throw StrategyError("MakeFieldPlayer: uniform number " + std::to_string(unum) +
                        " is not 2..11");
  }
  return std::make_unique<FieldPlayer>(config, unum);
}

}  // namespace imbbop::agent::detail

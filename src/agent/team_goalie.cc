// The goalie of the teams of eleven (unum 1): positioning between ball and goal, catching (never
// a ball a teammate kicked last: the back-pass rule), going for the ball, running out on
// their-breakaway as CMUnited-99 did, the free kick after its catch (goalie moves, then one kick)
// and its side's goal kicks.
//
// Which numbers are CMUnited's and which are ours (cmunited-teams.md):
//  - CMUnited-99's option defaults: goalie_comes_out (true), goalie_opponent_dist_to_block 15 m
//    (block an opponent with the ball within this distance of the goalie on their-breakaway;
//    our block is a run at the ball to take it, RunOut),
//    goalie_always_block_dist 11 m (block an opponent with the ball this near whether or not it
//    is a breakaway), goalie_catch_wait_time 2 cycles (wait after the catch before moving), the
//    their-breakaway cone's min_distance 12 m; the paper's their-breakaway predicate.
//  - rcssserver's: the penalty and goal areas, goalie_max_moves, catch_ban_cycle, drop_ball_time,
//    the catch rectangle, the goal kick's ball placement.
//  - Ours: the guard point (detail::Goalie::GuardPoint's distance rule, 0.15 of the ball's
//    distance from the goal centre, 1.5 to 5 m out, but on the bisector of the angle the posts
//    make at the ball rather than on the line to the goal centre: the same line for a central
//    ball, the near post covered for a ball at an angle); the run-out on their-breakaway (go
//    for the ball once it is within kRunOutDist, 24 m, of the goal centre: the paper's goalie
//    strategy 2; CMUnited's block distances also start it); the touch detector's kick-strength
//    and bounce tests; the move after the
//    catch (one move, to kHoldSpot: 2.5 m inside the area line, 14 m off the centre line, on
//    the side with fewer opponents); the waits (a kick from kSpreadWait cycles after the catch,
//    the clear at the latest kKickBy); the pass candidates and clear directions; cmu98's
//    distance rule (kCmu98Reach, kOpenDistance); the stamina threshold; the touch detector's
//    noise allowance; the lock on chasing its own kick (kOwnKickLock). CMUnited's
//    CP_our_breakaway_kickable_buffer (1.5 m) is used for their-breakaway too. A clear that
//    would leave the ball running into its own goal (a fast shot one kick cannot send up the
//    pitch) is replaced by the push that keeps it out; when no push does, the ball is caught
//    even if the touch detector thinks a teammate kicked it last (it cannot tell a defender
//    beside the shooter from the shooter: at worst the referee's back-pass free kick).
//  - The shoot-out: rcssserver's rules (the goal nearest the ball is the one played on; the
//    referee places the taker side's goalie); the defending goalie guards, then plays the ball
//    as in play once the penalty is taken.
// Both kinds use the their-breakaway cone (a geometric predicate, no ideal model); only cmu99
// uses the ideal interception model (who goes for the ball) and the pass model (the kick after
// a catch); cmu98 decides by distances and records no model value.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "imbbop/agent/skills.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/pass.h"
#include "imbbop/sim/formulas.h"
#include "team_internal.h"

namespace imbbop::agent::detail {
namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;              // m, 52.5
constexpr double kHalfWidth = Params::kPitchWidth * 0.5;                // m, 34
constexpr double kAreaLine = kHalfLength - Params::kPenaltyAreaLength;  // m, 36 (own frame -36)
constexpr double kAreaHalfWidth = Params::kPenaltyAreaWidth * 0.5;      // m, 20.16

// CMUnited-99's option defaults (cmunited-teams.md)
constexpr double kOpponentDistToBlock = 15.0;  // m, CP_goalie_opponent_dist_to_block
constexpr double kAlwaysBlockDist = 11.0;      // m, CP_goalie_always_block_dist
constexpr int kCatchWaitTime = 2;              // cycles, CP_goalie_catch_wait_time
constexpr double kTheirConeMinDist = 12.0;     // m, CP_our_breakaway_min_cone_dist_wid (their)
// m, CP_our_breakaway_kickable_buffer: a player "has" the ball within its kickable area + this
// (CMUnited's for our-breakaway; we use it for their-breakaway too, so that a dribbler who has
// just pushed the ball ahead still counts as its holder)
constexpr double kBreakawayKickableBuffer = 1.5;

// ours
constexpr double kHoldSpotX = -kAreaLine - 2.5;  // m, own frame: the move after a catch, 2.5 m
constexpr double kHoldSpotY = 14.0;              // inside the area line and 6 m inside its side
constexpr int kSpreadWait = 6;         // cycles after the catch: first cycle a kick may be sent
constexpr int kKickBy = 12;            // cycles after the catch: the clear is sent by then
constexpr int kGoalKickBy = 25;        // cycles into a goal kick: kick whatever one kick achieves
constexpr double kCmu98Reach = 15.0;   // m: cmu98 goes for a ball this near (in its area)
constexpr double kOpenDistance = 6.0;  // m: cmu98 passes to a teammate this open, at least
constexpr double kMinPassDist = 8.0;   // m: no pass to a nearer teammate
constexpr double kMaxPassDist = 45.0;  // m: nor to a farther one
constexpr int kOwnKickLock = 30;       // cycles: after its own kick in play it leaves the ball
                                       //   to the others this long (unless a shot comes)
constexpr double kMinPlayPassShare = 0.8;  // a pass in play needs this share of its speed
constexpr double kTouchNoise = 0.03;       // m/cycle: velocity change below this + 2 ball_rand |v|
                                           //   is noise, not a touch
// m: on their-breakaway the goalie goes for the ball once it is this near the goal centre: the
// paper's goalie strategy 2 (runout(at=24), src/agent/goalie_runout.cc), the best of the
// breakaway study's three goalies against every striker strategy
constexpr double kRunOutDist = 24.0;

// the kick giving the ball acceleration a (the power capped at maxpower)
BodyCommand KickForAccel(const Params& p, const PlayerBelief& me, Vec2 ball, Vec2 a) {
  const Vec2 rel = ball - me.pos;
  const double rate = rcss::KickPowerRate(p, rcss::KickDirDiff(rel, me.body),
                                          std::max(0.0, rcss::KickDistBall(p, rel.r())));
  const double power = rate > 0.0 ? std::min(a.r() / rate, p.maxpower) : p.maxpower;
  return BodyCommand::Kick(power, NormalizeDeg(a.th_deg() - me.body));
}

// whether own-frame point p lies inside the own penalty area shrunk by margin (m)
bool InOwnArea(Vec2 p, double margin = 0.0) {
  return p.x <= -kAreaLine - margin && p.x >= -kHalfLength + margin &&
         std::fabs(p.y) <= kAreaHalfWidth - margin;
}

// The point of the own goal line (own frame, m) the bisector of the angle the posts make at the
// ball (own frame) meets; the goal centre for a ball on or behind the line.
Vec2 BisectorFoot(const Params& p, Vec2 ball) {
  const double hw = p.goal_width * 0.5;
  const Vec2 centre{-kHalfLength, 0.0};
  if (ball.x <= -kHalfLength + 0.1) return centre;
  const Vec2 u = (Vec2{-kHalfLength, hw} - ball).with_length(1.0) +
                 (Vec2{-kHalfLength, -hw} - ball).with_length(1.0);
  if (u.x >= -1e-9) return centre;
  const double t = (-kHalfLength - ball.x) / u.x;
  return {-kHalfLength, std::clamp(ball.y + u.y * t, -hw, hw)};
}

// The guard point (own frame, m) for the ball at ball (own frame): on the posts' bisector,
// 0.15 of the ball's distance from the goal centre out from the goal line (1.5 to 5 m), within
// the goal area's width.
Vec2 GuardPointOwn(const Params& p, Vec2 ball) {
  const Vec2 foot = BisectorFoot(p, ball);
  const double r = std::clamp(0.15 * ball.dist(Vec2{-kHalfLength, 0.0}), 1.5, 5.0);
  const Vec2 to_ball = ball - foot;
  Vec2 g = to_ball.r() > 1e-6 ? foot + to_ball.with_length(r) : foot + Vec2{r, 0.0};
  g.x = std::max(g.x, -kHalfLength + 0.5);
  g.y = std::clamp(g.y, -Params::kGoalAreaWidth * 0.5, Params::kGoalAreaWidth * 0.5);
  return g;
}

// Who touched the ball last, from the belief history: the ball's velocity leaving its decay
// prediction while players were within reach of it (kick or tackle) means one of them touched
// it. Mirrors the referee's back-passer bookkeeping (docs/rcssserver-rules.md 4.7): the last
// kicker and the one before, cleared at every change to a mode other than play_on. Only kicks
// and tackles make a passer; a collision (the ball bounced back off a player) does not, and a
// cycle in which both teams touched the ball clears the passers: so a velocity change that no
// teammate's kick could give (too strong a push for its kick power rate at the ball's place)
// was an opponent's (alone or with the teammate's: either way the catch is allowed). When a
// teammate's kick could explain it, the teammate is taken to have kicked (never catch a
// teammate's kick).
class TouchTracker {
 public:
  enum class Who : std::uint8_t { kNone, kOpponent, kTeammate, kMe };

  void Reset() {
    valid_ = false;
    last_ = before_ = Who::kNone;
    other_since_mark_ = true;
  }
  Who last() const { return last_; }
  // Whether the referee would accept a catch now (no back pass): nobody of ours kicked last,
  // or the goalie itself did right after an opponent.
  bool CatchAllowed() const {
    return last_ == Who::kNone || last_ == Who::kOpponent ||
           (last_ == Who::kMe && before_ == Who::kOpponent);
  }
  // Someone other than the goalie touched the ball since Mark() (the set-play taker's lock).
  bool OtherTouchedSinceMark() const { return other_since_mark_; }
  void Mark() { other_since_mark_ = false; }

  void Update(const Params& p, const Belief& b) {
    const BallBelief& ball = b.ball();
    if (valid_ && ball.age == 0 && prev_ball_age_ == 0) Detect(p, b);
    if (b.play_mode() != prev_mode_ && b.play_mode() != PlayMode::kPlayOn) {
      last_ = before_ = Who::kNone;
    }
    // keep this cycle's state for the next
    valid_ = true;
    prev_mode_ = b.play_mode();
    prev_ball_pos_ = ball.pos;
    prev_ball_vel_ = ball.vel;
    prev_ball_age_ = ball.age;
    count_ = 0;
    const auto keep = [&](const PlayerBelief& q, bool me) {
      if (!q.known || q.side == Side::kNeutral || count_ >= kMaxPlayers) return;
      pos_[count_] = q.pos;
      body_[count_] = q.body;
      who_[count_] = me ? Who::kMe : q.side == b.side() ? Who::kTeammate : Who::kOpponent;
      ++count_;
    };
    for (const PlayerBelief& q : b.identified()) {
      keep(q, q.side == b.side() && q.unum == b.unum());
    }
    for (const PlayerBelief& q : b.unidentified()) keep(q, false);
  }

 private:
  void Detect(const Params& p, const Belief& b) {
    const Vec2 predicted = prev_ball_vel_ * p.ball_decay;
    const Vec2 dv = b.ball().vel - predicted;
    const double threshold = kTouchNoise + 2.0 * p.ball_rand * prev_ball_vel_.r();
    if (dv.r() <= threshold) return;
    // the push a kick would have given (the ball's velocity is (v + accel + noise) * decay)
    // and what the noise of the ball and of a kick could add to it
    const double push = (b.ball().vel * (1.0 / p.ball_decay) - prev_ball_vel_).r();
    const double push_slack = kTouchNoise + 2.0 * p.ball_rand * b.ball().vel.r() / p.ball_decay +
                              p.kick_rand * p.ball_accel_max;
    // a bounce: the ball sent back at about a tenth of its speed (rcssserver's collision,
    // vel * -0.1), not a kick
    const bool bounce = predicted.r() > 0.3 &&
                        b.ball().vel.dot(predicted) < -0.5 * b.ball().vel.r() * predicted.r() &&
                        b.ball().vel.r() <= 0.15 * predicted.r() + 0.02 &&
                        b.ball().vel.r() >= 0.05 * predicted.r();
    // who could have touched it: the ball within its kickable area last cycle, or within its
    // tackle rectangle (tackle_dist ahead of its body, tackle_width to either side)
    const double kick2 = p.kickable_area() * p.kickable_area();
    bool mate = false, me = false, opp = false, opp_collision = false;
    const double overlap = p.player_size + p.ball_size + 0.05;
    for (int i = 0; i < count_; ++i) {
      const Vec2 rel = prev_ball_pos_ - pos_[i];
      const bool kickable = rel.r2() <= kick2;
      if (!kickable) {
        const Vec2 local = rel.rotated(-Deg2Rad(body_[i]));
        if (local.x <= 0.0 || local.x > p.tackle_dist || std::fabs(local.y) > p.tackle_width) {
          continue;
        }
      }
      switch (who_[i]) {
        case Who::kTeammate: {
          // a bounce off a teammate keeps the passers (the referee's ballTouched); a push
          // stronger than its kick could give was not its kick alone (a tackle: any push)
          if (bounce && pos_[i].dist(b.ball().pos) <= overlap + prev_ball_vel_.r()) break;
          const double rate =
              kickable ? rcss::KickPowerRate(p, rcss::KickDirDiff(rel, body_[i]),
                                             std::max(0.0, rcss::KickDistBall(p, rel.r())))
                       : 1e9;
          if (push > std::min(rate * p.maxpower, p.ball_accel_max) + push_slack) break;
          mate = true;
          break;
        }
        case Who::kMe:
          me = true;
          break;
        default:
          opp = true;
          // a collision leaves the ball on the player, nearly stopped (vel * -0.1): it is no
          // kick (the referee keeps the last kicker)
          if (b.ball().vel.r() <= 0.15 * predicted.r() + 0.02 &&
              pos_[i].dist(b.ball().pos) <= overlap + prev_ball_vel_.r()) {
            opp_collision = true;
          }
          break;
      }
    }
    if (mate) {
      Set(Who::kTeammate);
      other_since_mark_ = true;
    } else if (me) {
      Set(Who::kMe);
    } else if (opp && !opp_collision) {
      Set(Who::kOpponent);
      other_since_mark_ = true;
    } else if (opp) {
      other_since_mark_ = true;  // touched all the same (the taker's lock ends)
    }
  }
  void Set(Who w) {
    if (w != last_) before_ = last_;
    last_ = w;
  }

  bool valid_ = false;
  PlayMode prev_mode_ = PlayMode::kNull;
  Vec2 prev_ball_pos_, prev_ball_vel_;
  int prev_ball_age_ = 0;
  std::array<Vec2, kMaxPlayers> pos_{};     // m, last cycle's players
  std::array<double, kMaxPlayers> body_{};  // deg, their bodies
  std::array<Who, kMaxPlayers> who_{};
  int count_ = 0;
  Who last_ = Who::kNone;
  Who before_ = Who::kNone;
  bool other_since_mark_ = true;
};

// The players the goalie sees, as model inputs (no allocation: fixed arrays).
struct Players {
  std::array<model::InterceptPlayer, kMaxPlayers> opp{};
  std::array<Vec2, kMaxPlayers> opp_pos{};
  int n_opp = 0;
  std::array<model::InterceptPlayer, kMaxPlayers> mate{};  // field teammates
  std::array<Vec2, kMaxPlayers> mate_pos{};
  std::array<int, kMaxPlayers> mate_unum{};  // 0: seen without its number
  int n_mate = 0;
  std::array<Vec2, kMaxPlayers> ours_pos{};  // every player of ours, the goalie included
  int n_ours = 0;

  void Fill(const Belief& b) {
    n_opp = n_mate = n_ours = 0;
    const auto add = [&](const PlayerBelief& q) {
      if (!q.known || q.side == Side::kNeutral) return;
      if (q.side != b.side()) {
        if (n_opp >= kMaxPlayers) return;
        opp[n_opp] = {q.estimate(), q.body, q.goalie};
        opp_pos[n_opp++] = q.pos;
        return;
      }
      if (n_ours < kMaxPlayers) ours_pos[n_ours++] = q.pos;
      if (q.unum == b.unum() || n_mate >= kMaxPlayers) return;
      mate[n_mate] = {q.estimate(), q.body, q.goalie};
      mate_pos[n_mate] = q.pos;
      mate_unum[n_mate++] = q.unum;
    };
    for (const PlayerBelief& q : b.identified()) add(q);
    for (const PlayerBelief& q : b.unidentified()) add(q);
  }
};

class TeamGoalie : public Agent, public TeamMember {
 public:
  explicit TeamGoalie(const TeamConfig& config) : config_(config) {}

  std::string Spec() const override {
    return (config_.spec.empty() ? std::string(TeamKindName(config_.kind)) : config_.spec) + "#1";
  }
  const TeamDecision& last_decision() const override { return decision_; }

  void Reset() override {
    decision_ = TeamDecision{};
    touches_.Reset();
    hold_start_ = -1;
    moves_ = 0;
    goal_kick_start_ = -1;
    taker_lock_ = false;
    own_kick_time_ = -1;
    prev_mode_ = PlayMode::kNull;
  }

 protected:
  void OnStart() override {
    const Params& p = params();
    intercept_.emplace(p, model::InterceptOptions{});
    model::PassOptions po;
    po.safe_threshold = config_.pass_threshold;
    pass_.emplace(p, po);
    control_params_ = p;
    control_params_.kickable_margin += kBreakawayKickableBuffer;
  }

  PlayerCommands Decide(const Belief& b) override;

 private:
  bool Cmu99() const { return config_.kind == TeamKind::kCmu99; }
  // the frame of the goal it defends (its own side's, but in a shoot-out the penalty goal's)
  Vec2 Own(Vec2 global) const { return GlobalToOwn(frame_, global); }
  Vec2 Global(Vec2 own) const { return OwnToGlobal(frame_, own); }

  BodyCommand Position(const Belief& b);
  BodyCommand HeldBall(const Belief& b);
  BodyCommand GoalKick(const Belief& b);
  // The ball in play (play_on, or a shoot-out's penalty once taken, shootout): catch, clear,
  // go for it, block, or guard.
  BodyCommand InPlay(const Belief& b, bool shootout);
  // The catch in the shoot-out (any mode, inside the penalty goal's area), or kNone.
  BodyCommand ShootOutCatch(const Belief& b) const;
  // Whether the ball is shot at the goal it defends (detail::Goalie::ShotAtGoal's rule).
  bool ShotAtGoal(const Belief& b) const;
  // The ball's velocity after KickToward(target) achieved achieved (0: none achievable).
  Vec2 KickedVelocity(const Belief& b, Vec2 target, double achieved) const;
  // Whether the ball from pos with velocity vel (global) would cross its own goal line between
  // the posts.
  bool EntersOwnGoal(Vec2 pos, Vec2 vel) const;
  // A penalty of the shoot-out (the goal nearest the ball is the one played on).
  BodyCommand Penalty(const Belief& b);
  // The kick of a pass or a clearance from where the ball is (kickable), filling decision_.
  BodyCommand KickOut(const Belief& b, bool set_play);
  // Whether to go for the ball in play (and decision_.intercept_cycles for cmu99).
  bool GoForBall(const Belief& b);
  // Whether to run out and take the ball from an opponent who has it: on their-breakaway once
  // the ball is within kRunOutDist of the goal centre or its holder within
  // goalie_opponent_dist_to_block of the goalie; always with the holder within
  // goalie_always_block_dist.
  bool RunOut(const Belief& b) const;
  // The run to the ball (reach m): to the earliest point of its path it can reach before the
  // path crosses the own goal line, else to the point of the path nearest to it.
  BodyCommand InterceptBall(const Belief& b, double reach);
  // The dash power for a run that is not urgent (stamina-aware).
  double EasyPower(const Belief& b, double dist) const;

  TeamConfig config_;
  TeamDecision decision_;
  TouchTracker touches_;
  Players seen_;
  std::optional<model::InterceptModel> intercept_;
  std::optional<model::PassModel> pass_;
  Params control_params_;  // params with the breakaway's kickable buffer (control judged wider)
  Side side_ = Side::kLeft;
  Side frame_ = Side::kLeft;  // the side whose goal it defends this cycle (Own, Global)
  int hold_start_ = -1;       // cycles: when the goalie was first seen holding the ball
  int moves_ = 0;             // moves sent while holding it
  int goal_kick_start_ = -1;  // cycles: when its side's goal kick started
  bool taker_lock_ = false;   // it took a set play: no touch until another player's
  int own_kick_time_ = -1;    // cycles: its last kick in play (it does not chase its own kick)
  bool clear_enters_goal_ = false;  // KickOut's last clear leaves the ball's path in its goal
  PlayMode prev_mode_ = PlayMode::kNull;
};

double TeamGoalie::EasyPower(const Belief& b, double dist) const {
  const Params& p = params();
  // below this stamina a dash would lower effort soon: dash no more than is recovered (ours)
  const double low = p.effort_dec_thr * p.stamina_max + 1500.0;
  if (b.stamina() < low) return std::min(60.0, p.stamina_inc_max * 1.2);
  return dist > 2.0 ? 100.0 : 50.0;
}

BodyCommand TeamGoalie::Position(const Belief& b) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  // the guard point: on the posts' bisector a few m out, within the goal area's width
  const Vec2 guard = Global(GuardPointOwn(p, Own(b.ball().pos)));
  decision_.action = TeamAction::kPosition;
  decision_.target = guard;
  const double dist = me.pos.dist(guard);
  if (dist < 0.5) {
    const double diff = NormalizeDeg((b.ball().pos - me.pos).th_deg() - me.body);
    return BodyCommand::Turn(std::fabs(diff) > 10.0 ? diff : 0.0);
  }
  return GoTo(p, me, guard, EasyPower(b, dist), 15.0, 0.5);
}

bool TeamGoalie::RunOut(const Belief& b) const {
  const Vec2 ball = b.ball().pos;
  const std::span<const Vec2> opp(seen_.opp_pos.data(), seen_.n_opp);
  const std::span<const Vec2> ours(seen_.ours_pos.data(), seen_.n_ours);
  // an opponent has the ball (within its kickable area + the buffer) and none of ours has it
  // on its foot (kickable)
  const int holder_i = model::ControllingPlayer(control_params_, ball, opp);
  if (holder_i < 0 || model::ControllingPlayer(params(), ball, ours) >= 0) return false;
  const double d = opp[holder_i].dist(b.me().pos);
  if (d <= kAlwaysBlockDist) return true;
  // their-breakaway: controlling-opponent / controlling-teammate and
  // teammates-in-breakaway-cone from the opponents' view (OurBreakaway with the lists swapped,
  // attacking our goal, min_distance 12, control with the buffer)
  const bool near =
      d <= kOpponentDistToBlock || Own(ball).dist(Vec2{-kHalfLength, 0.0}) <= kRunOutDist;
  return near &&
         model::OurBreakaway(control_params_, ball, opp, ours, Opponent(frame_), kTheirConeMinDist)
             .breakaway();
}

BodyCommand TeamGoalie::InterceptBall(const Belief& b, double reach) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  // the cycles until the ball's path crosses the own goal line (60 if it never does)
  const double line_x = rcss::OwnGoal(frame_).x;
  const double s = line_x > 0.0 ? 1.0 : -1.0;
  int to_line = 60;
  Vec2 pos = ball.pos, vel = ball.vel;
  for (int k = 0; k < 60; ++k) {
    if (s * pos.x >= kHalfLength) {
      to_line = k;
      break;
    }
    rcss::InertiaStep(pos, vel, p.ball_decay);
  }
  const Vec2 end = pos;  // where the path crosses the line (or is after 60 cycles)
  const Interception i = PredictInterception(p, me, ball, reach, std::max(0, to_line - 1));
  Vec2 target;
  if (i.reachable) {
    target = i.point;
  } else {
    // block: the point of the path (ball -> end) nearest to the goalie
    const Vec2 path = end - ball.pos;
    const double len2 = path.r2();
    const double t = len2 > 1e-9 ? std::clamp((me.pos - ball.pos).dot(path) / len2, 0.0, 1.0) : 0.0;
    target = ball.pos + path * t;
  }
  decision_.target = target;
  const double tolerance = me.pos.dist(target) > 3.0 ? 20.0 : 10.0;
  return GoTo(p, me, target, 100.0, tolerance, 0.0);
}

bool TeamGoalie::GoForBall(const Belief& b) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  // a teammate with the ball on its foot keeps it
  const double area = p.kickable_area();
  for (int i = 0; i < seen_.n_mate; ++i) {
    if (seen_.mate_pos[i].dist2(ball.pos) <= area * area) return false;
  }
  if (Cmu99()) {
    // ideal interception (IMBBOP): go when no opponent could be there sooner and the
    // interception point lies inside the own penalty area
    const model::BallState bs{ball.pos, ball.vel};
    const model::InterceptPlayer mine{me.estimate(), me.body, true};
    const model::InterceptExplain ex = intercept_->Explain(mine, bs);
    if (!ex.reachable()) return false;
    double best_opp = model::kNever;
    for (int i = 0; i < seen_.n_opp; ++i) {
      best_opp = std::min(best_opp, intercept_->Cycles(seen_.opp[i], bs));
    }
    if (ex.cycles > best_opp || !InOwnArea(Own(ex.point))) return false;
    decision_.intercept_cycles = ex.cycles;
    decision_.target = ex.point;
    return true;
  }
  // cmu98: distance rule: the ball inside the area, near, and the goalie nearer than every
  // opponent
  if (!InOwnArea(Own(ball.pos))) return false;
  const double d = me.pos.dist(ball.pos);
  if (d > kCmu98Reach) return false;
  for (int i = 0; i < seen_.n_opp; ++i) {
    if (seen_.opp_pos[i].dist(ball.pos) < d) return false;
  }
  decision_.target = ball.pos;
  return true;
}

BodyCommand TeamGoalie::KickOut(const Belief& b, bool set_play) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  const Vec2 ball_own = Own(ball.pos);
  // the offside line: the second-last opponent's own-frame x (a receiver beyond it, the ball
  // and the halfway line is offside)
  double last = -kHalfLength, second = -kHalfLength;
  for (int i = 0; i < seen_.n_opp; ++i) {
    const double x = Own(seen_.opp_pos[i]).x;
    if (x > second) second = x;
    if (second > last) std::swap(second, last);
  }
  const double offside_x = std::max({0.0, ball_own.x, second});
  clear_enters_goal_ = false;
  decision_.set_play = set_play;
  decision_.kicked = true;
  decision_.release = true;

  int best = -1;
  double best_speed = 0.0, best_score = -1e9, best_margin = model::kNever;
  Vec2 best_target;
  BodyCommand best_cmd;
  for (int i = 0; i < seen_.n_mate; ++i) {
    const Vec2 q = seen_.mate_pos[i];
    const Vec2 q_own = Own(q);
    const double dist = q.dist(ball.pos);
    if (seen_.mate_unum[i] == 0 || seen_.mate[i].goalie) continue;
    if (q_own.x > offside_x - 0.5) continue;  // offside (or about to be)
    if (InOwnArea(q_own, -2.0)) continue;     // no pass inside (or near) the area
    if (dist < kMinPassDist || dist > kMaxPassDist) continue;
    if (Cmu99()) {
      // rate exactly the kick sent: KickToward's achieved speed, at the full one-kick speed
      // and at the speed leaving about 1 m/cycle at the receiver
      const double decay = p.ball_decay;
      const double gentle = std::min(p.ball_speed_max, dist * (1.0 - decay) + 1.0);
      for (const double want : {p.ball_speed_max, gentle}) {
        double achieved = 0.0;
        const BodyCommand cmd = KickToward(p, me, ball, q, want, &achieved);
        if (achieved <= 0.1 || (!set_play && achieved < kMinPlayPassShare * want)) continue;
        model::PassInput in;
        in.ball = ball.pos;
        in.speed = achieved;
        in.kick_cycles = 1;
        in.reception = q;
        in.receiver = seen_.mate[i];
        in.opponents = std::span<const model::InterceptPlayer>(
            seen_.opp.data(), std::min<std::size_t>(seen_.n_opp, model::kMaxPassOpponents));
        const model::PassExplain ex = pass_->Explain(in);
        if (!ex.safe()) continue;
        // prefer the receiver farthest up the pitch, then the larger margin
        const double margin = std::min(ex.pass_margin, 20.0);
        const double score = q_own.x + 0.5 * margin;
        if (score > best_score) {
          best_score = score;
          best = i;
          best_speed = achieved;
          best_margin = ex.pass_margin;
          best_target = q;
          best_cmd = cmd;
        }
      }
    } else {
      // cmu98: the most open teammate (the nearest opponent to it farthest away), if open
      double open = 1e9;
      for (int k = 0; k < seen_.n_opp; ++k) open = std::min(open, seen_.opp_pos[k].dist(q));
      if (open < kOpenDistance) continue;
      const double score = std::min(open, 20.0) + 0.2 * q_own.x;
      if (score > best_score) {
        const double want = std::min(p.ball_speed_max, dist * (1.0 - p.ball_decay) + 1.0);
        double achieved = 0.0;
        const BodyCommand cmd = KickToward(p, me, ball, q, want, &achieved);
        if (achieved <= 0.1 || (!set_play && achieved < kMinPlayPassShare * want)) continue;
        best_score = score;
        best = i;
        best_speed = achieved;
        best_target = q;
        best_cmd = cmd;
      }
    }
  }
  if (best >= 0) {
    decision_.action = TeamAction::kPass;
    decision_.receiver = seen_.mate_unum[best];
    decision_.target = best_target;
    decision_.speed = best_speed;
    decision_.pass_margin = Cmu99() ? best_margin : model::kNever;
    return best_cmd;
  }
  // a clear up the pitch, toward the wing with fewer opponents (the ball's own side unless it is
  // central): of the directions 0, +-15, ... +-75 deg from straight up the pitch, the one with
  // the best score: the speed one kick gives it, weighted by how far up the pitch it points, a
  // little extra for the wing, less for an opponent within 20 m near the line of the kick
  int left = 0, right = 0;
  for (int i = 0; i < seen_.n_opp; ++i) (Own(seen_.opp_pos[i]).y < 0.0 ? left : right)++;
  double wing = ball_own.y >= 0.0 ? 1.0 : -1.0;
  if (std::fabs(ball_own.y) < 5.0) wing = right <= left ? 1.0 : -1.0;
  double best_clear = -1e9, best_achieved = 0.0;
  Vec2 best_clear_target;
  BodyCommand best_clear_cmd;
  for (int k = -5; k <= 5; ++k) {
    const Vec2 dir = Vec2::FromPolarDeg(1.0, 15.0 * k);  // own frame
    const Vec2 target = Global(ball_own + dir * 30.0);
    double achieved = 0.0;
    const BodyCommand cmd = KickToward(p, me, ball, target, p.ball_speed_max, &achieved);
    // the speed up the pitch counts: a fast kick to the side of the area is no clearance
    double score = achieved * (0.5 + 0.5 * dir.x) + 0.3 * wing * dir.y;
    for (int i = 0; i < seen_.n_opp; ++i) {
      const Vec2 to = Own(seen_.opp_pos[i]) - ball_own;
      const double r = to.r();
      if (r < 20.0 && r > 1e-6 && to.dot(dir) > r * std::cos(Deg2Rad(15.0))) score -= 0.8;
    }
    if (score > best_clear) {
      best_clear = score;
      best_achieved = achieved;
      best_clear_target = target;
      best_clear_cmd = cmd;
    }
  }
  // a fast ball toward its goal that one kick cannot send up the pitch: KickToward then only
  // pushes it along the chosen direction and the ball may still run in (the goalie's weak
  // "clear" of a shot it may not catch, the own goals of whole games). If the chosen kick
  // leaves the ball's path in the goal mouth, the push (the kick's full acceleration in any
  // direction) that keeps it out, the fastest up the pitch; if none does, the one leaving the
  // ball slowest toward the goal.
  clear_enters_goal_ = EntersOwnGoal(ball.pos, KickedVelocity(b, best_clear_target, best_achieved));
  if (clear_enters_goal_) {
    const Vec2 rel = ball.pos - me.pos;
    const double rate = rcss::KickPowerRate(p, rcss::KickDirDiff(rel, me.body),
                                            std::max(0.0, rcss::KickDistBall(p, rel.r())));
    const double accel = std::min(rate * p.maxpower, p.ball_accel_max);
    double best_push = -1e9;
    for (int k = 0; k < 24; ++k) {
      const Vec2 a = Vec2::FromPolarDeg(accel, 15.0 * k);
      Vec2 v = ball.vel + a;
      if (v.r() > p.ball_speed_max) v = v.with_length(p.ball_speed_max);
      const Vec2 v_own = Own(v);
      const double score = EntersOwnGoal(ball.pos, v) ? -100.0 + v_own.x : v_own.x;
      if (score > best_push) {
        best_push = score;
        clear_enters_goal_ = score < -50.0;
        best_clear_target = ball.pos + v * 10.0;
        best_achieved = v.r();
        best_clear_cmd = KickForAccel(p, me, ball.pos, a);
      }
    }
  }
  decision_.action = TeamAction::kClear;
  decision_.target = best_clear_target;
  decision_.speed = best_achieved;
  return best_clear_cmd;
}

Vec2 TeamGoalie::KickedVelocity(const Belief& b, Vec2 target, double achieved) const {
  // KickToward's outcome: the speed achieved toward target, or (none achievable) the ball's
  // velocity plus the kick's full acceleration toward target (capped at ball_speed_max)
  const Params& p = params();
  const BallBelief& ball = b.ball();
  const Vec2 u = (target - ball.pos).with_length(1.0);
  if (achieved > 0.0) return u * achieved;
  const Vec2 rel = ball.pos - b.me().pos;
  const double rate = rcss::KickPowerRate(p, rcss::KickDirDiff(rel, b.me().body),
                                          std::max(0.0, rcss::KickDistBall(p, rel.r())));
  Vec2 v = ball.vel + u * std::min(rate * p.maxpower, p.ball_accel_max);
  if (v.r() > p.ball_speed_max) v = v.with_length(p.ball_speed_max);
  return v;
}

bool TeamGoalie::EntersOwnGoal(Vec2 pos, Vec2 vel) const {
  // the ball from pos with velocity vel (rcssserver's decay, no one in its way) crosses its own
  // goal line between the posts (with a metre's allowance for the noise)
  const Params& p = params();
  const Vec2 q = Own(pos), v = Own(vel);
  if (v.x >= 0.0) return false;
  const double dx = q.x + kHalfLength;
  if (dx < 0.0 || dx > -v.x / (1.0 - p.ball_decay)) return false;
  const double y = q.y + v.y * (dx / -v.x);
  return std::fabs(y) <= p.goal_width * 0.5 + 1.0;
}

BodyCommand TeamGoalie::HeldBall(const Belief& b) {
  const Params& p = params();
  if (hold_start_ < 0) {
    hold_start_ = b.time();
    moves_ = 0;
  }
  const int held = b.time() - hold_start_;
  decision_.set_play = true;
  // CMUnited: wait goalie_catch_wait_time, then move to a side of the area away from the
  // opponents (one move: at most goalie_max_moves, and always inside the area)
  const int max_moves = static_cast<int>(p.goalie_max_moves);
  if (held >= kCatchWaitTime && moves_ == 0 && (max_moves < 0 || moves_ < max_moves)) {
    int left = 0, right = 0;
    for (int i = 0; i < seen_.n_opp; ++i) {
      const Vec2 o = Own(seen_.opp_pos[i]);
      if (o.x < 0.0) (o.y < 0.0 ? left : right)++;
    }
    const double y = right < left               ? kHoldSpotY
                     : left < right             ? -kHoldSpotY
                     : Own(b.me().pos).y >= 0.0 ? kHoldSpotY
                                                : -kHoldSpotY;
    ++moves_;
    decision_.action = TeamAction::kMove;
    decision_.target = Global({kHoldSpotX, y});
    return BodyCommand::Move(kHoldSpotX, y);
  }
  if (held < kSpreadWait) {
    decision_.action = TeamAction::kNone;
    return BodyCommand::Turn(0.0);
  }
  // from kSpreadWait: a pass as soon as one is safe, else the clear by kKickBy
  const TeamDecision before = decision_;
  const BodyCommand cmd = KickOut(b, true);
  if (decision_.action == TeamAction::kPass || held >= kKickBy) {
    taker_lock_ = true;
    touches_.Mark();
    return cmd;
  }
  decision_ = before;
  decision_.action = TeamAction::kNone;
  return BodyCommand::Turn(0.0);
}

BodyCommand TeamGoalie::GoalKick(const Belief& b) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  if (goal_kick_start_ < 0) goal_kick_start_ = b.time();
  decision_.set_play = true;
  if (taker_lock_) return Position(b);
  const double area = p.kickable_area();
  const Vec2 ball_own = Own(ball.pos);
  // the approach: behind the ball as seen from the wing it would be cleared to
  const Vec2 wing = Global({-15.0, (ball_own.y >= 0.0 ? 1.0 : -1.0) * (kHalfWidth - 4.0)});
  const Vec2 dir = (wing - ball.pos).with_length(1.0);
  if (me.pos.dist(ball.pos) <= area - 0.05) {
    // kickable: kick once if one kick sends it out of the area (1.5 m/cycle: about 25 m)
    const TeamDecision before = decision_;
    const BodyCommand cmd = KickOut(b, true);
    const bool late = b.time() - goal_kick_start_ >= kGoalKickBy;
    if (decision_.speed >= 1.5 || (late && decision_.speed > 0.5)) {
      taker_lock_ = true;
      touches_.Mark();
      return cmd;
    }
    decision_ = before;
    decision_.action = TeamAction::kPosition;
    decision_.target = ball.pos;
    // face the ball (the kick is strongest with the ball straight ahead)
    const double diff = NormalizeDeg((ball.pos - me.pos).th_deg() - me.body);
    return BodyCommand::Turn(rcss::TurnMomentFor(diff, me.vel.r(), p.inertia_moment));
  }
  const Vec2 spot = ball.pos - dir * 0.7;
  decision_.action = TeamAction::kPosition;
  decision_.target = spot;
  const double d = me.pos.dist(spot);
  return GoTo(p, me, d < 1.0 ? ball.pos : spot, d > 3.0 ? 100.0 : 40.0, d > 3.0 ? 15.0 : 25.0, 0.0);
}

BodyCommand TeamGoalie::Penalty(const Belief& b) {
  const PlayMode mode = b.play_mode();
  // the modes come in pairs, left's first: the side taking this penalty
  const Side taker =
      (static_cast<int>(mode) - static_cast<int>(PlayMode::kPenaltySetupLeft)) % 2 == 0
          ? Side::kLeft
          : Side::kRight;
  // its own side's penalty: nothing (the referee places its goalie aside, rcssserver's
  // pen_coach_moves_players)
  if (taker == side_) return {};
  const bool taken = mode == PlayMode::kPenaltyTakenLeft || mode == PlayMode::kPenaltyTakenRight;
  if (!taken) return Position(b);  // before the kick: on its guard point, inside the 14 m
  return InPlay(b, true);
}

BodyCommand TeamGoalie::InPlay(const Belief& b, bool shootout) {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  // the catch: in play unless a teammate kicked the ball last (a back pass); in the shoot-out
  // (no back-pass rule there) inside the penalty goal's area
  const bool may_catch = shootout || touches_.CatchAllowed();
  if (may_catch) {
    const BodyCommand c = shootout ? ShootOutCatch(b) : CatchIfPossible(p, b);
    if (c.kind == BodyCommand::Kind::kCatch) {
      decision_.action = TeamAction::kCatch;
      decision_.target = ball.pos;
      return c;
    }
  }
  const double area = p.kickable_area();
  if (me.pos.dist2(ball.pos) <= area * area) {
    const TeamDecision before = decision_;
    const BodyCommand kick = KickOut(b, false);
    // the last resort: a ball that no kick keeps out of the goal is caught even when a
    // teammate may have kicked it last (the tracker cannot tell a teammate beside the ball
    // from the opponent who shot: at worst the referee's indirect free kick, not a goal)
    if (!may_catch && clear_enters_goal_) {
      const BodyCommand c = CatchIfPossible(p, b);
      if (c.kind == BodyCommand::Kind::kCatch) {
        decision_ = before;
        decision_.action = TeamAction::kCatch;
        decision_.target = ball.pos;
        return c;
      }
    }
    own_kick_time_ = b.time();
    touches_.Mark();
    return kick;
  }
  // after its own kick in play it leaves a ball out of its area to the others (no chase of its
  // own pass or clearance) until another player touched it or kOwnKickLock cycles passed
  const bool own_kick = own_kick_time_ >= 0 && b.time() - own_kick_time_ <= kOwnKickLock &&
                        !touches_.OtherTouchedSinceMark() && !InOwnArea(Own(ball.pos));
  const double reach = may_catch ? p.catchable_area_l * 0.8 : area * 0.6;
  // a shot at the goal: stop it; a loose ball it should take (GoForBall); their-breakaway near
  // the goal (or an opponent with the ball very near): run out and take the ball from the
  // holder (the paper's goalie strategy 2; CMUnited's "block"). (No latch on a shot seen, as
  // detail::Goalie has: in whole games a kick that looks like a shot is often a pass or a dribble,
  // and following it draws the goalie out: 36 games per version conceded more with a 20-cycle
  // latch.)
  if (ShotAtGoal(b) || (!own_kick && (GoForBall(b) || RunOut(b)))) {
    decision_.action = TeamAction::kIntercept;
    return InterceptBall(b, reach);
  }
  return Position(b);
}

BodyCommand TeamGoalie::ShootOutCatch(const Belief& b) const {
  const Params& p = params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  if (b.catch_ban() > 0 || !InOwnArea(Own(ball.pos))) return {};
  const Vec2 rel = ball.pos - me.pos;
  const double dir =
      std::clamp(NormalizeDeg(rel.th_deg() - me.body), p.min_catch_angle, p.max_catch_angle);
  const Vec2 local = rel.rotated(-Deg2Rad(me.body + dir));
  if (local.x < 0.0 || local.x > p.catchable_area_l ||
      std::fabs(local.y) > p.catchable_area_w * 0.5) {
    return {};
  }
  return BodyCommand::Catch(dir);
}

bool TeamGoalie::ShotAtGoal(const Belief& b) const {
  // detail::Goalie::ShotAtGoal's rule for the goal it defends (the frame's)
  const BallBelief& ball = b.ball();
  if (ball.vel.r() < 1.2) return false;
  const Vec2 g = rcss::OwnGoal(frame_);
  if (ball.vel.x * (g.x > 0 ? 1.0 : -1.0) <= 0.0) return false;
  const double t = (g.x - ball.pos.x) / ball.vel.x;
  if (std::fabs(ball.pos.y + ball.vel.y * t) > params().goal_width * 0.5 + 3.0) return false;
  const double area = params().kickable_area();
  for (int i = 0; i < seen_.n_opp; ++i) {
    if (seen_.opp_pos[i].dist2(ball.pos) <= area * area) return false;
  }
  return true;
}

PlayerCommands TeamGoalie::Decide(const Belief& b) {
  const Params& p = params();
  PlayerCommands out;
  side_ = b.side();
  frame_ = side_;
  decision_ = TeamDecision{};
  decision_.time = b.time();
  touches_.Update(p, b);
  seen_.Fill(b);
  const PlayMode mode = b.play_mode();
  if (mode != prev_mode_) {
    // a new mode: the set play's bookkeeping starts again (a play_on after its own set play
    // keeps the taker's lock)
    if (mode != PlayMode::kPlayOn) taker_lock_ = false;
    goal_kick_start_ = -1;
    prev_mode_ = mode;
  }
  if (!b.holding_ball()) hold_start_ = -1;
  if (taker_lock_ && touches_.OtherTouchedSinceMark()) taker_lock_ = false;
  const PlayerBelief& me = b.me();
  if (!me.known || mode == PlayMode::kTimeOver) return out;

  // before the kick-off and after a goal: to the kick-off position (own frame)
  if (mode == PlayMode::kBeforeKickOff || mode == PlayMode::kAfterGoalLeft ||
      mode == PlayMode::kAfterGoalRight) {
    const bool we_kick_off = (mode == PlayMode::kAfterGoalLeft && side_ == Side::kRight) ||
                             (mode == PlayMode::kAfterGoalRight && side_ == Side::kLeft);
    const Vec2 spot = config_.formation.KickOffPosition(1, we_kick_off);
    decision_.target = OwnToGlobal(side_, spot);
    if (me.pos.dist(decision_.target) > 0.3) {
      decision_.action = TeamAction::kMove;
      out.body = BodyCommand::Move(spot.x, spot.y);
    }
    return out;
  }
  if (IsPenaltyShootOut(mode)) {
    frame_ = b.ball().pos.x < 0.0 ? Side::kLeft : Side::kRight;
    out.body = Penalty(b);
    decision_.kicked = out.body.kind == BodyCommand::Kind::kKick;
    return out;
  }
  // the free kick after its catch
  if (b.holding_ball()) {
    if (SetPlaySide(mode) == side_) out.body = HeldBall(b);
    decision_.kicked = out.body.kind == BodyCommand::Kind::kKick;
    return out;
  }
  // its side's goal kick
  const bool own_goal_kick = (mode == PlayMode::kGoalKickLeft && side_ == Side::kLeft) ||
                             (mode == PlayMode::kGoalKickRight && side_ == Side::kRight);
  if (own_goal_kick) {
    out.body = GoalKick(b);
    decision_.kicked = out.body.kind == BodyCommand::Kind::kKick;
    return out;
  }
  if (mode != PlayMode::kPlayOn || taker_lock_) {
    out.body = Position(b);
    return out;
  }

  out.body = InPlay(b, false);
  return out;
}

}  // namespace

std::unique_ptr<Agent> MakeTeamGoalie(const TeamConfig& config) {
  return std::make_unique<TeamGoalie>(config);
}

}  // namespace imbbop::agent::detail

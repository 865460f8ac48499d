#include "imbbop/agent/random_agent.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace imbbop::agent {
namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;              // m
constexpr double kHalfWidth = Params::kPitchWidth * 0.5;                // m
constexpr double kAreaLine = kHalfLength - Params::kPenaltyAreaLength;  // m, 36
constexpr double kAreaHalfWidth = Params::kPenaltyAreaWidth * 0.5;      // m, 20.16

// the kick-off spots (own frame), by uniform number - 1
constexpr std::array<Vec2, kTeamSize> kSpots = {{
    {-50.0, 0.0},
    {-36.0, -20.0},
    {-36.0, -7.0},
    {-36.0, 7.0},
    {-36.0, 20.0},
    {-20.0, -22.0},
    {-20.0, -8.0},
    {-20.0, 8.0},
    {-20.0, 22.0},
    {-8.0, -12.0},
    {-8.0, 12.0},
}};

// the direction of target relative to me's body (deg)
double RelDir(const PlayerBelief& me, Vec2 target) {
  return NormalizeDeg((target - me.pos).th_deg() - me.body);
}

double ClampDir(double dir) {
  return std::clamp(dir, -180.0, 180.0);
}

}  // namespace

Vec2 KickOffSpot(int unum) {
  if (unum < 1 || unum > kTeamSize) {
    throw std::out_of_range("KickOffSpot: uniform number " + std::to_string(unum) +
                            " is not 1..11");
  }
  return kSpots[static_cast<std::size_t>(unum - 1)];
}

RandomAgent::RandomAgent(std::uint64_t seed) : seed_(seed), rng_(seed) {}

void RandomAgent::Reset() {
  rng_.Seed(seed_);
  last_mode_ = PlayMode::kNull;
  leave_set_play_ = false;
  set_play_kick_time_ = -1;
  touch_again_ = false;
  dashed_again_ = false;
}

std::string RandomAgent::Spec() const {
  return "random(seed=" + std::to_string(seed_) + ")";
}

PlayerCommands RandomAgent::Decide(const Belief& b) {
  const Params& p = params();
  Rng& r = rng_;
  PlayerCommands out;
  // turn_neck first, drawn every cycle so that the body draws below keep their place
  if (r.Bernoulli(0.15)) {
    out.turn_neck = true;
    out.neck_moment = r.Uniform(p.minneckmoment, p.maxneckmoment);
  }
  const PlayMode mode = b.play_mode();
  if (mode != last_mode_) {
    last_mode_ = mode;
    leave_set_play_ = r.Bernoulli(0.2);
  }
  const PlayerBelief& me = b.me();
  if (!me.known || mode == PlayMode::kTimeOver) return out;

  const Side side = b.side();
  const double s = Sign(side);  // own frame = global * s (its own inverse)
  const auto flip = [s](Vec2 v) { return v * s; };
  const Vec2 ball = b.ball().pos;
  const Vec2 ball_own = flip(ball);
  const Vec2 spot = KickOffSpot(b.unum());
  const double dist_ball = me.pos.dist(ball);
  const double kickable = p.kickable_area();
  // the own set play (the goalie's free kick after its catch among them) left to the others
  const bool leave = leave_set_play_ && (SetPlaySide(mode) == side || b.holding_ball());
  // the taker of an own set play who means to touch the ball again (a free-kick fault once it
  // has dashed), for 15 cycles
  const bool again = touch_again_ && mode == PlayMode::kPlayOn && set_play_kick_time_ >= 0 &&
                     b.time() - set_play_kick_time_ <= 15;

  // the three random body commands of the fuzz client: a dash, a turn, or nothing
  const auto random_body = [&]() {
    const double u = r.Uniform();
    if (u < 1.0 / 3.0) {
      return BodyCommand::Dash(r.Uniform(0.0, p.max_dash_power), r.Uniform(-180.0, 180.0));
    }
    if (u < 2.0 / 3.0) return BodyCommand::Turn(r.Uniform(p.minmoment, p.maxmoment));
    return BodyCommand{};
  };
  // toward target: a turn when it is more than 30 deg off the body, else a dash of power toward
  // it +- spread deg
  const auto toward = [&](Vec2 target, double power, double spread) {
    const double dir = RelDir(me, target);
    if (std::fabs(dir) > 30.0) return BodyCommand::Turn(dir);
    return BodyCommand::Dash(power, ClampDir(dir + r.Uniform(-spread, spread)));
  };
  // a move to the kick-off spot with up to noise m of noise (own frame)
  const auto move_to_spot = [&](double noise) {
    return BodyCommand::Move(
        std::clamp(spot.x + r.Uniform(-noise, noise), -kHalfLength, kHalfLength),
        std::clamp(spot.y + r.Uniform(-noise, noise), -kHalfWidth, kHalfWidth));
  };
  // the team-mate of unum (known), or nullptr
  const auto mate = [&](int unum) -> const PlayerBelief* {
    const PlayerBelief& q = b.player(side, unum);
    return q.known && unum != b.unum() ? &q : nullptr;
  };

  if (mode == PlayMode::kBeforeKickOff) {
    if (r.Bernoulli(0.1)) {
      if (r.Bernoulli(0.8)) {
        out.body = move_to_spot(me.goalie ? 1.0 : 5.0);
      } else {
        out.body = BodyCommand::Move(r.Uniform(-kHalfLength, kHalfLength),
                                     r.Uniform(-kHalfWidth, kHalfWidth));
      }
    } else if (r.Bernoulli(0.3)) {
      out.body = BodyCommand::Turn(r.Uniform(p.minmoment, p.maxmoment));
    }
    return out;
  }
  if ((mode == PlayMode::kAfterGoalLeft || mode == PlayMode::kAfterGoalRight) &&
      r.Bernoulli(0.05)) {
    out.body = move_to_spot(me.goalie ? 1.0 : 5.0);
    return out;
  }
  if (b.holding_ball()) {
    if (r.Bernoulli(0.2)) {
      if (r.Bernoulli(0.5)) {
        out.body = BodyCommand::Move(r.Uniform(-kHalfLength + 1.0, -kAreaLine - 1.0),
                                     r.Uniform(-kAreaHalfWidth + 1.0, kAreaHalfWidth - 1.0));
      } else {
        out.body = BodyCommand::Move(r.Uniform(-kAreaLine + 1.0, -kAreaLine + 6.0),
                                     r.Uniform(-kAreaHalfWidth, kAreaHalfWidth));
      }
    } else if (!leave && r.Bernoulli(0.03)) {
      // toward the centre circle, +- 60 deg
      out.body = BodyCommand::Kick(r.Uniform(40.0, p.maxpower),
                                   ClampDir(RelDir(me, Vec2{}) + r.Uniform(-60.0, 60.0)));
    }
    return out;
  }
  // the goalie's catch toward a near ball [fuzz]
  if (me.goalie && mode == PlayMode::kPlayOn && b.catch_ban() == 0 &&
      dist_ball < p.catchable_area_l + 0.1 && r.Bernoulli(0.6)) {
    const double spread = r.Bernoulli(0.3) ? 40.0 : 5.0;
    out.body = BodyCommand::Catch(std::clamp(RelDir(me, ball) + r.Uniform(-spread, spread),
                                             p.min_catch_angle, p.max_catch_angle));
    return out;
  }
  const Vec2 opp_goal = flip({kHalfLength, 0.0});
  // the kicks
  if (again && !dashed_again_) {
    // the dash first (a touch after it is the fault)
    dashed_again_ = true;
    out.body = BodyCommand::Dash(r.Uniform(20.0, 60.0), ClampDir(RelDir(me, ball)));
    return out;
  }
  if (!leave && dist_ball <= kickable && (again || r.Bernoulli(0.85))) {
    if (SetPlaySide(mode) == side) {
      set_play_kick_time_ = b.time();
      touch_again_ = r.Bernoulli(0.5);
      dashed_again_ = false;
    } else {
      touch_again_ = false;
    }
    const bool own_half = ball_own.x < 0.0;
    const PlayerBelief* goalie = nullptr;
    const PlayerBelief* ahead = nullptr;  // the team-mate furthest forward
    for (int unum = 1; unum <= kTeamSize; ++unum) {
      const PlayerBelief* q = mate(unum);
      if (q == nullptr) continue;
      if (q->goalie) goalie = q;
      if (ahead == nullptr || flip(q->pos).x > flip(ahead->pos).x) ahead = q;
    }
    // shares (own half / opponent half): random, shot, dribble, to the goalie, clearance,
    // through ball to the furthest team-mate, to a random team-mate
    static constexpr std::array<double, 7> kOwn = {0.20, 0.10, 0.10, 0.25, 0.25, 0.05, 0.05};
    static constexpr std::array<double, 7> kOpp = {0.20, 0.25, 0.05, 0.05, 0.00, 0.35, 0.10};
    // the own set play's kick: often a short one (the taker's next touch after a dash is a
    // free-kick fault)
    static constexpr std::array<double, 7> kSetPlay = {0.20, 0.10, 0.50, 0.05, 0.05, 0.05, 0.05};
    // near the opponent goal (25 m): mostly shots
    // (near it the clearance share is a cross to a point of the opponent goal line)
    static constexpr std::array<double, 7> kNear = {0.10, 0.45, 0.05, 0.00, 0.15, 0.15, 0.10};
    const std::array<double, 7>& share = SetPlaySide(mode) == side    ? kSetPlay
                                         : own_half                   ? kOwn
                                         : ball.dist(opp_goal) < 25.0 ? kNear
                                                                      : kOpp;
    double u = r.Uniform();
    std::size_t k = 0;
    while (k + 1 < share.size() && u >= share[k]) u -= share[k++];
    if (k == 3 && (goalie == nullptr || goalie->pos.dist(me.pos) > 35.0)) k = 4;
    if ((k == 5 || k == 6) && ahead == nullptr) k = 0;
    switch (k) {
      case 1:  // a shot
        out.body = BodyCommand::Kick(r.Uniform(70.0, p.maxpower),
                                     ClampDir(RelDir(me, opp_goal) + r.Uniform(-35.0, 35.0)));
        break;
      case 2:  // a dribble
        out.body = BodyCommand::Kick(r.Uniform(5.0, 30.0),
                                     ClampDir(RelDir(me, opp_goal) + r.Uniform(-45.0, 45.0)));
        break;
      case 3:  // to the own goalie: a back pass if it catches it
        out.body = BodyCommand::Kick(r.Uniform(20.0, 60.0), RelDir(me, goalie->pos));
        break;
      case 4: {  // a clearance: to the own goal line or a touch line of the own half
        const double t = r.Uniform(-1.0, 1.0);
        if (!own_half) {  // a cross: to the opponent goal line
          out.body = BodyCommand::Kick(r.Uniform(50.0, p.maxpower),
                                       RelDir(me, flip({kHalfLength, t * kHalfWidth})));
          break;
        }
        const Vec2 to = r.Bernoulli(0.6) ? Vec2{-kHalfLength, t * kHalfWidth}
                                         : Vec2{(std::fabs(t) - 1.0) * kHalfLength,
                                                t < 0.0 ? -kHalfWidth : kHalfWidth};
        out.body = BodyCommand::Kick(r.Uniform(80.0, p.maxpower), RelDir(me, flip(to)));
        break;
      }
      case 5:  // a through ball
        out.body = BodyCommand::Kick(r.Uniform(40.0, 90.0), RelDir(me, ahead->pos));
        break;
      case 6: {  // a random team-mate (none known: a random direction)
        const PlayerBelief* q = mate(static_cast<int>(r.Below(kTeamSize)) + 1);
        out.body = BodyCommand::Kick(r.Uniform(30.0, 80.0),
                                     q != nullptr ? RelDir(me, q->pos) : r.Uniform(-180.0, 180.0));
        break;
      }
      default:  // [fuzz]
        out.body = BodyCommand::Kick(r.Uniform(0.0, p.maxpower), r.Uniform(-180.0, 180.0));
        break;
    }
    return out;
  }
  // an eager kick at a ball not yet kickable within offside_active_area_size: a miss the server
  // takes (and calls offside for, if the player was offside)
  if (!leave && dist_ball > kickable && dist_ball < p.offside_active_area_size &&
      r.Bernoulli(b.unum() >= 10 ? 0.3 : 0.15)) {
    out.body = BodyCommand::Kick(r.Uniform(30.0, p.maxpower), RelDir(me, opp_goal));
    return out;
  }
  // the tackles: the ball within the tackle area ahead (the rotation only when it can be)
  const double tackle_reach2 = p.tackle_dist * p.tackle_dist + p.tackle_width * p.tackle_width;
  const Vec2 rel = dist_ball * dist_ball <= tackle_reach2 + 1e-6
                       ? (ball - me.pos).rotated(-Deg2Rad(me.body))
                       : Vec2{-1.0, 0.0};
  if (rel.x > 0.0 && rel.x <= p.tackle_dist && std::fabs(rel.y) <= p.tackle_width) {
    // an opponent at the ball, and whether one stands between the ball and me, facing it
    bool contested = false, from_behind = false;
    const double ball_dir = (ball - me.pos).th();
    for (const PlayerBelief& q : b.identified()) {
      if (!q.known || q.side == side || q.pos.dist2(ball) > kickable * kickable) continue;
      contested = true;
      const Vec2 to_q = (q.pos - me.pos).rotated(-ball_dir);
      if (to_q.x >= 0.0 && to_q.r() <= dist_ball && std::fabs(to_q.y) <= 2.0 * p.player_size &&
          std::fabs(NormalizeRad(Deg2Rad(q.body) - ball_dir)) <= kPi * 0.5) {
        from_behind = true;
      }
    }
    const double prob = from_behind ? 0.9 : contested ? 0.4 : 0.02;
    if (r.Bernoulli(prob)) {
      const bool foul = r.Bernoulli(from_behind ? 0.9 : 0.8);
      out.body =
          BodyCommand::Tackle(std::clamp(RelDir(me, opp_goal), p.minmoment, p.maxmoment), foul);
      return out;
    }
  }
  // the own-frame x of the second-last opponent (the offside line's, before the ball's)
  double second_last = -kHalfLength;
  if (b.unum() >= 10) {
    double last = -kHalfLength;
    for (const PlayerBelief& q : b.identified()) {
      if (!q.known || q.side == side) continue;
      const double x = flip(q.pos).x;
      if (x > second_last) second_last = x;
      if (second_last > last) std::swap(last, second_last);
    }
  }
  // who goes for the ball: the team's two nearest field players (only the nearest in an own
  // set play), a forward within 12 m of it, the goalie within 30 m of its goal
  bool chaser = !leave;
  if (me.goalie) {
    chaser = chaser && ball_own.dist(Vec2{-kHalfLength, 0.0}) < 30.0;
  } else {
    const double d2 = me.pos.dist2(ball);
    int nearer = 0;
    for (int unum = 1; unum <= kTeamSize; ++unum) {
      const PlayerBelief* q = mate(unum);
      if (q != nullptr && !q->goalie && q->pos.dist2(ball) < d2) ++nearer;
    }
    const bool own_set_play = SetPlaySide(mode) == side;
    chaser = chaser && nearer < (own_set_play ? 1 : 2);
    if (b.unum() >= 10 && !own_set_play) {
      // a forward goes for a ball played past it (or near), or for any ball within 20 m while
      // it stands beyond the second-last opponent; else it lurks
      const double my_x = flip(me.pos).x;
      chaser = !leave && (((nearer < 2 || d2 < 15.0 * 15.0) && ball_own.x > my_x - 2.0) ||
                          (my_x > second_last && my_x > 0.0 && d2 < 20.0 * 20.0));
    }
  }
  if (chaser || again) {
    // toward where the ball will be when the player can be there (about 0.9 m a cycle), or,
    // when an opponent nearer to it can kick it, to its back (a tackle from behind: a foul)
    const double k = std::min(dist_ball / 0.9, 30.0);
    Vec2 meet = ball + b.ball().vel * ((1.0 - std::pow(p.ball_decay, k)) / (1.0 - p.ball_decay));
    for (const PlayerBelief& q : b.identified()) {
      if (q.known && q.side != side && q.pos.dist2(ball) <= kickable * kickable &&
          q.pos.dist2(ball) < dist_ball * dist_ball && q.pos != ball) {
        meet = q.pos + (q.pos - ball).with_length(0.8);
        break;
      }
    }
    out.body =
        r.Bernoulli(0.9) ? toward(meet, r.Uniform(50.0, p.max_dash_power), 20.0) : random_body();
    return out;
  }
  if (r.Bernoulli(0.6)) {
    Vec2 home;
    if (me.goalie) {
      home = {-kHalfLength + 3.5, std::clamp(0.3 * ball_own.y, -6.0, 6.0)};
    } else {
      home = {spot.x + 0.6 * ball_own.x + 14.0, spot.y + 0.25 * ball_own.y};
      // the defenders hold a high line, half-way between the ball and 12 m behind the centre
      if (b.unum() <= 5) home.x = 0.5 * ball_own.x - 12.0;
      if (b.unum() >= 10) {
        // the forwards wait beyond the second-last opponent (offside, when a team-mate kicks)
        home = {std::max(ball_own.x + 1.0, second_last + 1.0),
                ball_own.y + (b.unum() == 10 ? -2.0 : 2.0)};
      }
      home = {std::clamp(home.x, -kHalfLength + 2.0, kHalfLength - 2.0),
              std::clamp(home.y, -kHalfWidth + 2.0, kHalfWidth - 2.0)};
    }
    const Vec2 target = flip(home);
    out.body = me.pos.dist(target) < 2.0 ? BodyCommand::Turn(RelDir(me, ball))
                                         : toward(target, r.Uniform(30.0, 80.0), 10.0);
    return out;
  }
  out.body = random_body();
  return out;
}

}  // namespace imbbop::agent

#include "imbbop/model/kick.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "imbbop/model/ball.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::model {
namespace {

constexpr int kMaxKicks = KickPlanner::kMaxKicks;
constexpr int kRefineLevels = KickPlanner::kRefineLevels;

// the kick's dist_ball (m) of a ball r m from the player's centre, clamped at 0
double DistBall(const Params& p, double r) {
  return std::max(0.0, rcss::KickDistBall(p, r));
}

// the largest acceleration a kick gives a ball r m away at dir_diff_rad (m/cycle^2)
double AccelAt(const Params& p, double dir_diff_rad, double r) {
  return rcss::MaxKickAccel(p, dir_diff_rad, DistBall(p, r));
}

// the fastest speed along unit u reachable by adding at most a to velocity v (capped)
double SpeedAlong(double speed_max, Vec2 v, double a, Vec2 u) {
  const double along = v.dot(u);
  const double side = v.cross(u);
  const double disc = a * a - side * side;
  if (disc < 0.0) return 0.0;
  const double s = along + std::sqrt(disc);
  return s <= 0.0 ? 0.0 : std::min(s, speed_max);
}

// v rotated by the unit vector r (complex multiplication)
Vec2 Rotate(Vec2 v, Vec2 r) {
  return {v.x * r.x - v.y * r.y, v.x * r.y + v.y * r.x};
}

}  // namespace

// The search for one plan (internal).
class PlanSearch {
 public:
  // the best plan found for one number of kicks
  struct Best {
    double speed = 0.0;           // 0: none
    Vec2 first_accel;             // the first kick's acceleration
    Vec2 release;                 // where the final kick is applied
    Vec2 velocity;                // the ball's velocity as it leaves
    int first_spot = -1;          // the first set-up spot (grid index)
    std::array<Vec2, 3> spots{};  // the set-up spots (body frame, relative to the player)
    int n_spots = 0;
    // this plan with the set-up kick accel to spot rel before it
    void Prepend(Vec2 accel, Vec2 rel) {
      for (int i = std::min(n_spots, 2); i > 0; --i) spots[i] = spots[i - 1];
      spots[0] = rel;
      n_spots = std::min(n_spots + 1, 3);
      first_accel = accel;
    }
  };

  PlanSearch(const KickPlanner& kp, const KickState& s, Vec2 target)
      : p_(kp.params_), kp_(kp), target_(target), s_(s) {
    body_u_ = Vec2::FromPolarDeg(1.0, s.body);
    Vec2 pos = s.player_pos, vel = s.player_vel;
    for (int k = 0; k < kMaxKicks; ++k) {
      player_[k] = pos;
      rcss::InertiaStep(pos, vel, p_.player_decay);
    }
    vmax2_ = p_.ball_speed_max * p_.ball_speed_max;
  }

  // where the ball is on spot (unit, r) around the player at cycle k (world, m)
  Vec2 SpotAt(int k, Vec2 unit, double r) const { return player_[k] + Rotate(unit * r, body_u_); }

  // the final kick from ball b moving at v with acceleration up to a: speed along the line to
  // the target (0: cannot), and that line's unit vector
  double Final(Vec2 b, Vec2 v, double a, Vec2* u_out) const {
    const Vec2 to = target_ - b;
    const double d = to.r();
    const Vec2 u = d > 0.0 ? to / d : body_u_;
    if (u_out != nullptr) *u_out = u;
    return a > 0.0 ? SpeedAlong(p_.ball_speed_max, v, a, u) : 0.0;
  }

  // a set-up kick at cycle k from b (moving at v, up to a) to spot (unit, r, ang) at cycle k+1:
  // false if impossible; else the ball's state there
  bool SetUp(Vec2 b, Vec2 v, double a, int k, Vec2 unit, double ang, double r, Vec2* spot,
             Vec2* v_next, double* a_next, Vec2* accel) const {
    if (!Move(b, v, a, k, unit, r, spot, v_next, accel)) return false;
    // |ang| within [0, pi] (a refined direction may step just past +-pi)
    double dd = std::fabs(ang);
    if (dd > kPi) dd = 2.0 * kPi - dd;
    *a_next = AccelAt(p_, dd, r);
    return true;
  }
  // the same to grid spot sp, whose kick rate is tabulated
  bool SetUp(Vec2 b, Vec2 v, double a, int k, const KickPlanner::Spot& sp, Vec2* spot, Vec2* v_next,
             double* a_next, Vec2* accel) const {
    if (!Move(b, v, a, k, sp.unit, sp.radius, spot, v_next, accel)) return false;
    *a_next = sp.accel;
    return true;
  }
  // the ball kicked at cycle k from b (moving at v, up to a) to spot (unit, r) of cycle k + 1
  bool Move(Vec2 b, Vec2 v, double a, int k, Vec2 unit, double r, Vec2* spot, Vec2* v_next,
            Vec2* accel) const {
    *spot = SpotAt(k + 1, unit, r);
    const Vec2 vel = *spot - b;
    *accel = vel - v;
    if (accel->r2() > a * a || vel.r2() > vmax2_) return false;
    *v_next = vel * p_.ball_decay;
    return true;
  }

  // the fastest two-kick plan from b (moving at v, kick up to a) at cycle k: a set-up kick to
  // each spot of the grid (or, from launch spot e of direction q, to the spots the launch table
  // ranks best), then refined by a pattern search around the best one
  Best TwoKicks(Vec2 b, Vec2 v, double a, int k, int q = -1, int e = -1, bool refine = true) const {
    Try best;
    int best_i = -1;
    const bool from_launch = q >= 0 && e >= 0;
    const int n = from_launch ? KickPlanner::kLaunchFinals : KickPlanner::kSpots;
    for (int j = 0; j < n; ++j) {
      const int i = from_launch ? kp_.launch_final_[q][e][j] : j;
      const KickPlanner::Spot& sp = kp_.spots_[i];
      Try c;
      if (TrySpot(b, v, a, k, sp, &c) && c.speed > best.speed) {
        best = c;
        best_i = i;
      }
    }
    if (best_i >= 0 && refine) {
      Vec2 unit = kp_.spots_[best_i].unit;
      double ang = kp_.spots_[best_i].angle;
      double r = kp_.spots_[best_i].radius;
      double dr = 0.16 * p_.kickable_margin;
      const double r_lo = p_.player_size + p_.ball_size + 0.04;
      const double r_hi = p_.kickable_area() - 0.08;
      for (int level = 0; level < kRefineLevels; ++level) {
        const Vec2 rot = kp_.rotation_[level];
        const double dth = kp_.rotation_angle_[level];
        for (int guard = 0; guard < 2; ++guard) {
          bool moved = false;
          const Vec2 units[2] = {Rotate(unit, rot), Rotate(unit, {rot.x, -rot.y})};
          const double angs[2] = {ang + dth, ang - dth};
          for (int j = 0; j < 2; ++j) {
            Try c;
            if (TrySpot(b, v, a, k, units[j], angs[j], r, &c) && c.speed > best.speed) {
              best = c;
              unit = units[j];
              ang = angs[j];
              moved = true;
            }
          }
          for (const double r2 : {r - dr, r + dr}) {
            if (r2 < r_lo || r2 > r_hi) continue;
            Try c;
            if (TrySpot(b, v, a, k, unit, ang, r2, &c) && c.speed > best.speed) {
              best = c;
              r = r2;
              moved = true;
            }
          }
          if (!moved) break;
        }
        dr *= 0.5;
      }
    }
    Best out;
    if (best_i < 0) return out;
    out.speed = best.speed;
    out.release = best.release;
    out.velocity = best.velocity;
    out.Prepend(best.accel, best.rel);
    out.first_spot = best_i;
    return out;
  }

  // the first set-up kick of a plan to grid spot i (the same for the three- and four-kick
  // searches, so computed once per plan): b, v and a are the plan's start
  struct FirstKick {
    bool ok;
    Vec2 spot, v1, accel;
    double a1;
  };
  const FirstKick& First(Vec2 b, Vec2 v, double a, int i) const {
    FirstKick& f = first_[i];
    if (!first_done_[i]) {
      const KickPlanner::Spot& sp = kp_.spots_[i];
      first_done_[i] = true;
      f.a1 = 0.0;
      f.ok = SetUp(b, v, a, 0, sp, &f.spot, &f.v1, &f.a1, &f.accel);
    }
    return f;
  }

  // the launch table's index of the shot direction from b
  int Direction(Vec2 b) const {
    const double dir = NormalizeDeg((target_ - b).th_deg() - s_.body);
    int q = static_cast<int>(std::floor((dir + 180.0) / 5.0 + 0.5)) % KickPlanner::kLaunchDirs;
    q = std::clamp(q, 0, KickPlanner::kLaunchDirs - 1);
    if (!kp_.launch_built_[q]) kp_.BuildLaunch(q);
    return q;
  }

  // the three-kick plan: a set-up kick to one of the best launch spots the ball can reach, then
  // the fastest two-kick plan from there
  Best ThreeKicks(Vec2 b, Vec2 v, double a, int q) const {
    Best best;
    int tried = 0;
    Vec2 best_spot, best_v1, best_accel;
    double best_a1 = 0.0;
    for (const int e : kp_.launch_[q]) {
      if (tried == KickPlanner::kLaunchSpots) break;
      const FirstKick& fk = First(b, v, a, e);
      if (!fk.ok) continue;
      const Vec2 spot = fk.spot, v1 = fk.v1, accel = fk.accel;
      const double a1 = fk.a1;
      ++tried;
      Best c = TwoKicks(spot, v1, a1, 1, q, e, /*refine=*/false);
      if (c.speed > best.speed) {
        best = c;
        best.first_spot = e;
        best_spot = spot;
        best_v1 = v1;
        best_a1 = a1;
        best_accel = accel;
      }
    }
    if (best.first_spot < 0) return best;
    // the last set-up kick of the best refined
    const int e = best.first_spot;
    const Best refined = TwoKicks(best_spot, best_v1, best_a1, 1, q, e, /*refine=*/true);
    if (refined.speed > best.speed) best = refined;
    best.first_spot = e;
    best.Prepend(best_accel, kp_.spots_[e].unit * kp_.spots_[e].radius);
    return best;
  }

  // the four-kick plan: a first set-up kick to the spot from which the ball reaches one of the
  // best launch spots slowest (nearly at rest, as the launch table assumes), then three kicks
  Best FourKicks(Vec2 b, Vec2 v, double a, int q) const {
    Best best;
    int tried = 0;
    Vec2 best_s2, best_v2, best_acc0, best_acc_e, best_rel_m;
    double best_a2 = 0.0;
    for (const int e : kp_.launch_[q]) {
      if (tried == KickPlanner::kLaunchSpots) break;
      const KickPlanner::Spot& se = kp_.spots_[e];
      double slowest = 1e300;
      Vec2 acc0, s2, v2, acc_e, rel_m;
      double a2 = 0.0;
      const Vec2 t2 = SpotAt(2, se.unit, se.radius);
      for (int m = 0; m < KickPlanner::kSpots; ++m) {
        const KickPlanner::Spot& sm = kp_.spots_[m];
        // the ball's speed arriving at e from m does not depend on the start: test it first,
        // and the kicks' feasibility only for a spot that would be the slowest yet
        const Vec2 w2 = (t2 - SpotAt(1, sm.unit, sm.radius)) * p_.ball_decay;
        if (!(w2.r2() < slowest)) continue;
        const FirstKick& fk = First(b, v, a, m);
        if (!fk.ok) continue;
        Vec2 t2_, w2_, acc1;
        double b2 = 0.0;
        if (!SetUp(fk.spot, fk.v1, fk.a1, 1, se, &t2_, &w2_, &b2, &acc1)) continue;
        slowest = w2_.r2();
        acc0 = fk.accel;
        acc_e = acc1;
        rel_m = sm.unit * sm.radius;
        s2 = t2_;
        v2 = w2_;
        a2 = b2;
      }
      if (slowest == 1e300) continue;
      ++tried;
      Best c = TwoKicks(s2, v2, a2, 2, q, e, /*refine=*/false);
      if (c.speed > best.speed) {
        best = c;
        best.first_spot = e;
        best_s2 = s2;
        best_v2 = v2;
        best_a2 = a2;
        best_acc0 = acc0;
        best_acc_e = acc_e;
        best_rel_m = rel_m;
      }
    }
    if (best.first_spot < 0) return best;
    const int e = best.first_spot;
    const Best refined = TwoKicks(best_s2, best_v2, best_a2, 2, q, e, /*refine=*/true);
    if (refined.speed > best.speed) best = refined;
    best.first_spot = e;
    best.Prepend(best_acc_e, kp_.spots_[e].unit * kp_.spots_[e].radius);
    best.Prepend(best_acc0, best_rel_m);
    return best;
  }

  // the lower bound on the arrival of any plan of n kicks: its set-up cycles plus the ball's
  // travel at ball_speed_max from the kickable edge around where the player will be
  int ArrivalBound(int n) const {
    const double d = std::max(0.0, player_[n - 1].dist(target_) - p_.kickable_area());
    const auto c = kp_.travel_.Cycles(p_.ball_speed_max, d);
    return c ? (n - 1) + std::max(1, *c) : -1;
  }

  // cycles until a ball leaving release at speed reaches the target, counting n - 1 set-ups
  int Arrival(const Best& b, int n) const {
    const auto c = kp_.travel_.Cycles(b.speed, b.release.dist(target_));
    return c ? (n - 1) + std::max(1, *c) : -1;
  }

 private:
  // a set-up kick at cycle k to spot (unit, ang, r), then the final kick
  // one two-kick candidate: a set-up kick to a spot, then the final kick
  struct Try {
    double speed = 0.0;
    Vec2 accel, release, velocity, rel;
  };

  bool TrySpot(Vec2 b, Vec2 v, double a, int k, Vec2 unit, double ang, double r, Try* out) const {
    Vec2 spot, v1, accel;
    double a1 = 0.0;
    if (!SetUp(b, v, a, k, unit, ang, r, &spot, &v1, &a1, &accel)) return false;
    return Finish(spot, v1, a1, accel, unit * r, out);
  }
  bool TrySpot(Vec2 b, Vec2 v, double a, int k, const KickPlanner::Spot& sp, Try* out) const {
    Vec2 spot, v1, accel;
    double a1 = 0.0;
    if (!SetUp(b, v, a, k, sp, &spot, &v1, &a1, &accel)) return false;
    return Finish(spot, v1, a1, accel, sp.unit * sp.radius, out);
  }
  // the final kick after a set-up kick (accel) left the ball at spot (rel to the player)
  bool Finish(Vec2 spot, Vec2 v1, double a1, Vec2 accel, Vec2 rel, Try* out) const {
    Vec2 u;
    const double sp = Final(spot, v1, a1, &u);
    if (sp <= 0.0) return false;
    out->speed = sp;
    out->accel = accel;
    out->release = spot;
    out->velocity = u * sp;
    out->rel = rel;
    return true;
  }

  const Params& p_;
  const KickPlanner& kp_;
  Vec2 target_;
  KickState s_;
  Vec2 body_u_;
  double vmax2_ = 0.0;
  std::array<Vec2, kMaxKicks> player_;
  mutable std::array<bool, KickPlanner::kSpots> first_done_{};
  mutable std::array<FirstKick, KickPlanner::kSpots> first_;  // valid where first_done_
};

KickPlanner::KickPlanner(const Params& params) : params_(params), travel_(params.ball_decay) {
  // radii as shares of the ring between touching the body and the kickable edge; directions
  // 0, +-30, +-60, ..., 180 deg from the body (front first, so ties keep the ball in front)
  constexpr std::array<double, 3> kRadii = {0.12, 0.45, 0.78};
  const double inner = params.player_size + params.ball_size;
  int k = 0;
  for (const double f : kRadii) {
    for (int a = 0; a < kSpots / 3; ++a) {
      const double deg = a == 0 ? 0.0 : (a % 2 == 1 ? 1.0 : -1.0) * 30.0 * ((a + 1) / 2);
      Spot& s = spots_[k++];
      s.unit = Vec2::FromPolarDeg(1.0, deg);
      s.angle = Deg2Rad(deg);
      s.radius = inner + f * params.kickable_margin;
      s.accel = AccelAt(params, std::fabs(Deg2Rad(NormalizeDeg(deg))), s.radius);
    }
  }
  double step = 15.0;
  for (int level = 0; level < kRefineLevels; ++level) {
    rotation_[level] = Vec2::FromPolarDeg(1.0, step);
    rotation_angle_[level] = Deg2Rad(step);
    step *= 0.5;
  }
  // the launch table is built per shot direction when first needed (BuildLaunch); what every
  // direction shares: the ball's velocity from spot e to spot f after decay, and whether one
  // kick of a still player can do it from rest
  for (int e = 0; e < kSpots; ++e) {
    const Vec2 pe = spots_[e].unit * spots_[e].radius;
    for (int f = 0; f < kSpots; ++f) {
      const Vec2 vel = spots_[f].unit * spots_[f].radius - pe;
      const double len = vel.r();
      pair_ok_[e][f] = len <= spots_[e].accel && len <= params.ball_speed_max;
      pair_vel_[e][f] = vel * params.ball_decay;
    }
  }
}

void KickPlanner::BuildLaunch(int q) const {
  // a still player facing +x, the ball at rest on spot e, kicked to spot f, then the final kick
  // along the shot direction q
  const Vec2 u = Vec2::FromPolarDeg(1.0, q * 5.0 - 180.0);
  std::array<double, kSpots> value{};
  for (int e = 0; e < kSpots; ++e) {
    std::array<double, kSpots> fv{};
    for (int f = 0; f < kSpots; ++f) {
      if (!pair_ok_[e][f]) continue;
      fv[f] = SpeedAlong(params_.ball_speed_max, pair_vel_[e][f], spots_[f].accel, u);
      value[e] = std::max(value[e], fv[f]);
    }
    std::array<int, kSpots> order;
    for (int f = 0; f < kSpots; ++f) order[f] = f;
    std::partial_sort(order.begin(), order.begin() + kLaunchFinals, order.end(),
                      [&](int x, int y) { return fv[x] > fv[y] || (fv[x] == fv[y] && x < y); });
    for (int j = 0; j < kLaunchFinals; ++j) launch_final_[q][e][j] = order[j];
  }
  for (int e = 0; e < kSpots; ++e) launch_[q][e] = e;
  std::sort(launch_[q].begin(), launch_[q].end(),
            [&](int x, int y) { return value[x] > value[y] || (value[x] == value[y] && x < y); });
  launch_built_[q] = true;
}

ShotPlan KickPlanner::Plan(const KickState& s, Vec2 target, int max_kicks) const {
  ShotPlan plan;
  max_kicks = std::clamp(max_kicks, 1, kMaxKicks);
  const Vec2 rel = s.ball_pos - s.player_pos;
  const double a0 = KickAccelMax(params_, rel, Vec2::FromPolarDeg(1.0, s.body));
  if (a0 <= 0.0) return plan;
  const PlanSearch search(*this, s, target);

  // one kick
  PlanSearch::Best best;
  int best_n = 0, best_arrival = -1;
  {
    Vec2 u;
    const double sp = search.Final(s.ball_pos, s.ball_vel, a0, &u);
    if (sp > 0.0) {
      best.speed = sp;
      best.release = s.ball_pos;
      best.velocity = u * sp;
      best.first_accel = best.velocity - s.ball_vel;
      best_n = 1;
      best_arrival = search.Arrival(best, 1);
    }
  }
  // more kicks, while they can still arrive sooner (or nothing arrives yet)
  int q = -1;  // the shot's direction in the launch table, once needed
  for (int n = 2; n <= max_kicks; ++n) {
    if (best_arrival >= 0) {
      const int bound = search.ArrivalBound(n);
      if (bound >= 0 && bound >= best_arrival) break;
    }
    PlanSearch::Best c;
    if (n == 2) {
      c = search.TwoKicks(s.ball_pos, s.ball_vel, a0, 0);
    } else if (n == 3) {
      if (q < 0) q = search.Direction(s.ball_pos);
      c = search.ThreeKicks(s.ball_pos, s.ball_vel, a0, q);
    } else {
      if (q < 0) q = search.Direction(s.ball_pos);
      c = search.FourKicks(s.ball_pos, s.ball_vel, a0, q);
    }
    if (c.speed <= 0.0) continue;
    const int arrival = search.Arrival(c, n);
    const bool better = best_n == 0 ||
                        (arrival >= 0 && (best_arrival < 0 || arrival < best_arrival)) ||
                        (arrival < 0 && best_arrival < 0 && c.speed > best.speed);
    if (better) {
      best = c;
      best_n = n;
      best_arrival = arrival;
    }
  }
  if (best_n == 0) return plan;
  plan.valid = true;
  plan.kicks = best_n;
  plan.first_accel = best.first_accel;
  KickCommandFor(params_, rel, s.body, best.first_accel, &plan.first_power, &plan.first_dir);
  plan.release = best.release;
  plan.velocity = best.velocity;
  plan.speed = best.speed;
  plan.arrival = best_arrival;
  plan.target_dist = best.release.dist(target);
  for (int i = 0; i < best.n_spots; ++i) plan.spots[i] = best.spots[i];
  return plan;
}

ShotPlan KickPlanner::Follow(const KickState& s, const ShotPlan& committed, int first,
                             Vec2 target) const {
  ShotPlan plan;
  const Vec2 rel = s.ball_pos - s.player_pos;
  const double a0 = KickAccelMax(params_, rel, Vec2::FromPolarDeg(1.0, s.body));
  const int n_spots = committed.kicks - 1 - first;
  if (a0 <= 0.0 || n_spots < 0) return plan;
  const PlanSearch search(*this, s, target);
  Vec2 b = s.ball_pos, v = s.ball_vel, first_accel;
  double a = a0;
  for (int i = 0; i < n_spots; ++i) {
    const Vec2 unit_r = committed.spots[first + i];
    const double r = unit_r.r();
    if (r <= 0.0) return plan;
    Vec2 spot, v1, accel;
    double a1 = 0.0;
    if (!search.SetUp(b, v, a, i, unit_r / r, unit_r.th(), r, &spot, &v1, &a1, &accel)) {
      return plan;
    }
    if (i == 0) first_accel = accel;
    plan.spots[i] = unit_r;
    b = spot;
    v = v1;
    a = a1;
  }
  Vec2 u;
  const double sp = search.Final(b, v, a, &u);
  if (sp <= 0.0) return plan;
  PlanSearch::Best best;
  best.speed = sp;
  best.release = b;
  best.velocity = u * sp;
  if (n_spots == 0) first_accel = best.velocity - s.ball_vel;
  plan.valid = true;
  plan.kicks = n_spots + 1;
  plan.first_accel = first_accel;
  KickCommandFor(params_, rel, s.body, first_accel, &plan.first_power, &plan.first_dir);
  plan.release = b;
  plan.velocity = best.velocity;
  plan.speed = sp;
  plan.arrival = search.Arrival(best, plan.kicks);
  plan.target_dist = b.dist(target);
  return plan;
}

double KickAccelMax(const Params& params, Vec2 rel, Vec2 body_unit) {
  const double r = rel.r();
  if (r > params.kickable_area()) return 0.0;
  const double c = r > 0.0 ? std::clamp(rel.dot(body_unit) / r, -1.0, 1.0) : 1.0;
  return AccelAt(params, std::acos(c), r);
}

void KickCommandFor(const Params& params, Vec2 rel, double body, Vec2 accel, double* power,
                    double* dir) {
  const double r = rel.r();
  const Vec2 bu = Vec2::FromPolarDeg(1.0, body);
  const double c = r > 0.0 ? std::clamp(rel.dot(bu) / r, -1.0, 1.0) : 1.0;
  const double rate = rcss::KickPowerRate(params, std::acos(c), DistBall(params, r));
  *power = rate > 0.0 ? std::min(accel.r() / rate, params.maxpower) : params.maxpower;
  *dir = NormalizeDeg(accel.th_deg() - body);
}

ShotPlan PlanShot(const Params& params, const KickState& s, Vec2 target, int max_kicks) {
  return KickPlanner(params).Plan(s, target, max_kicks);
}

double LateralNoiseSd(const Params& params, double speed, double distance) {
  if (!(speed > 0.0) || !(distance > 0.0)) return 0.0;
  const double d = params.ball_decay;
  // the cycles to cover distance (or until the ball has all but stopped)
  const auto reach = BallCycles(params, speed, distance);
  const int n = reach ? std::max(1, *reach) : BallTravel::kTable;
  // a velocity error in cycle k (1-based) moves the ball at the end by it times carry_k, the
  // distance a unit velocity covers in the n - k + 1 cycles left: walked from k = n down
  const bool polar = params.noise_model != NoiseModel::kPerComponent;
  double var_move = 0.0, carry = 0.0;
  double v = speed * std::pow(d, n - 1);  // the speed in cycle n
  for (int k = n; k >= 1; --k) {
    carry = 1.0 + d * carry;
    const double bound = params.ball_rand * v;
    // per component: uniform in +-bound (variance bound^2 / 3); polar: length uniform in
    // [0, bound], direction uniform (sideways variance bound^2 / 6)
    var_move += bound * bound / (polar ? 6.0 : 3.0) * carry * carry;
    if (d > 0.0) v /= d;
  }
  // the kick's: length uniform in [0, M], direction uniform (sideways variance M^2 / 6), M
  // at its largest 2 kick_rand; carried over all n cycles
  const double m = 2.0 * params.kick_rand;
  return std::sqrt(var_move + m * m / 6.0 * carry * carry);
}

}  // namespace imbbop::model

// The simulation cycle. Each block names the rcssserver function whose behaviour it reproduces.
#include "imbbop/sim/step.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "imbbop/sim/formulas.h"
#include "imbbop/sim/params.h"
#include "internal.h"

namespace imbbop {

using detail::kEps;

namespace {

double Clamp(double v, double lo, double hi) {
  return std::min(std::max(v, lo), hi);
}

// movement noise (MPObject::noise): polar in rcssserver >= 8, per component in 1999; inlined
// into the per-object moves, which call it for every object every cycle
[[gnu::always_inline]] inline Vec2 Noise(const Params& params, Rng& rng, double rand, Vec2 vel) {
  if (rand <= 0.0) return {};
  const double max_rnd = rand * vel.r();
  if (params.noise_model == NoiseModel::kPerComponent) {
    const double nx = rng.Uniform(-max_rnd, max_rnd);
    const double ny = rng.Uniform(-max_rnd, max_rnd);
    return {nx, ny};
  }
  // polar(U(0, max_rnd), U(-pi, pi)), the direction drawn without trigonometry
  const double len = rng.Uniform(0.0, max_rnd);
  Vec2 dir;
  rng.UnitVector(dir.x, dir.y);
  return dir * len;
}

// --- goal posts (MPObject::_inc, nearestPost, intersect) ---

struct Circle {
  Vec2 c;
  double r;
  bool operator==(const Circle&) const = default;
};

// goal_width is a parameter, so the posts depend on params
Circle NearestPost(const Params& params, Vec2 pos, double size) {
  const double x = Params::kPitchLength * 0.5 - Params::kGoalPostRadius;
  const double y = params.goal_width * 0.5 + Params::kGoalPostRadius;
  return {{pos.x > 0 ? x : -x, pos.y > 0 ? y : -y}, Params::kGoalPostRadius + size};
}

// The first point where the move begin -> end enters circle; false for no entry, for a
// tangent touch, or when the move starts on the circle and leaves it.
bool Intersect(Vec2 begin, Vec2 end, const Circle& circle, Vec2& inter) {
  if (begin == end) return false;
  const Vec2 d = end - begin;
  const double len = d.r();
  if (len < (begin - circle.c).r() - circle.r) return false;  // cannot reach the circle
  // |begin + t d - c|^2 = r^2
  const Vec2 f = begin - circle.c;
  const double a = d.r2();
  const double b = 2.0 * f.dot(d);
  const double c = f.r2() - circle.r * circle.r;
  const double disc = b * b - 4.0 * a * c;
  if (disc <= 0.0) return false;  // misses or touches
  // a move that does not head toward the centre cannot enter (this also covers a move that
  // starts on the circle after a bounce and leaves it)
  if (b >= 0.0 && c >= -1e-12) return false;
  const double sq = std::sqrt(disc);
  const double t0 = (-b - sq) / (2.0 * a);
  const double t1 = (-b + sq) / (2.0 * a);
  const bool in0 = t0 >= 0.0 && t0 <= 1.0;
  const bool in1 = t1 >= 0.0 && t1 <= 1.0;
  if (!in0 && !in1) return false;
  const double t = in0 ? t0 : t1;
  inter = begin + d * t;
  return true;
}

// reflects v's component along normal (the direction from the object to the post centre)
Vec2 ReflectAlong(Vec2 v, Vec2 normal) {
  const double th = normal.th();
  Vec2 local = v.rotated(-th);
  local.x = -local.x;
  return local.rotated(th);
}

template <class Obj>
void MoveWithPosts(const Params& params, Rng& rng, Obj& o, double size, bool& post_hit) {
  // far from every post (the whole move stays clear of their circles): just move
  const double reach = Params::kGoalPostRadius + size + 1e-6;
  const double post_x = Params::kPitchLength * 0.5 - Params::kGoalPostRadius;
  const double post_y = params.goal_width * 0.5 + Params::kGoalPostRadius;
  if (std::fabs(o.pos.x) + std::fabs(o.vel.x) < post_x - reach ||
      std::fabs(std::fabs(o.pos.y) - post_y) > std::fabs(o.vel.y) + reach) {
    o.pos += o.vel;
    return;
  }
  Circle post = NearestPost(params, o.pos, size);
  // an object already inside a post is pushed out and bounced
  while ((o.pos - post.c).r() < post.r) {
    Vec2 diff = o.pos - post.c;
    if (diff == Vec2{}) {
      diff = Vec2::FromPolar(post.r, rng.Uniform(-kPi, kPi));
    } else {
      diff = diff.with_length(post.r);
    }
    o.pos = post.c + diff;
    while ((o.pos - post.c).r() < post.r) {
      diff = diff.with_length(diff.r() * 1.01);
      o.pos = post.c + diff;
    }
    if (o.vel.x != 0.0 || o.vel.y != 0.0) o.vel = ReflectAlong(o.vel, post.c - o.pos);
    post = NearestPost(params, o.pos, size);
    post_hit = true;
  }
  // the move is reflected off every post it enters
  Vec2 new_pos = o.pos + o.vel;
  Circle second_post = NearestPost(params, new_pos, size);
  Vec2 inter;
  for (int guard = 0; guard < 16 && o.pos != new_pos; ++guard) {
    bool second = false;
    if (Intersect(o.pos, new_pos, post, inter)) {
    } else if (!(post == second_post) && Intersect(o.pos, new_pos, second_post, inter)) {
      second = true;
    } else {
      break;
    }
    o.pos = inter;
    const Vec2 to_center = (second ? second_post.c : post.c) - o.pos;
    const Vec2 rem = ReflectAlong(new_pos - o.pos, to_center);
    new_pos = o.pos + rem;
    post = NearestPost(params, o.pos, size);
    second_post = NearestPost(params, new_pos, size);
    o.vel = Vec2::FromPolar(o.vel.r(), rem.th());
    post_hit = true;
  }
  o.pos = new_pos;
}

// MPObject::_inc for the ball; whether it bounced off a goal post
bool IncBall(const Params& params, World& w) {
  Ball& b = w.ball;
  if (b.accel.x != 0.0 || b.accel.y != 0.0) {
    const double a = b.accel.r();
    if (a > params.ball_accel_max) b.accel *= params.ball_accel_max / a;
    b.vel += b.accel;
    const double v = b.vel.r();
    if (v > params.ball_speed_max) b.vel *= params.ball_speed_max / v;
  }
  b.vel += Noise(params, w.rng, params.ball_rand, b.vel);
  bool post_hit = false;
  MoveWithPosts(params, w.rng, b, params.ball_size, post_hit);
  b.vel *= params.ball_decay;
  b.accel = {};
  return post_hit;
}

// MPObject::_inc for a player (Player::updateAngle commits the turn)
void IncPlayer(const Params& params, World& w, Player& p) {
  if (p.accel.x != 0.0 || p.accel.y != 0.0) {
    const double a = p.accel.r();
    if (a > params.player_accel_max) p.accel *= params.player_accel_max / a;
    p.vel += p.accel;
    const double v = p.vel.r();
    if (v > params.player_speed_max) p.vel *= params.player_speed_max / v;
  }
  p.body_rad = p.body_rad_next;
  p.body = Rad2Deg(p.body_rad);
  p.neck = p.neck_next;
  p.vel += Noise(params, w.rng, params.player_rand, p.vel);
  MoveWithPosts(params, w.rng, p, params.player_size, p.collided_post);
  p.vel *= params.player_decay;
  p.accel = {};
}

// Player::turnImpl (before kick-off): angles commit, the player does not move
void TurnOnly(Player& p) {
  p.body_rad = p.body_rad_next;
  p.body = Rad2Deg(p.body_rad);
  p.neck = p.neck_next;
  p.vel = {};
  p.accel = {};
}

// what the legs' dashes of a step share, computed once
struct DashRule {
  double forward_rate;     // rcss::DashDirRate(params, 0): the direction rate of most dashes
  double slowness[2][2];   // [y < 0][left]: the top half's slowness for the side, else 1
  double two_player_size;  // m, 2 player_size

  explicit DashRule(const Params& params)
      : forward_rate(rcss::DashDirRate(params, 0.0)),
        slowness{{1.0, 1.0},
                 {params.slowness_on_top_for_right_team, params.slowness_on_top_for_left_team}},
        two_player_size(2.0 * params.player_size) {}
};

// the legs' dash (Leg::dash), turned into the player's acceleration and stamina use
void ApplyPendingDash(const Params& params, const DashRule& rule, Rng& rng, Player& p) {
  if (!p.dash_pending) return;
  p.dash_pending = false;
  const double power = p.dash_power;
  const bool back = power < 0.0;
  double dir = p.dash_dir;
  double dir_rate = 1.0;
  if (params.omni_dash) {
    // the rate of the clipped, stepped direction (the traces show a sent 200 acts as 180);
    // DashDirRate depends on |dir| only, so -0 has the forward rate too
    dir_rate = dir == 0.0 ? rule.forward_rate : rcss::DashDirRate(params, dir);
  } else {
    dir = 0.0;
  }
  // read without a branch: which half a player is in changes unpredictably
  const double slowness = rule.slowness[p.pos.y < 0.0][p.side == Side::kLeft];
  // two legs (v19): each costs half; when stamina cannot pay, the total is capped and split
  // again, the right leg's share computed with the left's already-updated share in the
  // denominator (a server quirk: the shares then sum to more than was paid)
  const double c_leg = back ? -power : power * 0.5;
  const double total = std::min(2.0 * c_leg, p.stamina + params.extra_stamina);
  if (2.0 * c_leg < 1e-5) return;
  const double c_left = total * c_leg / (c_leg + c_leg);
  const double c_right = total * c_leg / (c_left + c_leg);
  // unit vectors of the body and of the dash (one sincos for a forward dash)
  const Vec2 e = Vec2::FromPolar(1.0, p.body_rad);
  const Vec2 u = dir == 0.0 ? e : Vec2::FromPolar(1.0, NormalizeRad(p.body_rad + Deg2Rad(dir)));
  auto leg_accel = [&](double consumed) {
    const double pw =
        Clamp(back ? -consumed : 2.0 * consumed, params.min_dash_power, params.max_dash_power);
    const double mag = rcss::DashAccel(params, pw, p.effort, dir_rate) / slowness;
    return pw < 0.0 ? u * -mag : u * mag;
  };
  const Vec2 a_left = leg_accel(c_left);
  // equal shares (stamina enough for both legs) give the same acceleration
  const Vec2 a_right = c_right == c_left ? a_left : leg_accel(c_right);
  const Vec2 v_left = p.vel + a_left;
  const Vec2 v_right = p.vel + a_right;
  p.accel += (v_left + v_right) * 0.5 - p.vel;
  // unequal legs turn the player (omega in rad)
  const double omega = (v_left.dot(e) - v_right.dot(e)) / rule.two_player_size;
  if (omega != 0.0) {
    const double noise =
        params.player_rand > 0.0 ? rng.Uniform(-params.player_rand, params.player_rand) : 0.0;
    p.body_rad_next = NormalizeRad(p.body_rad + (1.0 + noise) * omega);
  }
  p.stamina = std::max(0.0, p.stamina - total);
}

// Player::updateStamina and updateCapacity's parameters, read once per step: as locals they
// stay in registers (the players' stores could alias params for the compiler)
struct StaminaRule {
  double recover_dec_thr, recover_min, recover_dec;  // recover_dec_thr in stamina units
  double effort_dec_thr, effort_min, effort_dec;     // thresholds in stamina units
  double effort_inc_thr, effort_init, effort_inc;
  double stamina_inc_max, stamina_max;
  bool capacity;  // stamina_capacity >= 0

  explicit StaminaRule(const Params& params)
      : recover_dec_thr(params.recover_dec_thr * params.stamina_max),
        recover_min(params.recover_min),
        recover_dec(params.recover_dec),
        effort_dec_thr(params.effort_dec_thr * params.stamina_max),
        effort_min(params.effort_min),
        effort_dec(params.effort_dec),
        effort_inc_thr(params.effort_inc_thr * params.stamina_max),
        effort_init(params.effort_init),
        effort_inc(params.effort_inc),
        stamina_inc_max(params.stamina_inc_max),
        stamina_max(params.stamina_max),
        capacity(params.stamina_capacity >= 0.0) {}
};

// Player::updateStamina and updateCapacity
void UpdateStamina(const StaminaRule& r, Player& p) {
  if (p.stamina <= r.recover_dec_thr) {
    if (p.recovery > r.recover_min) p.recovery -= r.recover_dec;
    if (p.recovery < r.recover_min) p.recovery = r.recover_min;
  }
  if (p.stamina <= r.effort_dec_thr) {
    if (p.effort > r.effort_min) p.effort -= r.effort_dec;
    if (p.effort < r.effort_min) p.effort = r.effort_min;
  }
  if (p.stamina >= r.effort_inc_thr) {
    if (p.effort < r.effort_init) {
      p.effort += r.effort_inc;
      if (p.effort > r.effort_init) p.effort = r.effort_init;
    }
  }
  double inc = std::min(p.recovery * r.stamina_inc_max, r.stamina_max - p.stamina);
  if (r.capacity && inc > p.capacity) inc = p.capacity;
  p.stamina += inc;
  if (p.stamina > r.stamina_max) p.stamina = r.stamina_max;
  if (r.capacity) {
    p.capacity -= inc;
    if (p.capacity < 0.0) p.capacity = 0.0;
  }
  if (p.catch_ban > 0) --p.catch_ban;
}

bool InRect(Vec2 p, double length, double width) {
  return p.x >= 0.0 && p.x <= length && p.y >= -width * 0.5 && p.y <= width * 0.5;
}

}  // namespace

bool Kickable(const Params& params, const World& world, int slot) {
  const Player& p = world.players[slot];
  const double area = params.kickable_area();
  return p.enabled && p.pos.dist2(world.ball.pos) <= area * area;
}

namespace detail {

// Stadium::calcCollisionPos: both objects pushed apart about their midpoint
template <class A, class B>
void CollisionPos(Rng& rng, Vec2 apos, double asize, Vec2 bpos, double bsize, Vec2& a_out,
                  Vec2& b_out) {
  const Vec2 mid = (apos + bpos) / 2.0;
  Vec2 mid2a = apos - mid;
  Vec2 mid2b = bpos - mid;
  const double half = (asize + bsize) / 2.0 + kEps;
  if (apos == bpos || ((apos - mid).r() < kEps && (bpos - mid).r() < kEps)) {
    const double a_ang = rng.Uniform(-kPi, kPi);
    const double b_ang = NormalizeRad(a_ang + kPi);
    mid2a = Vec2::FromPolar(half, a_ang);
    mid2b = Vec2::FromPolar(half, b_ang);
  } else {
    mid2a = mid2a.with_length(half);
    mid2b = mid2b.with_length(half);
  }
  a_out = mid + mid2a;
  b_out = mid + mid2b;
  const double dist2 = (asize + bsize) * (asize + bsize);
  for (int count = 0; a_out.dist2(b_out) < dist2 && count < 10; ++count) {
    mid2a = mid2a.with_length(mid2a.r() * 1.0001);
    mid2b = mid2b.with_length(mid2b.r() * 1.0001);
    a_out = mid + mid2a;
    b_out = mid + mid2b;
  }
}

namespace {

// player pairs
constexpr int kMaxPairs = kMaxPlayers * (kMaxPlayers - 1) / 2;

// The pair search of Collisions. Only pairs in the same or neighbouring columns (x bands of
// width max(1, 1.001 pp) m) are tested: two columns apart, |dx| > pp, so dx * dx + dy * dy >=
// pp * pp in floating point too (rounding is monotonic; the margin covers the columns' rounding
// for |x| <= 2e6 m). Other positions (far, infinite, NaN) fall back to testing every pair.
struct PairSearch {
  static constexpr int kColumns = 128;  // the pitch and its margins (115 m) at 1 m a column
  double per_m;                         // columns per m
  double pp2;                           // squared collision distance
  std::array<double, kMaxPlayers> px, py;
  std::array<int, kMaxPlayers> col;                // column + 1 of on[k]
  std::array<std::uint32_t, kColumns + 2> in_col;  // bit k set: on[k] in the column (valid in
                                                   // the columns next to a player's)
  bool near = true;                                // |x| + |y| <= 2e6 m for every player

  explicit PairSearch(double pp) : per_m(1.0 / std::max(1.0, pp * 1.001)), pp2(pp * pp) {}

  // Enters the players on[0..n) at their positions.
  void Build(const World& w, const std::array<int, kMaxPlayers>& on, int n) {
    near = true;
    if (n >= 12) {
      in_col.fill(0);
      for (int k = 0; k < n; ++k) {
        Enter(k, w.players[on[k]].pos);
        in_col[col[k]] |= std::uint32_t{1} << k;
      }
      return;
    }
    // few players: only the columns Pairs reads are cleared
    for (int k = 0; k < n; ++k) {
      Enter(k, w.players[on[k]].pos);
      in_col[col[k] - 1] = in_col[col[k]] = in_col[col[k] + 1] = 0;
    }
    for (int k = 0; k < n; ++k) in_col[col[k]] |= std::uint32_t{1} << k;
  }
  void Enter(int k, Vec2 q) {
    px[k] = q.x;
    py[k] = q.y;
    near &= std::fabs(q.x) + std::fabs(q.y) <= 2.0e6;  // false for an infinity or a NaN
    // max before min: a NaN becomes column 0 instead of an undefined conversion
    const double c = std::min(kColumns - 1.0, std::max(0.0, q.x * per_m + kColumns / 2));
    col[k] = static_cast<int>(c) + 1;
  }
  // The pairs (ka, kb), ka < kb < n, that collide (their dist2 not at least pp * pp), as
  // ka * kMaxPlayers + kb in increasing order: those the loop over every pair collides, in its
  // order.
  int Pairs(int n, std::array<int, kMaxPairs>& pairs) const {
    int n_pairs = 0;
    for (int ka = 0; ka + 1 < n; ++ka) {
      const int c = col[ka];
      std::uint32_t cand = near ? in_col[c - 1] | in_col[c] | in_col[c + 1] : ~std::uint32_t{0};
      cand &= ~std::uint32_t{0} << (ka + 1);  // kb > ka
      for (; cand != 0; cand &= cand - 1) {
        const int kb = std::countr_zero(cand);
        if (kb >= n) break;
        const double dx = px[ka] - px[kb];
        const double dy = py[ka] - py[kb];
        if (dx * dx + dy * dy >= pp2) continue;
        pairs[n_pairs++] = ka * kMaxPlayers + kb;
      }
    }
    return n_pairs;
  }
};

}  // namespace

void Collisions(const Params& params, World& w) {
  // accumulated collision positions (MPObject::collide / moveToCollisionPos), by index into on;
  // trivially constructible, so that only the enabled players' entries are ever written
  struct Acc {
    double x, y;
    int count;
    bool collided;
    void Add(Vec2 p) {
      x += p.x;
      y += p.y;
      ++count;
      collided = true;
    }
    Vec2 Mean() const { return {x / count, y / count}; }
  };
  Acc ball_acc{0.0, 0.0, 0, false};
  std::array<Acc, kMaxPlayers> acc;
  const double bp = params.ball_size + params.player_size;
  const double bp2 = bp * bp;
  PairSearch search(2.0 * params.player_size);
  std::array<int, kMaxPairs> pairs;
  // the enabled slots, in slot order (the searches below then cost nothing for empty slots);
  // first_touch: the first whose player touches the ball
  std::array<int, kMaxPlayers> on;
  int n_on = 0;
  int first_touch = -1;
  for (int i = 0; i < kMaxPlayers; ++i) {
    const Player& p = w.players[i];
    if (!p.enabled) continue;
    if (first_touch < 0 && i != w.ball_catcher && !(w.ball.pos.dist2(p.pos) >= bp2)) {
      first_touch = n_on;
    }
    on[n_on++] = i;
  }
  // the sums, cleared at the first contact (most calls have none) and after each pass that
  // moved something (the others end the loop)
  bool contact = false;
  auto start_sums = [&] {
    if (contact) return;
    for (int k = 0; k < n_on; ++k) acc[k] = {0.0, 0.0, 0, false};
    contact = true;
  };
  int max_loop = 10;
  for (;;) {
    bool col = false;
    if (first_touch >= 0) {
      start_sums();
      // the players before first_touch do not touch the ball; from it on, the referee's calls
      // may move the ball and the players
      for (int k = first_touch; k < n_on; ++k) {
        const int i = on[k];
        Player& p = w.players[i];
        if (i == w.ball_catcher) continue;
        if (w.ball.pos.dist2(p.pos) >= bp2) continue;
        col = true;
        p.collided_ball = true;
        RefereeBallTouched(params, w, i);
        if (w.play_mode == PlayMode::kPlayOn) {
          Vec2 bpos, ppos;
          CollisionPos<Ball, Player>(w.rng, w.ball.pos, params.ball_size, p.pos, params.player_size,
                                     bpos, ppos);
          ball_acc.Add(bpos);
          acc[k].Add(ppos);
        } else {
          // outside play_on the ball stays and the player is pushed off it
          Vec2 b2p;
          if (w.ball.pos == p.pos) {
            b2p = Vec2::FromPolar(bp + kEps, w.rng.Uniform(-kPi, kPi));
          } else {
            b2p = (p.pos - w.ball.pos).with_length(bp + kEps);
          }
          ball_acc.Add(w.ball.pos);
          acc[k].Add(w.ball.pos + b2p);
        }
      }
    }
    // the player pairs that collide, in the order of the loop over every pair (ka < kb), from
    // the positions after the ball's loop (whose referee calls may move players)
    int n_pairs = 0;
    if (n_on >= 2) {
      search.Build(w, on, n_on);
      n_pairs = search.Pairs(n_on, pairs);
    }
    if (n_pairs > 0) start_sums();
    for (int q = 0; q < n_pairs; ++q) {
      const int ka = pairs[q] / kMaxPlayers;
      const int kb = pairs[q] % kMaxPlayers;
      Player& a = w.players[on[ka]];
      Player& b = w.players[on[kb]];
      col = true;
      a.collided_player = b.collided_player = true;
      Vec2 apos, bpos;
      CollisionPos<Player, Player>(w.rng, a.pos, params.player_size, b.pos, params.player_size,
                                   apos, bpos);
      acc[ka].Add(apos);
      acc[kb].Add(bpos);
    }
    if (!col) break;
    if (ball_acc.count > 0) w.ball.pos = ball_acc.Mean();
    ball_acc.x = ball_acc.y = 0.0;
    ball_acc.count = 0;
    for (int k = 0; k < n_on; ++k) {
      if (acc[k].count == 0) continue;
      w.players[on[k]].pos = acc[k].Mean();
      acc[k].x = acc[k].y = 0.0;
      acc[k].count = 0;
    }
    if (--max_loop <= 0) break;
    // the next pass's first player on the ball
    first_touch = -1;
    for (int k = 0; k < n_on; ++k) {
      const Player& p = w.players[on[k]];
      if (on[k] != w.ball_catcher && !(w.ball.pos.dist2(p.pos) >= bp2)) {
        first_touch = k;
        break;
      }
    }
  }
  // every collided object bounces back (MPObject::updateCollisionVel)
  if (!contact) return;
  if (ball_acc.collided) w.ball.vel *= -0.1;
  for (int k = 0; k < n_on; ++k) {
    if (acc[k].collided) w.players[on[k]].vel *= -0.1;
  }
}

void PlacePlayersInField(World& w) {
  const double hx = Params::kPitchLength * 0.5 + Params::kPitchMargin;
  const double hy = Params::kPitchWidth * 0.5 + Params::kPitchMargin;
  for (Player& p : w.players) {
    if (!p.enabled) continue;
    // within the area (|x| <= hx and |y| <= hy; false for a NaN, as the four comparisons), in
    // one test: the players are inside nearly always
    if ((std::fabs(p.pos.x) <= hx) & (std::fabs(p.pos.y) <= hy)) continue;
    // RArea::nearestEdge: to the nearer pair of edges, clamped along the other axis
    const double dx = std::min(std::fabs(p.pos.x + hx), std::fabs(p.pos.x - hx));
    const double dy = std::min(std::fabs(p.pos.y + hy), std::fabs(p.pos.y - hy));
    if (dx < dy) {
      p.pos = {std::fabs(p.pos.x + hx) < std::fabs(p.pos.x - hx) ? -hx : hx,
               Clamp(p.pos.y, -hy, hy)};
    } else {
      p.pos = {Clamp(p.pos.x, -hx, hx),
               std::fabs(p.pos.y + hy) < std::fabs(p.pos.y - hy) ? -hy : hy};
    }
  }
}

}  // namespace detail

bool ApplyTurnNeck(const Params& params, World& w, int slot, double moment) {
  Player& p = w.players[slot];
  if (!p.enabled || p.turn_neck_done) return false;
  p.neck_next = Clamp(p.neck + Clamp(moment, params.minneckmoment, params.maxneckmoment),
                      params.minneckang, params.maxneckang);
  ++p.counts.turn_neck;
  p.turn_neck_done = true;
  return true;
}

namespace {

// Player::tackle's modes in which a successful tackle does not touch the ball
bool TackleIgnored(PlayMode m) {
  switch (m) {
    case PlayMode::kBeforeKickOff:
    case PlayMode::kAfterGoalLeft:
    case PlayMode::kAfterGoalRight:
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
    case PlayMode::kIllegalDefenseLeft:  // player.cpp:2132
    case PlayMode::kIllegalDefenseRight:
    case PlayMode::kFoulChargeLeft:
    case PlayMode::kFoulChargeRight:
    case PlayMode::kFoulPushLeft:
    case PlayMode::kFoulPushRight:
    case PlayMode::kBackPassLeft:
    case PlayMode::kBackPassRight:
    case PlayMode::kFreeKickFaultLeft:
    case PlayMode::kFreeKickFaultRight:
    case PlayMode::kTimeOver:
      return true;
    default:  // catch_fault_l/r included, as in the server
      return false;
  }
}

// a kick's or a tackle's noise: a length in [0, max_rand) in a random direction (the draws in
// this order: Player::kick, Player::tackle)
Vec2 KickNoise(Rng& rng, double max_rand) {
  const double len = rng.Uniform(0.0, max_rand);
  Vec2 dir;
  rng.UnitVector(dir.x, dir.y);
  return dir * len;
}

// Player::tackle (protocol >= 12): the command is taken whatever happens and bans the body
// commands for tackle_cycles; the ball, if within the tackle area, is taken with the
// probability 1 - ((x / tackle_dist)^e + (|y| / tackle_width)^e) in the body's frame
void Tackle(const Params& params, World& w, int slot, const BodyCommand& cmd,
            const ForcedDraws* forced) {
  Player& p = w.players[slot];
  p.command_done = true;
  p.tackle_cycles = static_cast<int>(params.tackle_cycles);
  ++p.counts.tackle;
  bool foul = cmd.b != 0.0;
  const Vec2 rel = (w.ball.pos - p.pos).rotated(-p.body_rad);
  const double dist = rel.x > 0.0 ? params.tackle_dist : params.tackle_back_dist;
  if (std::fabs(dist) <= 1.0e-5) return;  // no tackle area on this side: no referee call
  double exponent = params.tackle_exponent;
  if (foul) {
    // an intentional foul only if an opponent can kick the ball; then foul_exponent
    foul = false;
    for (int i = 0; i < kMaxPlayers; ++i) {
      const Player& o = w.players[i];
      if (o.enabled && o.side != p.side && Kickable(params, w, i)) {
        foul = true;
        exponent = params.foul_exponent;
        break;
      }
    }
  }
  const double prob = std::pow(std::fabs(rel.x) / dist, exponent) +
                      std::pow(std::fabs(rel.y) / params.tackle_width, exponent);
  if (prob >= 1.0 || !detail::Draw(w.rng, 1.0 - prob, forced != nullptr ? forced->tackle : -1)) {
    detail::RefereeFailedKickTaken(params, w, slot);  // Stadium::failedTackleTaken
    return;
  }
  if (TackleIgnored(w.play_mode)) return;
  if (foul) p.tackle_cycles = 0;  // an intentional foul's tackler is not held
  const double angle = Deg2Rad(Clamp(cmd.a, params.minmoment, params.maxmoment));
  double eff =
      (params.max_back_tackle_power +
       (params.max_tackle_power - params.max_back_tackle_power) * (1.0 - std::fabs(angle) / kPi)) *
      params.tackle_power_rate;
  eff *= 1.0 - 0.5 * (std::fabs(rel.th()) / kPi);
  Vec2 accel = Vec2::FromPolar(eff, angle + p.body_rad);
  if (params.kick_rand > 0.0) {
    const double pos_rate = 0.5 + 0.5 * (1.0 - prob);
    const double speed_rate =
        0.5 + 0.5 * (w.ball.vel.r() / (params.ball_speed_max * params.ball_decay));
    const double max_rand = params.kick_rand * params.tackle_rand_factor * (pos_rate + speed_rate);
    accel += KickNoise(w.rng, max_rand);
  }
  // Stadium::tackleTaken
  w.ball_catcher = -1;
  w.ball.accel += accel;
  detail::RefereeTackleTaken(params, w, slot, accel.r(), foul, forced);
}

}  // namespace

bool ApplyBody(const Params& params, World& w, int slot, const BodyCommand& cmd, Events* events,
               const ForcedDraws* forced) {
  Player& p = w.players[slot];
  if (!p.enabled || p.command_done || cmd.kind == BodyCommand::Kind::kNone) return false;
  switch (cmd.kind) {
    case BodyCommand::Kind::kNone:
      return false;
    case BodyCommand::Kind::kDash: {
      // Player::dash: the legs take the command; it acts at the step
      p.dash_power = Clamp(cmd.a, params.min_dash_power, params.max_dash_power);
      double dir = Clamp(cmd.b, params.min_dash_angle, params.max_dash_angle);
      if (params.dash_angle_step >= kEps) {
        dir = params.dash_angle_step * std::rint(dir / params.dash_angle_step);
      }
      p.dash_dir = dir;
      p.dash_pending = true;
      p.dash_cycles = 1;
      ++p.counts.dash;
      p.command_done = true;
      return true;
    }
    case BodyCommand::Kind::kTurn: {
      // Player::turn
      const double moment = Clamp(cmd.a, params.minmoment, params.maxmoment);
      const double noise =
          params.player_rand > 0.0 ? w.rng.Uniform(-params.player_rand, params.player_rand) : 0.0;
      p.body_rad_next =
          NormalizeRad(p.body_rad + rcss::EffectiveTurn((1.0 + noise) * Deg2Rad(moment), p.vel.r(),
                                                        params.inertia_moment));
      ++p.counts.turn;
      p.command_done = true;
      return true;
    }
    case BodyCommand::Kind::kKick: {
      // Player::kick
      p.command_done = true;
      p.kick_issued = true;
      const double power = Clamp(cmd.a, params.minpower, params.maxpower);
      const double dir = Clamp(cmd.b, params.minmoment, params.maxmoment);
      if (KicksIgnored(w.play_mode)) return true;
      if (!Kickable(params, w, slot)) {
        detail::RefereeFailedKickTaken(params, w, slot);  // a miss: OffsideRef looks at it
        return true;
      }
      const Vec2 rpos = w.ball.pos - p.pos;
      const double dir_diff = rcss::KickDirDiffRad(rpos, p.body_rad);
      const double dist_ball = rcss::KickDistBall(params, rpos.r());
      const double eff = rcss::KickAccel(params, power, dir_diff, dist_ball);
      Vec2 accel = Vec2::FromPolar(eff, Deg2Rad(dir) + p.body_rad);
      if (params.kick_rand > 0.0) {
        const double pos_rate = 0.5 + 0.25 * (dir_diff / kPi + dist_ball / params.kickable_margin);
        const double speed_rate =
            0.5 + 0.5 * (w.ball.vel.r() / (params.ball_speed_max * params.ball_decay));
        const double max_rand =
            params.kick_rand * (power / params.maxpower) * (pos_rate + speed_rate);
        accel += KickNoise(w.rng, max_rand);
      }
      // Stadium::kickTaken
      w.ball_catcher = -1;
      w.ball.accel += accel;
      detail::RefereeKickTaken(params, w, slot, events);
      ++p.counts.kick;
      return true;
    }
    case BodyCommand::Kind::kCatch: {
      // Player::goalieCatch
      p.command_done = true;
      if (!p.goalie || p.catch_ban > 0 ||
          (w.play_mode != PlayMode::kPlayOn && !IsPenaltyShootOut(w.play_mode))) {
        return true;  // player.cpp:1538: play_on and the penalty modes only
      }
      p.catch_ban = static_cast<int>(params.catch_ban_cycle);
      const double catch_angle =
          p.body_rad + Deg2Rad(Clamp(cmd.a, params.min_catch_angle, params.max_catch_angle));
      const Vec2 rotated = (w.ball.pos - p.pos).rotated(-catch_angle);
      if (!InRect(rotated, params.catchable_area_l, params.catchable_area_w)) return true;
      if (w.rng.Bernoulli(params.catch_probability)) {
        Vec2 to_ball = w.ball.pos - p.pos;
        const double mag = to_ball.r() - params.ball_size - params.player_size;
        to_ball = to_ball.with_length(mag);
        p.pos += to_ball;
        p.body_rad_next = to_ball.th();
        p.vel = {};
        ++p.counts.catch_;
        p.goalie_moves = 0;
        detail::RefereeBallCaught(params, w, slot, events);
      } else {
        // the ball is punched: its velocity mirrored in the catch frame
        Vec2 v = w.ball.vel.rotated(-catch_angle);
        v.x = -v.x;
        v = v.rotated(catch_angle);
        w.ball.accel += v - w.ball.vel;
        detail::RefereeBallPunched(params, w, slot);
        ++p.counts.catch_;
        p.goalie_moves = 0;
      }
      return true;
    }
    case BodyCommand::Kind::kMove: {
      // Player::move: coordinates in the player's own frame
      const Vec2 target{cmd.a * Sign(p.side), cmd.b * Sign(p.side)};
      if (w.play_mode == PlayMode::kBeforeKickOff || w.play_mode == PlayMode::kAfterGoalLeft ||
          w.play_mode == PlayMode::kAfterGoalRight) {
        p.pos = target;
        detail::Collisions(params, w);
      } else if ((w.play_mode == PlayMode::kFreeKickLeft ||
                  w.play_mode == PlayMode::kFreeKickRight) &&
                 w.ball_catcher == slot) {
        if (params.goalie_max_moves < 0 || p.goalie_moves < params.goalie_max_moves) {
          p.pos = target;
          ++p.goalie_moves;
        }
        // a refused move (too_many_moves) still counts as the cycle's body command
      } else {
        return false;
      }
      p.command_done = true;
      ++p.counts.move;
      return true;
    }
    case BodyCommand::Kind::kTackle:
      Tackle(params, w, slot, cmd, forced);
      return true;
  }
  return false;
}

void TrainerMoveBall(World& w, Vec2 pos, Vec2 vel) {
  w.ball.pos = pos;
  w.ball.vel = vel;
  w.ball.accel = {};
}

void TrainerMovePlayer(const Params& params, World& w, int slot, Vec2 pos, const double* body,
                       const Vec2* vel) {
  Player& p = w.players[slot];
  p.pos = pos;
  // the trainer's angle is clipped to the moment's range, not normalised (Coach::move)
  if (body != nullptr) {
    p.body_rad = p.body_rad_next = Deg2Rad(Clamp(*body, params.minmoment, params.maxmoment));
    p.body = Rad2Deg(p.body_rad);
  }
  if (vel != nullptr) p.vel = *vel;
  detail::Collisions(params, w);
}

void TrainerRecover(const Params& params, World& w) {
  for (Player& p : w.players) {
    if (!p.enabled) continue;
    p.stamina = params.stamina_max;
    p.recovery = 1.0;
    p.effort = params.effort_init;  // player type 0's effort max
    p.capacity = params.stamina_capacity;
  }
}

void TrainerChangeMode(const Params& params, World& w, PlayMode mode) {
  detail::ChangePlayMode(params, w, mode);
}

// Stadium::kickOff (keepaway mode is not simulated)
void TrainerStart(const Params& params, World& w) {
  const int half = params.half_time_cycles();
  const int extra = params.extra_half_time_cycles();
  const int normal = half * static_cast<int>(params.nr_normal_halfs);
  const bool half_start = half <= 0 || (w.time <= normal && w.time % half == 0) ||
                          (w.time > normal && extra > 0 && (w.time - normal) % extra == 0);
  if (!half_start) return;
  int t = w.time;
  int len = half;
  if (t > normal) {
    t -= normal;
    len = extra;
  }
  const Side side = (len <= 0 || (t / len) % 2 == 0) ? Side::kLeft : Side::kRight;
  if (params.nr_normal_halfs >= 0.0 && w.time < normal) TrainerRecover(params, w);
  detail::PlaceBall(params, w,
                    side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight, side,
                    {0.0, 0.0});
}

Events Step(const Params& params, World& w) {
  Events ev;
  ev.mode_before = w.play_mode;
  // the enabled slots, once (no step enables or disables a player)
  std::array<Player*, kMaxPlayers> on;
  int n_on = 0;
  for (Player& p : w.players) {
    if (p.enabled) on[n_on++] = &p;
  }
  // the legs' dashes become accelerations; this cycle's command flags are cleared
  const DashRule dash_rule(params);
  for (int k = 0; k < n_on; ++k) {
    Player& p = *on[k];
    ApplyPendingDash(params, dash_rule, w.rng, p);
    p.kicked = p.kick_issued;
    p.kick_issued = false;
    // Player::resetCommandFlags: a tackle's or a foul's ban outlasts the cycle
    if (p.dash_cycles >= 0) --p.dash_cycles;
    if (p.tackle_cycles > 0) --p.tackle_cycles;
    if (p.foul_cycles > 0) --p.foul_cycles;
    p.command_done = p.tackle_cycles > 0 || p.foul_cycles > 0;
    p.turn_neck_done = false;
    p.collided_ball = p.collided_player = p.collided_post = false;
  }
  const PlayMode mode = w.play_mode;
  if (mode == PlayMode::kBeforeKickOff) {
    for (int k = 0; k < n_on; ++k) TurnOnly(*on[k]);
    ++w.stoppage_time;
    detail::RefereeAnalyse(params, w, ev);
  } else if (mode == PlayMode::kTimeOver) {
    ++w.stoppage_time;
  } else {
    const bool stoppage = IsStoppage(mode);
    if (stoppage) w.ball_catcher = -1;
    // Stadium::incMovableObjects
    ev.ball_hit_post = IncBall(params, w);
    for (int k = 0; k < n_on; ++k) IncPlayer(params, w, *on[k]);
    detail::Collisions(params, w);
    if (w.ball_catcher >= 0) {
      const Player& g = w.players[w.ball_catcher];
      w.ball.pos = g.pos + Vec2::FromPolar(params.player_size + params.ball_size, g.body_rad);
      w.ball.vel = {};
      w.ball.accel = {};
    }
    if (stoppage) {
      ++w.stoppage_time;
      detail::RefereeAnalyse(params, w, ev);
      if (w.play_mode != mode) {
        ++w.time;
        w.stoppage_time = 0;
      }
    } else {
      ++w.time;
      w.stoppage_time = 0;
      detail::RefereeAnalyse(params, w, ev);
    }
  }
  const StaminaRule stamina_rule(params);
  for (int k = 0; k < n_on; ++k) UpdateStamina(stamina_rule, *on[k]);
  ev.mode_after = w.play_mode;
  return ev;
}

Events Step(const Params& params, World& w, const Commands& commands) {
  // the server reads its clients in a shuffled order
  std::array<int, kMaxPlayers> order;
  int n = 0;
  for (int i = 0; i < kMaxPlayers; ++i) {
    if (w.players[i].enabled) order[n++] = i;
  }
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(w.rng.Below(static_cast<std::uint64_t>(i) + 1));
    std::swap(order[i], order[j]);
  }
  Events pre;
  for (int k = 0; k < n; ++k) {
    const int slot = order[k];
    const PlayerCommands& c = commands[slot];
    if (c.turn_neck) ApplyTurnNeck(params, w, slot, c.neck_moment);
    if (c.change_view) ApplyChangeView(w, slot, c.view_width, c.view_quality);
    ApplyBody(params, w, slot, c.body, &pre);
  }
  Events ev = Step(params, w);
  ev.caught = ev.caught || pre.caught;
  return ev;
}

}  // namespace imbbop

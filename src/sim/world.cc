#include "imbbop/sim/world.h"

#include <bit>
#include <cstring>

#include "imbbop/sim/params.h"

namespace imbbop {

World MakeWorld(const Params& params, std::uint64_t seed) {
  World w;
  w.rng.Seed(seed);
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    Player& p = w.players[slot];
    p.side = SideOfSlot(slot);
    p.unum = UnumOfSlot(slot);
    // rcssserver parks a disabled player off the pitch beyond the top touchline
    p.pos = {-p.unum * 3.0 * Sign(p.side), -Params::kPitchWidth / 2.0 - 3.0};
    p.stamina = params.stamina_max;
    p.effort = params.effort_init;
    p.recovery = params.recover_init;
    p.capacity = params.stamina_capacity;
  }
  // Stadium's constructor: the teams' points start at start_goal_l/r
  w.score = {static_cast<int>(params.start_goal_l), static_cast<int>(params.start_goal_r)};
  return w;
}

Player& AddPlayer(const Params& params, World& world, Side side, int unum, bool goalie, Vec2 pos,
                  double body) {
  Player& p = world.player(side, unum);
  p = Player{};
  p.enabled = true;
  p.side = side;
  p.unum = unum;
  p.goalie = goalie;
  p.pos = pos;
  p.body_rad = p.body_rad_next = Deg2Rad(NormalizeDeg(body));
  p.body = Rad2Deg(p.body_rad);
  p.stamina = params.stamina_max;
  p.effort = params.effort_init;
  p.recovery = params.recover_init;
  p.capacity = params.stamina_capacity;
  return p;
}

namespace {

// FNV-1a over the bytes of plain values
struct Hasher {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void Bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 0x100000001b3ULL;
    }
  }
  void D(double v) {
    if (v == 0.0) v = 0.0;  // -0 and +0 hash alike
    const auto bits = std::bit_cast<std::uint64_t>(v);
    Bytes(&bits, sizeof bits);
  }
  void I(std::int64_t v) { Bytes(&v, sizeof v); }
  void V(Vec2 v) {
    D(v.x);
    D(v.y);
  }
};

}  // namespace

std::uint64_t Hash(const World& w) {
  Hasher h;
  h.I(w.time);
  h.I(w.stoppage_time);
  h.I(static_cast<int>(w.play_mode));
  h.I(Sign(w.kick_off_side));
  h.I(w.score[0]);
  h.I(w.score[1]);
  h.V(w.ball.pos);
  h.V(w.ball.vel);
  for (const Player& p : w.players) {
    h.I(p.enabled);
    if (!p.enabled) continue;
    h.I(p.goalie);
    h.V(p.pos);
    h.V(p.vel);
    h.D(p.body_rad);
    h.D(p.neck);
    h.D(p.stamina);
    h.D(p.effort);
    h.D(p.recovery);
    h.D(p.capacity);
    h.I(p.catch_ban);
    h.I(p.goalie_moves);
    h.I(p.tackle_cycles);
    h.I(p.foul_cycles);
    h.I(p.dash_cycles);
    h.I(p.yellow_card);
    h.I(p.red_card);
    h.I(p.foul_count);
    h.I(static_cast<int>(p.view_width));
    h.I(p.view_high);
    h.I(p.synch_see);
    const CommandCounts& c = p.counts;
    for (const int n :
         {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.tackle}) {
      h.I(n);
    }
  }
  h.I(w.ball_catcher);
  h.I(w.referee.touch.last_toucher);
  h.I(w.referee.ball_stuck.cycles);
  h.I(w.referee.free_kick.drop_timer);
  h.I(w.referee.free_kick.goal_kick_count);
  h.I(w.referee.touch.after_goal_time);
  h.I(w.referee.time.half_time_count);
  h.I(w.referee.offside.n_candidates);
  h.I(w.referee.offside.after_offside_time);
  h.I(w.referee.foul.after_foul_time);
  const IllegalDefenseRefState& d = w.referee.illegal_defense;
  h.I(d.counter[0]);
  h.I(d.counter[1]);
  h.I(Sign(d.last_kicker_side));
  h.I(d.last_kick_time);
  h.I(d.after_time);
  const PenaltyRefState& pen = w.referee.penalty;
  h.I(pen.started);
  h.I(pen.time_over);
  h.I(Sign(pen.pen_side));
  h.I(Sign(pen.taker_side));
  h.I(pen.timer);
  h.I(pen.nr_taken);
  h.I(pen.last_taker);
  h.V(pen.prev_ball_pos);
  for (int s = 0; s < 2; ++s) {
    h.I(pen.taken_by[s]);
    h.I(pen.points[s]);
    h.I(pen.taken[s]);
  }
  h.I(Sign(pen.coin_toss_winner));
  Rng copy = w.rng;
  h.I(static_cast<std::int64_t>(copy.Next()));
  return h.h;
}

}  // namespace imbbop

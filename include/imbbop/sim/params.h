// Simulator parameters, named as rcssserver names them, with the two profiles imbbop ships.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace imbbop {

// How movement noise is drawn.
enum class NoiseModel {
  kPolar,         // rcssserver >= 8: polar(U(0, rand*|v|), U(-pi, pi))
  kPerComponent,  // rcssserver 5/6 (1999): each component U(-rand*|v|, rand*|v|)
};

// What a parameter's value must satisfy.
enum class ParamCheck { kAny, kPositive, kNonNegative, kUnitInterval, kInteger, kBool };

// X(name, rcss19 default, check, unit and meaning) for every server:: parameter the simulator uses.
// The defaults are the values rcssserver 19 runs with once it has its server.conf: written with
// 6 digits and read back by its configuration parser (sim/server_real.h), which makes eight of
// them one bit off their decimal (0.30000000000000004 for 0.3; docs/rcssserver-rules.md §0.1).
#define IMBBOP_SERVER_PARAMS(X)                                                                  \
  X(ball_decay, 0.9400000000000001, kUnitInterval, "ball velocity kept per cycle")               \
  X(ball_speed_max, 3.0, kPositive, "m/cycle, ball speed cap (applied when accelerated)")        \
  X(ball_accel_max, 2.7, kPositive, "m/cycle^2, ball acceleration cap")                          \
  X(ball_rand, 0.05, kNonNegative, "ball movement noise rate")                                   \
  X(ball_size, 0.085, kPositive, "m, ball radius")                                               \
  X(ball_weight, 0.2, kPositive, "ball weight (wind)")                                           \
  X(player_decay, 0.4, kUnitInterval, "player velocity kept per cycle")                          \
  X(player_speed_max, 1.05, kPositive, "m/cycle, player speed cap")                              \
  X(player_accel_max, 1.0, kPositive, "m/cycle^2, player acceleration cap")                      \
  X(player_rand, 0.1, kNonNegative, "player movement and turn noise rate")                       \
  X(player_size, 0.30000000000000004, kPositive, "m, player radius")                             \
  X(player_weight, 60.0, kPositive, "player weight (wind)")                                      \
  X(dash_power_rate, 0.006, kPositive, "m/cycle^2 per unit of dash power")                       \
  X(maxpower, 100.0, kAny, "largest kick power")                                                 \
  X(minpower, -100.0, kAny, "smallest kick power")                                               \
  X(max_dash_power, 100.0, kAny, "largest dash power")                                           \
  X(min_dash_power, 0.0, kAny, "smallest dash power (negative: backward dashes allowed)")        \
  X(max_dash_angle, 180.0, kAny, "deg, largest dash direction")                                  \
  X(min_dash_angle, -180.0, kAny, "deg, smallest dash direction")                                \
  X(dash_angle_step, 1.0, kNonNegative, "deg, dash direction step (0: continuous)")              \
  X(side_dash_rate, 0.4, kNonNegative, "dash rate at 90 deg")                                    \
  X(back_dash_rate, 0.7000000000000001, kNonNegative, "dash rate at 180 deg")                    \
  X(kick_power_rate, 0.027, kPositive, "m/cycle^2 per unit of kick power")                       \
  X(kickable_margin, 0.7000000000000001, kPositive, "m, kickable distance beyond the two radii") \
  X(kick_rand, 0.1, kNonNegative, "kick noise rate")                                             \
  X(maxmoment, 180.0, kAny, "deg, largest turn moment")                                          \
  X(minmoment, -180.0, kAny, "deg, smallest turn moment")                                        \
  X(maxneckmoment, 180.0, kAny, "deg, largest neck turn")                                        \
  X(minneckmoment, -180.0, kAny, "deg, smallest neck turn")                                      \
  X(maxneckang, 90.0, kAny, "deg, largest neck angle relative to the body")                      \
  X(minneckang, -90.0, kAny, "deg, smallest neck angle relative to the body")                    \
  X(inertia_moment, 5.0, kNonNegative, "turn inertia: moment / (1 + inertia_moment*|v|)")        \
  X(catchable_area_l, 1.2, kPositive, "m, length of the goalie's catch rectangle")               \
  X(catchable_area_w, 1.0, kPositive, "m, width of the goalie's catch rectangle")                \
  X(catch_probability, 1.0, kUnitInterval, "probability that a catch in the area succeeds")      \
  X(catch_ban_cycle, 5.0, kInteger, "cycles, catches refused after a catch attempt")             \
  X(max_catch_angle, 90.0, kAny, "deg, largest catch direction")                                 \
  X(min_catch_angle, -90.0, kAny, "deg, smallest catch direction")                               \
  X(goalie_max_moves, 2.0, kInteger, "moves a goalie holding the ball may make")                 \
  X(goal_width, 14.02, kPositive, "m, distance between the posts")                               \
  X(stamina_max, 8000.0, kPositive, "largest stamina")                                           \
  X(stamina_inc_max, 45.0, kNonNegative, "stamina recovered per cycle at recovery 1")            \
  X(stamina_capacity, 130600.0, kAny, "stamina recoverable per half (negative: unlimited)")      \
  X(extra_stamina, 50.0, kNonNegative, "stamina a dash may use below zero")                      \
  X(effort_dec_thr, 0.30000000000000004, kUnitInterval,                                          \
    "effort falls below this share of stamina_max")                                              \
  X(effort_dec, 0.005, kNonNegative, "effort lost per cycle")                                    \
  X(effort_min, 0.6000000000000001, kUnitInterval, "smallest effort")                            \
  X(effort_inc_thr, 0.6000000000000001, kUnitInterval,                                           \
    "effort rises above this share of stamina_max")                                              \
  X(effort_inc, 0.01, kNonNegative, "effort gained per cycle")                                   \
  X(effort_init, 1.0, kUnitInterval, "effort at the start")                                      \
  X(recover_dec_thr, 0.30000000000000004, kUnitInterval,                                         \
    "recovery falls below this share of stamina_max")                                            \
  X(recover_dec, 0.002, kNonNegative, "recovery lost per cycle")                                 \
  X(recover_min, 0.5, kUnitInterval, "smallest recovery")                                        \
  X(recover_init, 1.0, kUnitInterval, "recovery at the start")                                   \
  X(slowness_on_top_for_left_team, 1.0, kPositive, "dash factor for the left team at y < 0")     \
  X(slowness_on_top_for_right_team, 1.0, kPositive, "dash factor for the right team at y < 0")   \
  X(wind_force, 0.0, kNonNegative, "wind strength")                                              \
  X(wind_dir, 0.0, kAny, "deg, wind direction")                                                  \
  X(wind_rand, 0.0, kNonNegative, "wind noise")                                                  \
  X(visible_angle, 90.0, kPositive, "deg, normal view cone width")                               \
  X(visible_distance, 3.0, kNonNegative, "m, radius of the all-round feel")                      \
  X(simulator_step, 100.0, kPositive, "ms per cycle")                                            \
  X(half_time, 300.0, kInteger, "s per half (half_time*10 cycles; <= 0: no halves)")             \
  X(extra_half_time, 100.0, kInteger, "s per extra half (extra_half_time*10 cycles)")            \
  X(nr_normal_halfs, 2.0, kInteger, "normal halves before time is up")                           \
  X(nr_extra_halfs, 2.0, kInteger, "extra halves played after a draw")                           \
  X(golden_goal, 0.0, kBool, "1: in extra time the first goal ends the game")                    \
  X(penalty_shoot_outs, 1.0, kBool, "1: a final draw goes to a penalty shoot-out")               \
  X(pen_before_setup_wait, 10.0, kInteger, "cycles of penalty_miss/score before a setup")        \
  X(pen_setup_wait, 70.0, kInteger, "cycles of penalty_setup before ready")                      \
  X(pen_ready_wait, 10.0, kInteger, "cycles of penalty_ready to kick in")                        \
  X(pen_taken_wait, 150.0, kInteger, "cycles of penalty_taken before a miss")                    \
  X(pen_nr_kicks, 5.0, kInteger, "penalties per team before sudden death")                       \
  X(pen_max_extra_kicks, 5.0, kInteger, "sudden-death penalties per team at most")               \
  X(pen_dist_x, 42.5, kNonNegative, "m, penalty spot to goal line")                              \
  X(pen_random_winner, 0.0, kBool, "1: a drawn shoot-out ends in a coin toss")                   \
  X(pen_max_goalie_dist_x, 14.0, kNonNegative, "m, goalie's room off its line")                  \
  X(pen_allow_mult_kicks, 1.0, kBool, "1: the taker may kick again (dribble)")                   \
  X(pen_coach_moves_players, 1.0, kBool, "1: the referee places misplaced players")              \
  X(illegal_defense_number, 0.0, kInteger, "defenders that count (0: rule off)")                 \
  X(illegal_defense_duration, 20.0, kInteger, "cycles in a row before it is called")             \
  X(illegal_defense_dist_x, 16.5, kNonNegative, "m, the area's depth from the goal line")        \
  X(illegal_defense_width, 40.32, kNonNegative, "m, the area's width")                           \
  X(keepaway, 0.0, kBool, "1: keepaway mode (not simulated: refused)")                           \
  X(drop_ball_time, 100.0, kInteger, "cycles a set play may wait, and a stuck ball may stay")    \
  X(proper_goal_kicks, 0.0, kBool, "1: a goal kick must leave the penalty area untouched")       \
  X(max_goal_kicks, 3.0, kInteger, "goal kicks retaken (proper_goal_kicks) before a free kick")  \
  X(stopped_ball_vel, 0.01, kNonNegative, "m/cycle, a ball slower than this has stopped")        \
  X(start_goal_l, 0.0, kInteger, "the left team's score at the start")                           \
  X(start_goal_r, 0.0, kInteger, "the right team's score at the start")                          \
  X(ball_stuck_area, 3.0, kNonNegative, "m, radius the ball must leave to count as moving")      \
  X(ckick_margin, 1.0, kNonNegative, "m, corner-kick spot inset from the corner")                \
  X(kick_off_wait, 100.0, kInteger, "cycles of before_kick_off before a game starts a half")     \
  X(free_kick_faults, 1.0, kBool, "1: a set-play taker's second touch is a fault")               \
  X(back_passes, 1.0, kBool, "1: the back-pass rule is on (the referee's catch check)")          \
  X(forbid_kick_off_offside, 1.0, kBool, "1: players are kept in their half at kick-off")        \
  X(use_offside, 1.0, kBool, "1: the offside rule and the kick-off placement are on")            \
  X(offside_active_area_size, 2.5, kNonNegative, "m, a missed kick this near calls offside")     \
  X(tackle_dist, 2.0, kNonNegative, "m, tackle reach ahead of the body")                         \
  X(tackle_back_dist, 0.0, kNonNegative, "m, tackle reach behind the body (0: none)")            \
  X(tackle_width, 1.25, kPositive, "m, tackle reach sideways")                                   \
  X(tackle_exponent, 6.0, kNonNegative, "exponent of the tackle failure probability")            \
  X(tackle_cycles, 10.0, kInteger, "cycles a tackler's body commands are refused")               \
  X(tackle_power_rate, 0.027, kNonNegative, "m/cycle^2 per unit of tackle power")                \
  X(max_tackle_power, 100.0, kAny, "tackle power straight ahead")                                \
  X(max_back_tackle_power, 0.0, kAny, "tackle power straight back")                              \
  X(tackle_rand_factor, 2.0, kNonNegative, "tackle noise per unit of kick_rand")                 \
  X(foul_detect_probability, 0.5, kUnitInterval, "probability that the referee sees a foul")     \
  X(foul_exponent, 10.0, kNonNegative, "the exponent instead for an intentional foul")           \
  X(foul_cycles, 5.0, kInteger, "cycles a fouled player's body commands are refused")            \
  X(red_card_probability, 0.0, kUnitInterval, "probability that a seen foul earns a red card")   \
  X(offside_kick_margin, 9.15, kNonNegative, "m, offside players kept behind the offside spot")

// A parameter of IMBBOP_SERVER_PARAMS that the simulator reads nowhere: any value has no effect.
struct UnsimulatedParam {
  std::string_view name;    // as in IMBBOP_SERVER_PARAMS
  std::string_view reason;  // why it has no effect, e.g. "wind is not simulated"
};

// Every parameter of IMBBOP_SERVER_PARAMS the simulator does not simulate (src/sim never reads
// it), with the reason; the command line warns when one is given a value other than the
// profile's. Keep in step with src/sim when a feature (wind, vision, penalties) arrives.
inline constexpr UnsimulatedParam kUnsimulatedParams[] = {
    {"ball_weight", "it only matters for wind, which is not simulated"},
    {"player_weight", "it only matters for wind, which is not simulated"},
    {"wind_force", "wind is not simulated"},
    {"wind_dir", "wind is not simulated"},
    {"wind_rand", "wind is not simulated"},
    {"visible_angle", "no vision yet; only the game logs' view width shows it"},
    {"visible_distance", "no vision yet"},
};

// The reason name (without prefix) is not simulated, or "" if it is (or is not a parameter).
std::string_view UnsimulatedReason(std::string_view name);

struct Params;

// One parameter's description, for printing, loading and validation.
struct ParamInfo {
  std::string_view name;   // rcssserver's name, without the "server::" prefix
  double Params::*member;  // where the value lives
  double rcss19_default;   // the rcssserver 19 default
  ParamCheck check;        // what the value must satisfy
  std::string_view doc;    // unit and meaning
};

// All physics and field parameters. Plain data: copy it, change it, pass it by const reference.
struct Params {
#define IMBBOP_DECLARE_PARAM(name, def, check, doc) double name = def;
  IMBBOP_SERVER_PARAMS(IMBBOP_DECLARE_PARAM)
#undef IMBBOP_DECLARE_PARAM

  NoiseModel noise_model = NoiseModel::kPolar;  // not a server option: how noise is drawn
  bool omni_dash = true;           // false (1999): dashes act along the body and ignore direction
  std::string profile = "rcss19";  // name of the profile this started from

  // server::/player:: keys rcssserver knows but the simulator does not use, kept as read.
  std::vector<std::pair<std::string, std::string>> other;

  // The defaults of rcssserver 19.
  static Params Rcss19();
  // rcssserver 5/6 as CMUnited-99 played on it (rcssserver.md's era1999 column).
  static Params Era1999();
  // The profile called name ("rcss19" or "era1999"); throws std::invalid_argument otherwise.
  static Params Profile(std::string_view name);
  // The names Profile accepts.
  static std::vector<std::string> ProfileNames();

  // Every parameter's description, in declaration order.
  static const std::vector<ParamInfo>& Table();
  // The description of name (without prefix), or nullptr.
  static const ParamInfo* Find(std::string_view name);

  // Throws std::invalid_argument naming the first value that breaks its check or a relation
  // between values (e.g. minpower > maxpower).
  void Validate() const;

  // --- pitch geometry (fixed in rcssserver, m) ---
  static constexpr double kPitchLength = 105.0;
  static constexpr double kPitchWidth = 68.0;
  static constexpr double kPitchMargin = 5.0;
  static constexpr double kGoalDepth = 2.44;
  static constexpr double kGoalPostRadius = 0.06;
  static constexpr double kPenaltyAreaLength = 16.5;
  static constexpr double kPenaltyAreaWidth = 40.32;
  static constexpr double kGoalAreaLength = 5.5;
  static constexpr double kGoalAreaWidth = 18.32;
  static constexpr double kCenterCircleRadius = 9.15;
  static constexpr double kKickOffClearDistance = 9.15;

  // Radius within which a player can kick the ball (m).
  double kickable_area() const {
    return player_size + ball_size + kickable_margin;
  }
  // Cycles of a normal half: half_time (s) scaled as ServerParam::getHalfTimeScaler does
  // (1000 / simulator_step, rounded).
  int half_time_cycles() const {
    return SecondsToCycles(half_time);
  }
  // Cycles of an extra half (extra_half_time, s).
  int extra_half_time_cycles() const {
    return SecondsToCycles(extra_half_time);
  }

 private:
  int SecondsToCycles(double seconds) const {
    return static_cast<int>(seconds * (1000.0 / simulator_step) + 0.5);
  }
};

// Two-sided description of a value that fails a check, e.g. "must be > 0".
std::string_view DescribeCheck(ParamCheck check);
// Whether value satisfies check.
bool SatisfiesCheck(ParamCheck check, double value);

}  // namespace imbbop

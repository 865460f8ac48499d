#include "imbbop/io/rcg.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "imbbop/sim/step.h"
#include "rcg_show.h"

namespace imbbop::io {
namespace {

// The header lines of a log written by rcssserver 19 (../shared/rcss/rcg/breakaway-sample.rcg),
// verbatim. server_param gives the keys in rcssserver's order and every value Params does not
// hold; player_type 0 gets Params' values; player_param and types 1..17 are written as they are.
constexpr std::string_view kServerParamTemplate =
    R"rcg((server_param (audio_cut_dist 50)(auto_mode 1)(back_dash_rate 0.7)(back_passes 1)(ball_accel_max 2.7)(ball_decay 0.94)(ball_rand 0.05)(ball_size 0.085)(ball_speed_max 3)(ball_stuck_area 3)(ball_weight 0.2)(catch_ban_cycle 5)(catch_probability 1)(catchable_area_l 1.2)(catchable_area_w 1)(ckick_margin 1)(clang_advice_win 1)(clang_define_win 1)(clang_del_win 1)(clang_info_win 1)(clang_mess_delay 50)(clang_mess_per_cycle 1)(clang_meta_win 1)(clang_rule_win 1)(clang_win_size 300)(coach 0)(coach_msg_file "")(coach_port 6001)(coach_w_referee 0)(connect_wait 60)(control_radius 2)(dash_angle_step 1)(dash_power_rate 0.006)(dist_noise_rate 0.0125)(drop_ball_time 100)(effort_dec 0.005)(effort_dec_thr 0.3)(effort_inc 0.01)(effort_inc_thr 0.6)(effort_init 1)(effort_min 0.6)(extra_half_time 100)(extra_stamina 50)(fixed_teamname_l "")(fixed_teamname_r "")(focus_dist_noise_rate 0.0125)(forbid_kick_off_offside 1)(foul_cycles 5)(foul_detect_probability 0.5)(foul_exponent 10)(free_kick_faults 1)(freeform_send_period 20)(freeform_wait_period 600)(fullstate_l 1)(fullstate_r 1)(game_log_compression 0)(game_log_dated 1)(game_log_dir "logs")(game_log_fixed 1)(game_log_fixed_name "rcssserver")(game_log_version 6)(game_logging 1)(game_over_wait 5)(goal_width 14.02)(goalie_max_moves 2)(golden_goal 0)(half_time 300)(hear_decay 1)(hear_inc 1)(hear_max 1)(illegal_defense_dist_x 16.5)(illegal_defense_duration 20)(illegal_defense_number 0)(illegal_defense_width 40.32)(inertia_moment 5)(keepaway 0)(keepaway_length 20)(keepaway_log_dated 1)(keepaway_log_dir "logs")(keepaway_log_fixed 0)(keepaway_log_fixed_name "rcssserver")(keepaway_logging 1)(keepaway_start -1)(keepaway_width 20)(kick_off_wait 10)(kick_power_rate 0.027)(kick_rand 0.1)(kick_rand_factor_l 1)(kick_rand_factor_r 1)(kickable_margin 0.7)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)(landmark_file "~/.rcssserver-landmark.xml")(log_date_format "%Y%m%d%H%M%S-")(log_times 0)(max_back_tackle_power 0)(max_catch_angle 90)(max_dash_angle 180)(max_dash_power 100)(max_goal_kicks 3)(max_monitors -1)(max_tackle_power 100)(maxmoment 180)(maxneckang 90)(maxneckmoment 180)(maxpower 100)(min_catch_angle -90)(min_dash_angle -180)(min_dash_power 0)(minmoment -180)(minneckang -90)(minneckmoment -180)(minpower -100)(nr_extra_halfs 0)(nr_normal_halfs 1)(offside_active_area_size 2.5)(offside_kick_margin 9.15)(olcoach_port 6002)(old_coach_hear 0)(pen_allow_mult_kicks 1)(pen_before_setup_wait 10)(pen_coach_moves_players 1)(pen_dist_x 42.5)(pen_max_extra_kicks 5)(pen_max_goalie_dist_x 14)(pen_nr_kicks 5)(pen_random_winner 0)(pen_ready_wait 10)(pen_setup_wait 70)(pen_taken_wait 150)(penalty_shoot_outs 0)(player_accel_max 1)(player_decay 0.4)(player_rand 0.1)(player_size 0.3)(player_speed_max 1.05)(player_speed_max_min 0.75)(player_weight 60)(point_to_ban 5)(point_to_duration 20)(port 6000)(prand_factor_l 1)(prand_factor_r 1)(profile 0)(proper_goal_kicks 0)(quantize_step 0.1)(quantize_step_l 0.01)(record_messages 0)(recover_dec 0.002)(recover_dec_thr 0.3)(recover_init 1)(recover_min 0.5)(recv_step 10)(red_card_probability 0)(say_coach_cnt_max 128)(say_coach_msg_size 128)(say_msg_size 10)(send_comms 0)(send_step 150)(send_vi_step 100)(sense_body_step 100)(side_dash_rate 0.4)(simulator_step 100)(slow_down_factor 1)(slowness_on_top_for_left_team 1)(slowness_on_top_for_right_team 1)(stamina_capacity 130600)(stamina_inc_max 45)(stamina_max 8000)(start_goal_l 0)(start_goal_r 0)(stopped_ball_vel 0.01)(synch_micro_sleep 1)(synch_mode 1)(synch_offset 60)(synch_see_offset 0)(tackle_back_dist 0)(tackle_cycles 10)(tackle_dist 2)(tackle_exponent 6)(tackle_power_rate 0.027)(tackle_rand_factor 2)(tackle_width 1.25)(team_actuator_noise 0)(team_l_start "")(team_r_start "")(text_log_compression 0)(text_log_dated 1)(text_log_dir "logs")(text_log_fixed 1)(text_log_fixed_name "rcssserver")(text_logging 1)(use_offside 1)(verbose 0)(visible_angle 90)(visible_distance 3)(wind_ang 0)(wind_dir 0)(wind_force 0)(wind_none 0)(wind_rand 0)(wind_random 0)))rcg";
constexpr std::string_view kPlayerParamLine =
    R"rcg((player_param (allow_mult_default_type 0)(catchable_area_l_stretch_max 1.3)(catchable_area_l_stretch_min 1)(dash_power_rate_delta_max 0)(dash_power_rate_delta_min 0)(effort_max_delta_factor -0.004)(effort_min_delta_factor -0.004)(extra_stamina_delta_max 50)(extra_stamina_delta_min 0)(foul_detect_probability_delta_factor 0)(inertia_moment_delta_factor 25)(kick_power_rate_delta_max 0)(kick_power_rate_delta_min 0)(kick_rand_delta_factor 1)(kickable_margin_delta_max 0.1)(kickable_margin_delta_min -0.1)(new_dash_power_rate_delta_max 0.0008)(new_dash_power_rate_delta_min -0.0012)(new_stamina_inc_max_delta_factor -6000)(player_decay_delta_max 0.1)(player_decay_delta_min -0.1)(player_size_delta_factor -100)(player_speed_max_delta_max 0)(player_speed_max_delta_min 0)(player_types 18)(pt_max 1)(random_seed 1797057996)(stamina_inc_max_delta_factor 0)(subs_max 3)))rcg";
constexpr std::array<std::string_view, 18> kPlayerTypeTemplates = {
    R"rcg((player_type (id 0)(player_speed_max 1.05)(stamina_inc_max 45)(player_decay 0.4)(inertia_moment 5)(dash_power_rate 0.006)(player_size 0.3)(kickable_margin 0.7)(kick_rand 0.1)(extra_stamina 50)(effort_max 1)(effort_min 0.6)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 42.4557)(player_decay 0.39835)(inertia_moment 4.95876)(dash_power_rate 0.00642405)(player_size 0.3)(kickable_margin 0.662399)(kick_rand 0.0623986)(extra_stamina 78.0321)(effort_max 0.887872)(effort_min 0.487872)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.17579)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 2)(player_speed_max 1.05)(stamina_inc_max 46.6331)(player_decay 0.361459)(inertia_moment 4.03649)(dash_power_rate 0.00572782)(player_size 0.3)(kickable_margin 0.702502)(kick_rand 0.102502)(extra_stamina 75.8952)(effort_max 0.896419)(effort_min 0.496419)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.1296)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 3)(player_speed_max 1.05)(stamina_inc_max 50.6889)(player_decay 0.423469)(inertia_moment 5.58672)(dash_power_rate 0.00505185)(player_size 0.3)(kickable_margin 0.718244)(kick_rand 0.118244)(extra_stamina 70.089)(effort_max 0.919644)(effort_min 0.519644)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.24133)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 4)(player_speed_max 1.05)(stamina_inc_max 41.8824)(player_decay 0.381796)(inertia_moment 4.5449)(dash_power_rate 0.00651961)(player_size 0.3)(kickable_margin 0.779383)(kick_rand 0.179383)(extra_stamina 82.4735)(effort_max 0.870106)(effort_min 0.470106)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.11654)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 5)(player_speed_max 1.05)(stamina_inc_max 43.9979)(player_decay 0.310096)(inertia_moment 2.75239)(dash_power_rate 0.00616702)(player_size 0.3)(kickable_margin 0.752429)(kick_rand 0.152429)(extra_stamina 52.9083)(effort_max 0.988367)(effort_min 0.588367)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.11005)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 6)(player_speed_max 1.05)(stamina_inc_max 49.5207)(player_decay 0.353539)(inertia_moment 3.83847)(dash_power_rate 0.00524655)(player_size 0.3)(kickable_margin 0.637775)(kick_rand 0.0377754)(extra_stamina 53.8373)(effort_max 0.984651)(effort_min 0.584651)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.09359)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 7)(player_speed_max 1.05)(stamina_inc_max 50.1679)(player_decay 0.450145)(inertia_moment 6.25362)(dash_power_rate 0.00513868)(player_size 0.3)(kickable_margin 0.621795)(kick_rand 0.0217945)(extra_stamina 89.914)(effort_max 0.840344)(effort_min 0.440344)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.17153)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 8)(player_speed_max 1.05)(stamina_inc_max 46.0491)(player_decay 0.311461)(inertia_moment 2.78652)(dash_power_rate 0.00582515)(player_size 0.3)(kickable_margin 0.606773)(kick_rand 0.00677302)(extra_stamina 77.5084)(effort_max 0.889966)(effort_min 0.489966)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.05354)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 9)(player_speed_max 1.05)(stamina_inc_max 46.2119)(player_decay 0.482287)(inertia_moment 7.05717)(dash_power_rate 0.00579801)(player_size 0.3)(kickable_margin 0.781119)(kick_rand 0.181119)(extra_stamina 68.7662)(effort_max 0.924935)(effort_min 0.524935)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.00036)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 10)(player_speed_max 1.05)(stamina_inc_max 49.166)(player_decay 0.457851)(inertia_moment 6.44627)(dash_power_rate 0.00530567)(player_size 0.3)(kickable_margin 0.634756)(kick_rand 0.0347564)(extra_stamina 74.2324)(effort_max 0.90307)(effort_min 0.50307)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.11398)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 11)(player_speed_max 1.05)(stamina_inc_max 41.0401)(player_decay 0.418888)(inertia_moment 5.47219)(dash_power_rate 0.00665998)(player_size 0.3)(kickable_margin 0.66515)(kick_rand 0.06515)(extra_stamina 94.4669)(effort_max 0.822132)(effort_min 0.422132)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.09081)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 12)(player_speed_max 1.05)(stamina_inc_max 46.1171)(player_decay 0.484567)(inertia_moment 7.11416)(dash_power_rate 0.00581381)(player_size 0.3)(kickable_margin 0.784106)(kick_rand 0.184106)(extra_stamina 75.9399)(effort_max 0.89624)(effort_min 0.49624)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.21958)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 13)(player_speed_max 1.05)(stamina_inc_max 45.707)(player_decay 0.402481)(inertia_moment 5.06202)(dash_power_rate 0.00588217)(player_size 0.3)(kickable_margin 0.735861)(kick_rand 0.135861)(extra_stamina 52.9235)(effort_max 0.988306)(effort_min 0.588306)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.28383)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 14)(player_speed_max 1.05)(stamina_inc_max 45.4099)(player_decay 0.352097)(inertia_moment 3.80241)(dash_power_rate 0.00593169)(player_size 0.3)(kickable_margin 0.622696)(kick_rand 0.0226957)(extra_stamina 87.6174)(effort_max 0.84953)(effort_min 0.44953)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.15887)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 15)(player_speed_max 1.05)(stamina_inc_max 41.5238)(player_decay 0.382059)(inertia_moment 4.55149)(dash_power_rate 0.00657937)(player_size 0.3)(kickable_margin 0.769609)(kick_rand 0.169609)(extra_stamina 58.5433)(effort_max 0.965827)(effort_min 0.565827)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.23876)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 16)(player_speed_max 1.05)(stamina_inc_max 41.9726)(player_decay 0.341284)(inertia_moment 3.5321)(dash_power_rate 0.00650456)(player_size 0.3)(kickable_margin 0.71886)(kick_rand 0.11886)(extra_stamina 58.163)(effort_max 0.967348)(effort_min 0.567348)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.00498)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
    R"rcg((player_type (id 17)(player_speed_max 1.05)(stamina_inc_max 43.3491)(player_decay 0.33362)(inertia_moment 3.34051)(dash_power_rate 0.00627516)(player_size 0.3)(kickable_margin 0.622906)(kick_rand 0.0229058)(extra_stamina 75.4112)(effort_max 0.898355)(effort_min 0.498355)(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.24561)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)))rcg",
};

// Buffered bytes that trigger a write to the file (a show line is ~2.6 kB).
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

struct Group {
  std::string_view key, value;
};

// The (key value) groups of a "(head (k v)(k v)...)" line, and its head.
std::vector<Group> ParseGroups(std::string_view line, std::string_view& head) {
  const auto bad = [&] {
    return std::logic_error("rcg: malformed header template: " + std::string(line.substr(0, 40)));
  };
  if (line.size() < 2 || line.front() != '(' || line.back() != ')') throw bad();
  std::string_view rest = line.substr(1, line.size() - 2);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos) throw bad();
  head = rest.substr(0, space);
  rest.remove_prefix(space + 1);
  std::vector<Group> groups;
  while (!rest.empty()) {
    if (rest.front() != '(') throw bad();
    const std::size_t sep = rest.find(' ');
    if (sep == std::string_view::npos) throw bad();
    std::size_t close = std::string_view::npos;
    if (sep + 1 < rest.size() && rest[sep + 1] == '"') {
      const std::size_t quote = rest.find('"', sep + 2);
      if (quote == std::string_view::npos) throw bad();
      close = quote + 1;
    } else {
      close = rest.find(')', sep);
    }
    if (close >= rest.size() || rest[close] != ')') throw bad();
    groups.push_back({rest.substr(1, sep - 1), rest.substr(sep + 1, close - sep - 1)});
    rest.remove_prefix(close + 1);
  }
  return groups;
}

// A number as rcssserver's log writes a parameter: std::ostream's 6 significant digits (its
// player_size 0.30000000000000004 is "0.3").
std::string FormatNumber(double v) {
  return fmt::format("{:.6g}", v + 0.0);
}

std::string FormatParam(const ParamInfo& info, double v) {
  switch (info.check) {
    case ParamCheck::kBool:
      return v != 0.0 ? "1" : "0";
    case ParamCheck::kInteger:
      return fmt::format("{:.0f}", v + 0.0);
    default:
      return FormatNumber(v);
  }
}

// A value kept raw from a server.conf (Params::other) in the log's syntax, or "" if it does not
// fit the template's kind (a "quoted" string or a number).
std::string FromRaw(std::string_view raw, bool is_string) {
  if (is_string) {
    if (raw.size() >= 2 && (raw.front() == '\'' || raw.front() == '"') &&
        raw.back() == raw.front()) {
      raw = raw.substr(1, raw.size() - 2);
    }
    if (raw.find_first_of("\"\n\r") != std::string_view::npos) return {};
    return fmt::format("\"{}\"", raw);
  }
  if (raw == "true" || raw == "on") return "1";
  if (raw == "false" || raw == "off") return "0";
  if (!raw.empty() && raw.front() == '+') raw.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(raw.data(), raw.data() + raw.size(), v);
  if (raw.empty() || ec != std::errc() || end != raw.data() + raw.size() || !std::isfinite(v)) {
    return {};
  }
  return FormatNumber(v);
}

void AppendLine(std::string& out, std::string_view head, const std::vector<Group>& groups,
                const std::vector<std::string>& values) {
  out += '(';
  out += head;
  out += ' ';
  for (std::size_t i = 0; i < groups.size(); ++i) {
    out += '(';
    out += groups[i].key;
    out += ' ';
    out += values[i];
    out += ')';
  }
  out += ")\n";
}

using detail::Round;

bool ValidTeamName(const std::string& name) {
  return name.find_first_of(" \t\n\r\v\f()\"") == std::string::npos;
}

}  // namespace

RcgWriter::RcgWriter(const std::string& path, const Params& params, std::string team_left,
                     std::string team_right)
    : path_(path),
      team_left_(team_left.empty() ? "null" : std::move(team_left)),
      team_right_(team_right.empty() ? "null" : std::move(team_right)),
      stamina_max_(params.stamina_max),
      effort_init_(params.effort_init),
      recover_init_(params.recover_init),
      capacity_(params.stamina_capacity),
      view_width_(params.visible_angle) {
  if (path.empty()) throw std::runtime_error("cannot write a game log to an empty path");
  for (const std::string* name : {&team_left_, &team_right_}) {
    if (!ValidTeamName(*name)) {
      throw std::invalid_argument(fmt::format(
          "game log {}: team name '{}' has whitespace, parentheses or quotes", path, *name));
    }
  }
  buf_.reserve(kFlushBytes + (std::size_t{64} << 10));
  AppendHeader(params);
  const std::string tmp = path + ".tmp";
  file_ = std::fopen(tmp.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(
        fmt::format("cannot write game log {}: {}: {}", path, tmp, std::strerror(errno)));
  }
  tmp_path_ = tmp;
}

RcgWriter::RcgWriter(RcgWriter&& other) noexcept
    : path_(std::move(other.path_)),
      tmp_path_(std::exchange(other.tmp_path_, std::string())),
      file_(std::exchange(other.file_, nullptr)),
      committed_(other.committed_),
      buf_(std::move(other.buf_)),
      team_left_(std::move(other.team_left_)),
      team_right_(std::move(other.team_right_)),
      stamina_max_(other.stamina_max_),
      effort_init_(other.effort_init_),
      recover_init_(other.recover_init_),
      capacity_(other.capacity_),
      view_width_(other.view_width_),
      wrote_(other.wrote_),
      last_mode_(other.last_mode_),
      last_score_(other.last_score_),
      last_catches_(other.last_catches_) {}

RcgWriter& RcgWriter::operator=(RcgWriter&& other) noexcept {
  if (this != &other) {
    Discard();
    path_ = std::move(other.path_);
    tmp_path_ = std::exchange(other.tmp_path_, std::string());
    file_ = std::exchange(other.file_, nullptr);
    committed_ = other.committed_;
    buf_ = std::move(other.buf_);
    team_left_ = std::move(other.team_left_);
    team_right_ = std::move(other.team_right_);
    stamina_max_ = other.stamina_max_;
    effort_init_ = other.effort_init_;
    recover_init_ = other.recover_init_;
    capacity_ = other.capacity_;
    view_width_ = other.view_width_;
    wrote_ = other.wrote_;
    last_mode_ = other.last_mode_;
    last_score_ = other.last_score_;
    last_catches_ = other.last_catches_;
  }
  return *this;
}

RcgWriter::~RcgWriter() {
  Discard();
}

void RcgWriter::Discard() noexcept {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  if (!committed_ && !tmp_path_.empty()) std::remove(tmp_path_.c_str());
  tmp_path_.clear();
}

void RcgWriter::AppendHeader(const Params& params) {
  buf_ += "ULG6\n";

  std::string_view head;
  const std::vector<Group> server = ParseGroups(kServerParamTemplate, head);
  std::vector<std::string> values;
  values.reserve(server.size());
  for (const Group& g : server) {
    std::string value;
    if (const ParamInfo* info = Params::Find(g.key)) {
      value = FormatParam(*info, params.*(info->member));
    } else {
      const std::string key = fmt::format("server::{}", g.key);
      for (const auto& [k, raw] : params.other) {
        if (k == key) value = FromRaw(raw, !g.value.empty() && g.value.front() == '"');
      }
    }
    values.push_back(value.empty() ? std::string(g.value) : std::move(value));
  }
  AppendLine(buf_, head, server, values);

  buf_ += kPlayerParamLine;
  buf_ += '\n';

  // type 0 is the default player: Params' values (effort_max is the server's effort_init)
  struct TypeField {
    std::string_view name;
    double Params::*member;
  };
  static constexpr TypeField kType0[] = {
      {"player_speed_max", &Params::player_speed_max},
      {"stamina_inc_max", &Params::stamina_inc_max},
      {"player_decay", &Params::player_decay},
      {"inertia_moment", &Params::inertia_moment},
      {"dash_power_rate", &Params::dash_power_rate},
      {"player_size", &Params::player_size},
      {"kickable_margin", &Params::kickable_margin},
      {"kick_rand", &Params::kick_rand},
      {"extra_stamina", &Params::extra_stamina},
      {"effort_max", &Params::effort_init},
      {"effort_min", &Params::effort_min},
      {"kick_power_rate", &Params::kick_power_rate},
  };
  const std::vector<Group> type0 = ParseGroups(kPlayerTypeTemplates[0], head);
  values.clear();
  for (const Group& g : type0) {
    std::string value(g.value);
    for (const TypeField& f : kType0) {
      if (g.key == f.name) value = FormatNumber(params.*(f.member));
    }
    if (g.key == "catchable_area_l_stretch") value = "1";
    values.push_back(std::move(value));
  }
  AppendLine(buf_, head, type0, values);
  for (std::size_t i = 1; i < kPlayerTypeTemplates.size(); ++i) {
    buf_ += kPlayerTypeTemplates[i];
    buf_ += '\n';
  }
}

void RcgWriter::Write(const World& w) {
  if (file_ == nullptr) {
    throw std::logic_error(
        fmt::format("game log {}: Write after {}", path_, committed_ ? "Close" : "a failure"));
  }
  auto out = std::back_inserter(buf_);
  if (!wrote_ || w.play_mode != last_mode_) {
    const std::string_view name = PlayModeName(w.play_mode);
    if (!name.empty()) fmt::format_to(out, "(playmode {} {})\n", w.time, name);
    last_mode_ = w.play_mode;
  }
  if (!wrote_ || w.score != last_score_) {
    fmt::format_to(out, "(team {} {} {} {} {})\n", w.time, team_left_, team_right_, w.score[0],
                   w.score[1]);
    last_score_ = w.score;
  }

  const Ball& b = w.ball;
  fmt::format_to(out, "(show {} ((b) {} {} {} {})", w.time, Round(b.pos.x, 1e4),
                 Round(b.pos.y, 1e4), Round(b.vel.x, 1e4), Round(b.vel.y, 1e4));
  const std::array<std::uint32_t, kMaxPlayers> states =
      detail::ShowStates(w, !wrote_, last_catches_);
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    const Player& p = w.players[slot];
    const bool left = slot < kTeamSize;
    const int unum = slot % kTeamSize + 1;
    const CommandCounts& c = p.counts;
    fmt::format_to(out, " (({} {}) 0 ", left ? 'l' : 'r', unum);
    if (p.enabled) {
      fmt::format_to(out,
                     "{:#x} {} {} {} {} {} {} (v {} {}) (fp 0 0) (s {:.6g} {:.6g} {:.6g} {:.6g})",
                     states[slot], Round(p.pos.x, 1e4), Round(p.pos.y, 1e4), Round(p.vel.x, 1e4),
                     Round(p.vel.y, 1e4), Round(p.body, 1e3), Round(p.neck, 1e3),
                     p.view_high ? 'h' : 'l', VisibleAngle(view_width_, p), p.stamina + 0.0,
                     p.effort + 0.0, p.recovery + 0.0, p.capacity + 0.0);
    } else {
      const Vec2 park = detail::ParkingSpot(slot);
      fmt::format_to(out, "0 {} {} 0 0 0 0 (v h {}) (fp 0 0) (s {:.6g} {:.6g} {:.6g} {:.6g})",
                     park.x, park.y, view_width_, stamina_max_ + 0.0, effort_init_ + 0.0,
                     recover_init_ + 0.0, capacity_ + 0.0);
    }
    // rcssserver's order: kick dash turn catch move turn_neck change_view say tackle pointto
    // attentionto change_focus
    fmt::format_to(out, " (c {} {} {} {} {} {} {} 0 {} 0 0 0))", c.kick, c.dash, c.turn, c.catch_,
                   c.move, c.turn_neck, c.change_view, c.tackle);
  }
  buf_ += ")\n";
  wrote_ = true;
  if (buf_.size() >= kFlushBytes) Flush();
}

void RcgWriter::Flush() {
  if (buf_.empty()) return;
  errno = 0;
  const std::size_t n = std::fwrite(buf_.data(), 1, buf_.size(), file_);
  if (n != buf_.size()) {
    const int err = errno;
    Fail();
    throw std::runtime_error(fmt::format("cannot write game log {}: {}", path_,
                                         err != 0 ? std::strerror(err) : "write error"));
  }
  buf_.clear();
}

void RcgWriter::Fail() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

void RcgWriter::Close() {
  if (committed_) return;
  if (file_ == nullptr) {
    throw std::logic_error(fmt::format("game log {}: Close after a failure", path_));
  }
  Flush();
  errno = 0;
  const bool flushed = std::fflush(file_) == 0;
  int err = errno;
  const bool closed = std::fclose(file_) == 0;
  if (err == 0) err = errno;
  file_ = nullptr;
  if (!flushed || !closed) {
    throw std::runtime_error(fmt::format("cannot write game log {}: {}", path_,
                                         err != 0 ? std::strerror(err) : "write error"));
  }
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(fmt::format("cannot write game log {}: cannot rename {}: {}", path_,
                                         tmp_path_, std::strerror(errno)));
  }
  committed_ = true;
}

namespace detail {

std::array<std::uint32_t, kMaxPlayers> ShowStates(const World& w, bool first,
                                                  std::array<int, kMaxPlayers>& last_catches) {
  std::array<std::uint32_t, kMaxPlayers> states{};
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    const Player& p = w.players[slot];
    const bool caught = !first && p.counts.catch_ > last_catches[slot];
    last_catches[slot] = p.counts.catch_;
    if (!p.enabled) continue;
    std::uint32_t state = 0x1;
    if (p.goalie) state |= 0x8;
    if (p.kicked) state |= 0x2;
    if (caught) state |= 0x10;
    states[slot] = state;
  }
  return states;
}

Vec2 ParkingSpot(int slot) {
  const bool left = slot < kTeamSize;
  const int unum = slot % kTeamSize + 1;
  return {-3.0 * unum * (left ? 1.0 : -1.0) + 0.0, -Params::kPitchWidth / 2.0 - 3.0};
}

}  // namespace detail

}  // namespace imbbop::io

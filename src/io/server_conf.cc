#include "imbbop/io/server_conf.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace imbbop::io {
namespace {

// server:: names that rcssserver 19 writes to server.conf but the simulator does not use
// (every name in its server.conf that is not in Params::Table()).
constexpr std::array<std::string_view, 133> kOtherServerNames = {
    "audio_cut_dist",
    "auto_mode",
    "clang_advice_win",
    "clang_define_win",
    "clang_del_win",
    "clang_info_win",
    "clang_mess_delay",
    "clang_mess_per_cycle",
    "clang_meta_win",
    "clang_rule_win",
    "clang_win_size",
    "coach",
    "coach_msg_file",
    "coach_port",
    "coach_w_referee",
    "connect_wait",
    "control_radius",
    "dist_noise_rate",
    "extra_half_time",
    "fixed_teamname_l",
    "fixed_teamname_r",
    "focus_dist_noise_rate",
    "foul_cycles",
    "foul_detect_probability",
    "foul_exponent",
    "freeform_send_period",
    "freeform_wait_period",
    "fullstate_l",
    "fullstate_r",
    "game_log_compression",
    "game_log_dated",
    "game_log_dir",
    "game_log_fixed",
    "game_log_fixed_name",
    "game_log_version",
    "game_logging",
    "game_over_wait",
    "golden_goal",
    "hear_decay",
    "hear_inc",
    "hear_max",
    "illegal_defense_dist_x",
    "illegal_defense_duration",
    "illegal_defense_number",
    "illegal_defense_width",
    "keepaway",
    "keepaway_length",
    "keepaway_log_dated",
    "keepaway_log_dir",
    "keepaway_log_fixed",
    "keepaway_log_fixed_name",
    "keepaway_logging",
    "keepaway_start",
    "keepaway_width",
    "kick_rand_factor_l",
    "kick_rand_factor_r",
    "land_dist_noise_rate",
    "land_focus_dist_noise_rate",
    "landmark_file",
    "log_date_format",
    "log_times",
    "max_back_tackle_power",
    "max_goal_kicks",
    "max_monitors",
    "max_tackle_power",
    "nr_extra_halfs",
    "nr_normal_halfs",
    "offside_active_area_size",
    "offside_kick_margin",
    "olcoach_port",
    "old_coach_hear",
    "pen_allow_mult_kicks",
    "pen_before_setup_wait",
    "pen_coach_moves_players",
    "pen_dist_x",
    "pen_max_extra_kicks",
    "pen_max_goalie_dist_x",
    "pen_nr_kicks",
    "pen_random_winner",
    "pen_ready_wait",
    "pen_setup_wait",
    "pen_taken_wait",
    "penalty_shoot_outs",
    "player_speed_max_min",
    "point_to_ban",
    "point_to_duration",
    "port",
    "prand_factor_l",
    "prand_factor_r",
    "profile",
    "proper_goal_kicks",
    "quantize_step",
    "quantize_step_l",
    "record_messages",
    "recv_step",
    "red_card_probability",
    "say_coach_cnt_max",
    "say_coach_msg_size",
    "say_msg_size",
    "send_comms",
    "send_step",
    "send_vi_step",
    "sense_body_step",
    "slow_down_factor",
    "start_goal_l",
    "start_goal_r",
    "stopped_ball_vel",
    "synch_micro_sleep",
    "synch_mode",
    "synch_offset",
    "synch_see_offset",
    "tackle_back_dist",
    "tackle_cycles",
    "tackle_dist",
    "tackle_exponent",
    "tackle_power_rate",
    "tackle_rand_factor",
    "tackle_width",
    "team_actuator_noise",
    "team_l_start",
    "team_r_start",
    "text_log_compression",
    "text_log_dated",
    "text_log_dir",
    "text_log_fixed",
    "text_log_fixed_name",
    "text_logging",
    "use_offside",
    "verbose",
    "version",
    "wind_ang",
    "wind_none",
    "wind_random",
};

// player:: names that rcssserver 19 writes to player.conf (the simulator uses none of them).
constexpr std::array<std::string_view, 30> kOtherPlayerNames = {
    "allow_mult_default_type",
    "catchable_area_l_stretch_max",
    "catchable_area_l_stretch_min",
    "dash_power_rate_delta_max",
    "dash_power_rate_delta_min",
    "effort_max_delta_factor",
    "effort_min_delta_factor",
    "extra_stamina_delta_max",
    "extra_stamina_delta_min",
    "foul_detect_probability_delta_factor",
    "inertia_moment_delta_factor",
    "kick_power_rate_delta_max",
    "kick_power_rate_delta_min",
    "kick_rand_delta_factor",
    "kickable_margin_delta_max",
    "kickable_margin_delta_min",
    "new_dash_power_rate_delta_max",
    "new_dash_power_rate_delta_min",
    "new_stamina_inc_max_delta_factor",
    "player_decay_delta_max",
    "player_decay_delta_min",
    "player_size_delta_factor",
    "player_speed_max_delta_max",
    "player_speed_max_delta_min",
    "player_types",
    "pt_max",
    "random_seed",
    "stamina_inc_max_delta_factor",
    "subs_max",
    "version",
};

constexpr std::string_view kServer = "server";
constexpr std::string_view kPlayer = "player";

bool Contains(const auto& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The length of the identifier at the start of s (0 if none).
std::size_t NameLength(std::string_view s) {
  std::size_t n = 0;
  while (n < s.size() && IsNameChar(s[n])) ++n;
  return n;
}

// A `prefix::name` key split in two; false if key is not of that form.
bool SplitKey(std::string_view key, std::string_view& prefix, std::string_view& name) {
  const std::size_t p = NameLength(key);
  if (p == 0 || key.substr(p, 2) != "::") return false;
  const std::size_t n = NameLength(key.substr(p + 2));
  if (n == 0 || p + 2 + n != key.size()) return false;
  prefix = key.substr(0, p);
  name = key.substr(p + 2);
  return true;
}

// The whole of text as a number (an optional leading '+' allowed), or false.
bool ParseNumber(std::string_view text, double& out) {
  const bool plus = !text.empty() && text.front() == '+';
  if (plus) text.remove_prefix(1);
  if (text.empty() || (plus && text.front() == '-')) return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  out = v;
  return true;
}

// Applies one key and its (trimmed, raw) value; where ("FILE:LINE" or a source) starts messages.
void ApplyKeyValue(std::string_view key, std::string_view value, std::string_view where,
                   Params& params, std::vector<std::string>& warnings) {
  std::string_view prefix, name;
  if (!SplitKey(key, prefix, name)) {
    throw ConfError(
        fmt::format("{}: '{}': not a key of the form server::NAME or player::NAME", where, key));
  }
  if (value.empty()) throw ConfError(fmt::format("{}: {}: missing value", where, key));

  // a parameter the simulator uses: a number that passes its check
  const ParamInfo* info = prefix == kServer ? Params::Find(name) : nullptr;
  if (info != nullptr) {
    const bool flag_like = info->check == ParamCheck::kBool || info->check == ParamCheck::kInteger;
    double v = 0.0;
    if (flag_like && value == "true") {
      v = 1.0;
    } else if (flag_like && value == "false") {
      v = 0.0;
    } else if (!ParseNumber(value, v)) {
      throw ConfError(fmt::format("{}: {}: '{}' is not a number{}", where, key, value,
                                  info->check == ParamCheck::kBool ? " or true/false" : ""));
    }
    if (!std::isfinite(v)) {
      throw ConfError(fmt::format("{}: {} = {}: must be finite", where, key, value));
    }
    if (!SatisfiesCheck(info->check, v)) {
      throw ConfError(
          fmt::format("{}: {} = {}: {}", where, key, value, DescribeCheck(info->check)));
    }
    params.*(info->member) = v;
    return;
  }

  // a key rcssserver knows but the simulator does not use: kept as written
  const bool known = (prefix == kServer && Contains(kOtherServerNames, name)) ||
                     (prefix == kPlayer && Contains(kOtherPlayerNames, name));
  if (known) {
    for (auto& [k, v] : params.other) {
      if (k == key) {
        v = std::string(value);
        return;
      }
    }
    params.other.emplace_back(std::string(key), std::string(value));
    return;
  }

  warnings.push_back(fmt::format("{}: unknown key '{}' (ignored)", where, key));
}

// line with its comments removed (a block comment becomes one space). in_block carries an open
// /* comment from line to line. Quoted strings are kept whole, comment markers included.
std::string StripComments(std::string_view line, bool& in_block) {
  std::string out;
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    const char next = i + 1 < line.size() ? line[i + 1] : '\0';
    if (in_block) {
      if (c == '*' && next == '/') {
        in_block = false;
        out += ' ';
        ++i;
      }
      continue;
    }
    if (quote != 0) {
      out += c;
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
      out += c;
    } else if (c == '#' || (c == '/' && next == '/')) {
      break;
    } else if (c == '/' && next == '*') {
      in_block = true;
      ++i;
    } else {
      out += c;
    }
  }
  return out;
}

// Parses one comment-free, trimmed, non-empty `prefix::name = value` line.
void ApplyLine(std::string_view content, std::string_view where, Params& params,
               std::vector<std::string>& warnings) {
  const std::size_t p = NameLength(content);
  std::size_t n = 0;
  if (p > 0 && content.substr(p, 2) == "::") n = NameLength(content.substr(p + 2));
  if (n == 0) {
    throw ConfError(
        fmt::format("{}: '{}': not a line of the form server::NAME = VALUE", where, content));
  }
  const std::string_view key = content.substr(0, p + 2 + n);
  std::string_view rest = Trim(content.substr(key.size()));
  if (rest.empty() || rest.front() != '=') {
    throw ConfError(fmt::format("{}: {}: expected '{} = VALUE'", where, key, key));
  }
  const std::string_view value = Trim(rest.substr(1));
  if (!value.empty() && (value.front() == '\'' || value.front() == '"')) {
    const std::size_t close = value.find(value.front(), 1);
    if (close == std::string_view::npos) {
      throw ConfError(fmt::format("{}: {}: unterminated string {}", where, key, value));
    }
    if (close + 1 != value.size()) {
      throw ConfError(fmt::format("{}: {}: unexpected '{}' after the value", where, key,
                                  Trim(value.substr(close + 1))));
    }
  } else {
    const std::size_t space = value.find_first_of(" \t");
    if (space != std::string_view::npos) {
      throw ConfError(fmt::format("{}: {}: unexpected '{}' after the value", where, key,
                                  Trim(value.substr(space))));
    }
  }
  ApplyKeyValue(key, value, where, params, warnings);
}

// A value as FormatServerConf writes it.
std::string FormatValue(const ParamInfo& info, double v) {
  switch (info.check) {
    case ParamCheck::kBool:
      return v != 0.0 ? "true" : "false";
    case ParamCheck::kInteger:
      return fmt::format("{:.0f}", v);
    default:
      return fmt::format("{}", v);
  }
}

// A kept raw value, quoted if it would not read back as one token.
std::string FormatRaw(const std::string& raw) {
  const bool quoted =
      raw.size() >= 2 && (raw.front() == '\'' || raw.front() == '"') && raw.back() == raw.front();
  if (quoted) return raw;
  const bool plain = !raw.empty() && raw.find_first_of(" \t'\"#") == std::string::npos &&
                     raw.find("//") == std::string::npos && raw.find("/*") == std::string::npos;
  if (plain) return raw;
  return "'" + raw + "'";
}

}  // namespace

void ApplyConfText(std::string_view text, std::string_view source, Params& params,
                   std::vector<std::string>& warnings) {
  // work on copies so that a bad file changes nothing
  Params result = params;
  std::vector<std::string> found;
  bool in_block = false;
  std::size_t block_line = 0;
  std::size_t line_no = 0;
  while (!text.empty() || line_no == 0) {
    ++line_no;
    const std::size_t eol = text.find('\n');
    const std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    const bool was_in_block = in_block;
    const std::string content = StripComments(line, in_block);
    if (in_block && !was_in_block) block_line = line_no;
    const std::string_view trimmed = Trim(content);
    if (trimmed.empty()) continue;
    ApplyLine(trimmed, fmt::format("{}:{}", source, line_no), result, found);
  }
  if (in_block) {
    throw ConfError(fmt::format("{}:{}: unterminated /* comment", source, block_line));
  }
  try {
    result.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfError(fmt::format("{}: {}", source, e.what()));
  }
  params = std::move(result);
  warnings.insert(warnings.end(), std::make_move_iterator(found.begin()),
                  std::make_move_iterator(found.end()));
}

void ApplyConfFile(const std::string& path, Params& params, std::vector<std::string>& warnings) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfError(fmt::format("cannot read {}: is a directory", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw ConfError(fmt::format("cannot read {}: read error", path));
  ApplyConfText(contents.str(), path, params, warnings);
}

void ApplyOption(std::string_view key, std::string_view value, std::string_view source,
                 Params& params, std::vector<std::string>& warnings) {
  ApplyKeyValue(Trim(key), Trim(value), source, params, warnings);
}

std::string FormatServerConf(const Params& params) {
  std::string out =
      fmt::format("/* server Configuration file (imbbop profile {}) */\n\n", params.profile);
  out += fmt::format(
      "# imbbop: noise_model = {}, omni_dash = {} (set by the profile, not server options)\n\n",
      params.noise_model == NoiseModel::kPolar ? "polar" : "per_component", params.omni_dash);
  for (const ParamInfo& info : Params::Table()) {
    out += fmt::format("# server::{}  ({})\nserver::{} = {}\n\n", info.name, info.doc, info.name,
                       FormatValue(info, params.*(info.member)));
  }
  for (const auto& [key, value] : params.other) {
    out += fmt::format("# {}  (not used by the simulator; kept as read)\n{} = {}\n\n", key, key,
                       FormatRaw(value));
  }
  return out;
}

}  // namespace imbbop::io

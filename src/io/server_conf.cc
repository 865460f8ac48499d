#include "imbbop/io/server_conf.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "imbbop/io/escape.h"
#include "imbbop/io/input_file.h"
#include "imbbop/io/limits.h"
#include "imbbop/sim/server_real.h"

namespace imbbop::io {
namespace {

// A key rcssserver 19 knows that the simulator does not use, with the value rcssserver 19
// writes for it by default (tests/data/conf/server.conf and player.conf, as written).
struct KnownKey {
  std::string_view name;    // without the "server::" or "player::" prefix
  std::string_view rcss19;  // rcssserver 19's default, as its .conf files write it
};

// server:: names that rcssserver 19 writes to server.conf but the simulator does not use
// (every name in its server.conf that is not in Params::Table()), with their defaults.
constexpr std::array<KnownKey, 117> kOtherServerNames = {{
    {"audio_cut_dist", "50"},
    {"auto_mode", "false"},
    {"clang_advice_win", "1"},
    {"clang_define_win", "1"},
    {"clang_del_win", "1"},
    {"clang_info_win", "1"},
    {"clang_mess_delay", "50"},
    {"clang_mess_per_cycle", "1"},
    {"clang_meta_win", "1"},
    {"clang_rule_win", "1"},
    {"clang_win_size", "300"},
    {"coach", "false"},
    {"coach_msg_file", "''"},
    {"coach_port", "6001"},
    {"coach_w_referee", "false"},
    {"connect_wait", "300"},
    {"control_radius", "2"},
    {"dist_noise_rate", "0.0125"},
    {"fixed_teamname_l", "''"},
    {"fixed_teamname_r", "''"},
    {"focus_dist_noise_rate", "0.0125"},
    {"freeform_send_period", "20"},
    {"freeform_wait_period", "600"},
    {"fullstate_l", "false"},
    {"fullstate_r", "false"},
    {"game_log_compression", "0"},
    {"game_log_dated", "true"},
    {"game_log_dir", "'./'"},
    {"game_log_fixed", "false"},
    {"game_log_fixed_name", "'rcssserver'"},
    {"game_log_version", "6"},
    {"game_logging", "true"},
    {"game_over_wait", "100"},
    {"hear_decay", "1"},
    {"hear_inc", "1"},
    {"hear_max", "1"},
    {"keepaway_length", "20"},
    {"keepaway_log_dated", "true"},
    {"keepaway_log_dir", "'./'"},
    {"keepaway_log_fixed", "false"},
    {"keepaway_log_fixed_name", "'rcssserver'"},
    {"keepaway_logging", "true"},
    {"keepaway_start", "-1"},
    {"keepaway_width", "20"},
    {"kick_rand_factor_l", "1"},
    {"kick_rand_factor_r", "1"},
    {"land_dist_noise_rate", "0.00125"},
    {"land_focus_dist_noise_rate", "0.00125"},
    {"landmark_file", "'~/.rcssserver-landmark.xml'"},
    {"log_date_format", "'%Y%m%d%H%M%S-'"},
    {"log_times", "false"},
    {"max_monitors", "-1"},
    {"olcoach_port", "6002"},
    {"old_coach_hear", "false"},
    {"player_speed_max_min", "0.75"},
    {"point_to_ban", "5"},
    {"point_to_duration", "20"},
    {"port", "6000"},
    {"prand_factor_l", "1"},
    {"prand_factor_r", "1"},
    {"profile", "false"},
    {"quantize_step", "0.1"},
    {"quantize_step_l", "0.01"},
    {"record_messages", "false"},
    {"recv_step", "10"},
    {"say_coach_cnt_max", "128"},
    {"say_coach_msg_size", "128"},
    {"say_msg_size", "10"},
    {"send_comms", "false"},
    {"send_step", "150"},
    {"send_vi_step", "100"},
    {"sense_body_step", "100"},
    {"slow_down_factor", "1"},
    {"synch_micro_sleep", "1"},
    {"synch_mode", "false"},
    {"synch_offset", "60"},
    {"synch_see_offset", "0"},
    {"team_actuator_noise", "false"},
    {"team_l_start", "''"},
    {"team_r_start", "''"},
    {"text_log_compression", "0"},
    {"text_log_dated", "true"},
    {"text_log_dir", "'./'"},
    {"text_log_fixed", "false"},
    {"text_log_fixed_name", "'rcssserver'"},
    {"text_logging", "true"},
    {"verbose", "false"},
    {"version", "'19.0.0'"},
    {"wind_ang", "0"},
    {"wind_none", "false"},
    {"wind_random", "false"},
}};

// player:: names that rcssserver 19 writes to player.conf (the simulator uses none of them),
// with their defaults.
constexpr std::array<KnownKey, 30> kOtherPlayerNames = {{
    {"allow_mult_default_type", "false"},
    {"catchable_area_l_stretch_max", "1.3"},
    {"catchable_area_l_stretch_min", "1"},
    {"dash_power_rate_delta_max", "0"},
    {"dash_power_rate_delta_min", "0"},
    {"effort_max_delta_factor", "-0.004"},
    {"effort_min_delta_factor", "-0.004"},
    {"extra_stamina_delta_max", "50"},
    {"extra_stamina_delta_min", "0"},
    {"foul_detect_probability_delta_factor", "0"},
    {"inertia_moment_delta_factor", "25"},
    {"kick_power_rate_delta_max", "0"},
    {"kick_power_rate_delta_min", "0"},
    {"kick_rand_delta_factor", "1"},
    {"kickable_margin_delta_max", "0.1"},
    {"kickable_margin_delta_min", "-0.1"},
    {"new_dash_power_rate_delta_max", "0.0008"},
    {"new_dash_power_rate_delta_min", "-0.0012"},
    {"new_stamina_inc_max_delta_factor", "-6000"},
    {"player_decay_delta_max", "0.1"},
    {"player_decay_delta_min", "-0.1"},
    {"player_size_delta_factor", "-100"},
    {"player_speed_max_delta_max", "0"},
    {"player_speed_max_delta_min", "0"},
    {"player_types", "18"},
    {"pt_max", "1"},
    {"random_seed", "-1"},
    {"stamina_inc_max_delta_factor", "0"},
    {"subs_max", "3"},
    {"version", "'19.0.0'"},
}};

constexpr std::string_view kServer = "server";
constexpr std::string_view kPlayer = "player";

// the entry of names called name, or nullptr
const KnownKey* FindKey(const auto& names, std::string_view name) {
  for (const KnownKey& k : names) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

bool Contains(const auto& names, std::string_view name) {
  return FindKey(names, name) != nullptr;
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

// The whole of text as a number (an optional leading '+' allowed), or false. The value is the
// one rcssserver's configuration parser gives it (ServerReal: "0.3" is 0.30000000000000004);
// from_chars decides what is a number, and the values the server's parser does not take
// (inf, nan) keep from_chars' value, for the finiteness check to refuse.
bool ParseNumber(std::string_view text, double& out) {
  const std::string_view whole = text;
  const bool plus = !text.empty() && text.front() == '+';
  if (plus) text.remove_prefix(1);
  if (text.empty() || (plus && text.front() == '-')) return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  const std::optional<double> server = ServerReal(whole);
  out = server ? *server : v;
  return true;
}

// true if raw is one quoted string: 'TEXT' or "TEXT" with no quote of its kind inside
bool ProperlyQuoted(std::string_view raw) {
  return raw.size() >= 2 && (raw.front() == '\'' || raw.front() == '"') &&
         raw.find(raw.front(), 1) == raw.size() - 1;
}

// why a kept raw value could not be written back as one value ("" if it can): a control
// character (a newline would start a line of its own), or both kinds of quote unquoted
std::string RawProblem(std::string_view raw) {
  for (const char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) {
      return fmt::format("the value has a control character (0x{:02x})", static_cast<unsigned>(u));
    }
  }
  if (!ProperlyQuoted(raw) && raw.find('\'') != std::string_view::npos &&
      raw.find('"') != std::string_view::npos) {
    return "the value has both ' and \" quotes (a server.conf value cannot hold both)";
  }
  return {};
}

// Applies one key and its (trimmed, raw) value; where ("FILE:LINE" or a source) starts messages.
void ApplyKeyValue(std::string_view key, std::string_view value, std::string_view where,
                   Params& params, std::vector<std::string>& warnings) {
  std::string_view prefix, name;
  if (!SplitKey(key, prefix, name)) {
    throw ConfError(
        fmt::format("{}: '{}': not a key of the form server::NAME or player::NAME", where,
                    Escaped(key)));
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
      throw ConfError(fmt::format("{}: {}: '{}' is not a number{}", where, key, Escaped(value),
                                  info->check == ParamCheck::kBool ? " or true/false" : ""));
    }
    if (!std::isfinite(v)) {
      throw ConfError(fmt::format("{}: {} = {}: must be finite", where, key, Escaped(value)));
    }
    if (!SatisfiesCheck(info->check, v)) {
      throw ConfError(
          fmt::format("{}: {} = {}: {}", where, key, Escaped(value), DescribeCheck(info->check)));
    }
    params.*(info->member) = v;
    return;
  }

  // a key rcssserver knows but the simulator does not use: kept as written
  const bool known = (prefix == kServer && Contains(kOtherServerNames, name)) ||
                     (prefix == kPlayer && Contains(kOtherPlayerNames, name));
  if (known) {
    // kept values are written back by FormatServerConf: each must read back as itself
    if (const std::string why = RawProblem(value); !why.empty()) {
      throw ConfError(fmt::format("{}: {}: {}", where, key, why));
    }
    for (auto& [k, v] : params.other) {
      if (k == key) {
        v = std::string(value);
        return;
      }
    }
    params.other.emplace_back(std::string(key), std::string(value));
    return;
  }

  warnings.push_back(fmt::format("{}: unknown key '{}' (ignored)", where, Escaped(key)));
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
        fmt::format("{}: '{}': not a line of the form server::NAME = VALUE", where,
                    Escaped(content)));
  }
  const std::string_view key = content.substr(0, p + 2 + n);
  std::string_view rest = Trim(content.substr(key.size()));
  if (rest.empty() || rest.front() != '=') {
    throw ConfError(
        fmt::format("{}: {}: expected '{} = VALUE'", where, Escaped(key), Escaped(key)));
  }
  const std::string_view value = Trim(rest.substr(1));
  if (!value.empty() && (value.front() == '\'' || value.front() == '"')) {
    const std::size_t close = value.find(value.front(), 1);
    if (close == std::string_view::npos) {
      throw ConfError(
          fmt::format("{}: {}: unterminated string {}", where, Escaped(key), Escaped(value)));
    }
    if (close + 1 != value.size()) {
      throw ConfError(fmt::format("{}: {}: unexpected '{}' after the value", where,
                                  Escaped(key), Escaped(Trim(value.substr(close + 1)))));
    }
  } else {
    const std::size_t space = value.find_first_of(" \t");
    if (space != std::string_view::npos) {
      throw ConfError(fmt::format("{}: {}: unexpected '{}' after the value", where,
                                  Escaped(key), Escaped(Trim(value.substr(space)))));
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
    default: {
      // the shortest text that reads back as v: the server's own 6 digits when rcssserver's
      // parser gives v from them ("0.3" for its 0.30000000000000004), else every digit needed
      const std::string six = fmt::format("{:.6g}", v);
      const std::optional<double> back = ServerReal(six);
      if (back && *back == v) return six;
      const std::string shortest = fmt::format("{}", v);
      const std::optional<double> exact = ServerReal(shortest);
      return exact && *exact == v ? shortest : fmt::format("{:.17g}", v);
    }
  }
}

// A kept raw value, quoted if it would not read back as one token: in ' unless it holds one,
// else in " (RawProblem rejected a value with both at input).
std::string FormatRaw(const std::string& raw) {
  if (ProperlyQuoted(raw)) return raw;
  const bool plain = !raw.empty() && raw.find_first_of(" \t'\"#") == std::string::npos &&
                     raw.find("//") == std::string::npos && raw.find("/*") == std::string::npos;
  if (plain) return raw;
  const char q = raw.find('\'') == std::string::npos ? '\'' : '"';
  return q + raw + q;
}

}  // namespace

void ApplyConfText(std::string_view text, std::string_view source, Params& params,
                   std::vector<std::string>& warnings) {
  // work on copies so that a bad file changes nothing
  Params result = params;
  std::vector<std::string> found;
  std::size_t more_unknown = 0;  // unknown keys beyond the first kMaxNamedWarnings, counted
  const std::string shown_source = Escaped(source);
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
    ApplyLine(trimmed, fmt::format("{}:{}", shown_source, line_no), result, found);
    if (found.size() > limits::kMaxNamedWarnings) {
      found.pop_back();
      ++more_unknown;
    }
  }
  if (more_unknown > 0) {
    found.push_back(fmt::format("{}: and {} more unknown key{} (ignored)", shown_source,
                                more_unknown, more_unknown == 1 ? "" : "s"));
  }
  if (in_block) {
    throw ConfError(fmt::format("{}:{}: unterminated /* comment", shown_source, block_line));
  }
  try {
    result.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfError(fmt::format("{}: {}", shown_source, e.what()));
  }
  params = std::move(result);
  warnings.insert(warnings.end(), std::make_move_iterator(found.begin()),
                  std::make_move_iterator(found.end()));
}

void ApplyConfFile(const std::string& path, Params& params, std::vector<std::string>& warnings) {
  // a regular file of at most kMaxConfBytes, opened without blocking
  std::string contents;
  try {
    contents = ReadInputFile(path, limits::kMaxConfBytes);
  } catch (const InputFileError& e) {
    throw ConfError(e.what());
  }
  ApplyConfText(contents, path, params, warnings);
}

void ApplyOption(std::string_view key, std::string_view value, std::string_view source,
                 Params& params, std::vector<std::string>& warnings) {
  ApplyKeyValue(Trim(key), Trim(value), source, params, warnings);
}

namespace {

// a kept raw value as a comparable token: quotes removed, true/false as 1/0, numbers normalised
std::string Normalised(std::string_view raw) {
  raw = Trim(raw);
  if (raw.size() >= 2 && (raw.front() == '\'' || raw.front() == '"') && raw.back() == raw.front()) {
    return std::string(raw.substr(1, raw.size() - 2));
  }
  if (raw == "true" || raw == "on") return "1";
  if (raw == "false" || raw == "off") return "0";
  double v = 0.0;
  if (ParseNumber(raw, v)) return fmt::format("{}", v);
  return std::string(raw);
}

}  // namespace

std::vector<std::string> UnsimulatedWarnings(const Params& params, const Params& base,
                                             std::size_t max_named) {
  std::vector<std::string> all;
  for (const ParamInfo& info : Params::Table()) {
    const std::string_view reason = UnsimulatedReason(info.name);
    if (reason.empty() || params.*(info.member) == base.*(info.member)) continue;
    all.push_back(fmt::format("server::{} = {} is not simulated ({}); it has no effect", info.name,
                              FormatValue(info, params.*(info.member)), reason));
  }
  for (const auto& [key, value] : params.other) {
    std::string_view prefix, name;
    if (!SplitKey(key, prefix, name) || name == "version") continue;
    const KnownKey* k = prefix == kServer   ? FindKey(kOtherServerNames, name)
                        : prefix == kPlayer ? FindKey(kOtherPlayerNames, name)
                                            : nullptr;
    if (k == nullptr || Normalised(value) == Normalised(k->rcss19)) continue;
    all.push_back(
        fmt::format("{} = {} is not simulated (rcssserver 19's default is {}); it has no effect",
                    key, FormatRaw(value), k->rcss19));
  }
  if (all.size() <= max_named) return all;
  const std::size_t rest = all.size() - max_named;
  all.resize(max_named);
  all.push_back(fmt::format(
      "and {} more parameter{} that the simulator does not simulate differ from their defaults "
      "(imbbop params lists every value)",
      rest, rest == 1 ? "" : "s"));
  return all;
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

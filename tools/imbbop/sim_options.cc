#include "sim_options.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "imbbop/io/escape.h"
#include "imbbop/io/server_conf.h"

namespace imbbop::cli {

void AddSimOptions(CLI::App& sub, SimOptions& opt, bool several) {
  const std::string names = fmt::format("{}", fmt::join(Params::ProfileNames(), " or "));
  CLI::Option* profile =
      sub.add_option("--profile", opt.profiles,
                     several ? "Parameter profiles to run, each of " + names
                             : "Parameter profile: " + names + " (era1999: the paper's server)")
          ->type_name("NAME")
          ->default_str(fmt::format("{}", fmt::join(opt.profiles, " ")));
  if (several) {
    profile->expected(1, CLI::detail::expected_max_vector_size);
  } else {
    profile->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }
  sub.add_option("--conf", opt.conf,
                 "A server.conf applied over the profile (its keys replace the profile's values)")
      ->type_name("FILE");
  sub.add_option("--set", opt.sets,
                 "One parameter, e.g. ball_decay=0.9 or server::ball_decay=0.9; repeatable; "
                 "applied after --conf")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

SimParams BuildParams(const SimOptions& opt, const std::string& profile) {
  SimParams out;
  Params base;
  try {
    base = Params::Profile(profile);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--profile: {}", e.what()));
  }
  out.params = base;
  out.description = profile;
  if (!opt.conf.empty()) {
    try {
      io::ApplyConfFile(opt.conf, out.params, out.warnings);
    } catch (const io::ConfError& e) {
      throw InputError(fmt::format("--conf: {}", e.what()));
    }
    out.description += " + conf " + opt.conf;
  }
  if (!opt.player_conf.empty()) {
    try {
      io::ApplyConfFile(opt.player_conf, out.params, out.warnings);
    } catch (const io::ConfError& e) {
      throw InputError(fmt::format("--player-conf: {}", e.what()));
    }
    out.description += " + player-conf " + opt.player_conf;
  }
  for (const std::string& set : opt.sets) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(
          fmt::format("--set '{}': expected KEY=VALUE, e.g. ball_decay=0.9", io::Escaped(set)));
    }
    std::string key = set.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key.find("::") == std::string::npos) key = "server::" + key;
    std::vector<std::string> unknown;
    try {
      io::ApplyOption(key, set.substr(eq + 1), fmt::format("--set {}", io::Escaped(set)),
                      out.params, unknown);
    } catch (const io::ConfError& e) {
      throw InputError(e.what());
    }
    if (!unknown.empty()) {
      throw InputError(fmt::format(
          "--set {}: unknown key '{}' (imbbop params lists the simulator's keys)",
          io::Escaped(set), io::Escaped(key)));
    }
    out.description += " + set " + set;
  }
  // relations between values (e.g. minpower <= maxpower) once everything is applied
  try {
    out.params.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(
        fmt::format("{}: {}", opt.sets.empty() ? "--conf " + io::Escaped(opt.conf) : "--set",
                    e.what()));
  }
  for (std::string& w : io::UnsimulatedWarnings(out.params, base)) {
    out.warnings.push_back(std::move(w));
  }
  return out;
}

std::string ShellQuote(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::strchr("-_./=:,+@%", c) != nullptr;
  });
  if (plain) return s;
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string SimOptionsWords(const SimOptions& opt) {
  std::string out;
  if (!opt.conf.empty()) out += " --conf " + ShellQuote(opt.conf);
  if (!opt.player_conf.empty()) out += " --player-conf " + ShellQuote(opt.player_conf);
  for (const std::string& set : opt.sets) out += " --set " + ShellQuote(set);
  return out;
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) fmt::print(stderr, "imbbop: warning: {}\n", w);
  std::fflush(stderr);
}

}  // namespace imbbop::cli

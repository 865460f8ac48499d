// imbbop params: prints the simulator's parameters in rcssserver's server.conf syntax.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"

namespace imbbop::cli {
namespace {

struct ParamsOptions {
  std::string profile = "rcss19";
  std::string conf;
  std::string player_conf;
  std::vector<std::string> sets;
};

void RunParams(const ParamsOptions& opt) {
  Params params;
  try {
    params = Params::Profile(opt.profile);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }

  std::vector<std::string> warnings;
  try {
    if (!opt.conf.empty()) io::ApplyConfFile(opt.conf, params, warnings);
    if (!opt.player_conf.empty()) io::ApplyConfFile(opt.player_conf, params, warnings);
    for (const std::string& set : opt.sets) {
      const std::size_t eq = set.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw InputError(
            fmt::format("--set '{}': expected KEY=VALUE, e.g. server::ball_decay=0.9", set));
      }
      io::ApplyOption(set.substr(0, eq), set.substr(eq + 1), "--set", params, warnings);
    }
    // relations between values (e.g. minpower <= maxpower) after every --set has been applied
    params.Validate();
  } catch (const io::ConfError& e) {
    throw InputError(e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--set: {}", e.what()));
  }

  for (const std::string& w : warnings) fmt::print(stderr, "imbbop: warning: {}\n", w);
  fmt::print("{}", io::FormatServerConf(params));
  std::fflush(stdout);
}

}  // namespace

void AddParams(CLI::App& app) {
  auto opt = std::make_shared<ParamsOptions>();
  CLI::App* sub = app.add_subcommand(
      "params",
      "Print the simulator's parameters in rcssserver's server.conf syntax: a profile, optionally "
      "overridden by server.conf/player.conf files and --set options (applied in that order).");
  sub->add_option("--profile", opt->profile, "Starting profile: rcss19 or era1999")
      ->capture_default_str();
  sub->add_option("--conf", opt->conf, "A server.conf file applied over the profile")
      ->type_name("FILE");
  sub->add_option("--player-conf", opt->player_conf, "A player.conf file applied after --conf")
      ->type_name("FILE");
  sub->add_option("--set", opt->sets,
                  "One server::/player:: option, e.g. server::ball_decay=0.9; repeatable; "
                  "applied after the files")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  sub->callback([opt] { RunParams(*opt); });
}

}  // namespace imbbop::cli

// imbbop params: prints the simulator's parameters in rcssserver's server.conf syntax.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"
#include "sim_options.h"

namespace imbbop::cli {

void AddParams(CLI::App& app) {
  auto opt = std::make_shared<SimOptions>();
  opt->profiles = {"rcss19"};
  CLI::App* sub = app.add_subcommand(
      "params",
      "Print the simulator's parameters in rcssserver's server.conf syntax: a profile, optionally "
      "overridden by server.conf/player.conf files and --set options (applied in that order).\n"
      "A parameter the simulator does not simulate (wind, vision, ...) given a value other than "
      "the profile's (or rcssserver 19's) is a warning on stderr; a combination it refuses "
      "(keepaway on, a negative pen_*_wait) is an error.");
  AddSimOptions(*sub, *opt);
  sub->add_option("--player-conf", opt->player_conf, "A player.conf file applied after --conf")
      ->type_name("FILE");
  sub->callback([opt] {
    const SimParams sp = BuildParams(*opt, opt->profiles.front());
    PrintWarnings(sp.warnings);
    fmt::print("{}", io::FormatServerConf(sp.params));
    std::fflush(stdout);
  });
}

}  // namespace imbbop::cli

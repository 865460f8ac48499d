// imbbop demo: a short demonstration of the simulator, printed per cycle.
#include <fmt/core.h>

#include "commands.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "checks.h"
#include "sim_options.h"

namespace imbbop::cli {

void AddDemo(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo",
      "A short demonstration of the simulator: a player kicks the ball toward the right goal\n"
      "as hard as it can and runs after it, printed per cycle (ball, player, stamina).");
  auto sim = std::make_shared<SimOptions>();
  sim->profiles = {"rcss19"};
  auto cycles = std::make_shared<int>(20);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto noise = std::make_shared<bool>(false);
  AddSimOptions(*cmd, *sim);
  cmd->add_option("--cycles", *cycles, "cycles to simulate")
      ->transform(Integer<int>(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "random seed (noise)")
      ->transform(Integer<std::uint64_t>())
      ->capture_default_str();
  cmd->add_flag("--noise", *noise, "keep the profile's noise on (default: noise off)");
  cmd->callback([sim, cycles, seed, noise] {
    const SimParams sp = BuildParams(*sim, sim->profiles.front());
    PrintWarnings(sp.warnings);
    Params params = sp.params;
    if (!*noise) params.ball_rand = params.player_rand = params.kick_rand = 0.0;
    World w = MakeWorld(params, *seed);
    w.play_mode = PlayMode::kPlayOn;
    AddPlayer(params, w, Side::kLeft, 9, false, {20.0, 0.0}, 0.0);
    TrainerMoveBall(w, {20.7, 0.0});
    const int slot = SlotOf(Side::kLeft, 9);
    fmt::print("imbbop demo: profile {}, seed {}, noise {}\n", sp.description, *seed,
               *noise ? "on" : "off");
    fmt::print("{:>5} {:>9} {:>9} {:>8} {:>8} | {:>9} {:>9} {:>7} {:>8}  {}\n", "cycle", "ball.x",
               "ball.y", "ball.vx", "|v|", "player.x", "player.y", "body", "stamina", "command");
    for (int c = 0; c < *cycles; ++c) {
      Commands cmds{};
      const char* what = "dash 100";
      if (c == 0) {
        cmds[slot].body = BodyCommand::Kick(params.maxpower, 0.0);
        what = "kick 100 0";
      } else if (Kickable(params, w, slot)) {
        cmds[slot].body = BodyCommand::Kick(30.0, 0.0);
        what = "kick 30 0";
      } else {
        cmds[slot].body = BodyCommand::Dash(100.0);
      }
      const Events ev = Step(params, w, cmds);
      const Player& p = w.players[slot];
      fmt::print(
          "{:>5} {:>9.4f} {:>9.4f} {:>8.4f} {:>8.4f} | {:>9.4f} {:>9.4f} {:>7.2f} {:>8.1f}  {}\n",
          w.time, w.ball.pos.x, w.ball.pos.y, w.ball.vel.x, w.ball.vel.r(), p.pos.x, p.pos.y,
          p.body, p.stamina, what);
      if (ev.goal != Side::kNeutral) {
        fmt::print("goal for the {} team\n", ev.goal == Side::kLeft ? "left" : "right");
        break;
      }
    }
  });
}

}  // namespace imbbop::cli

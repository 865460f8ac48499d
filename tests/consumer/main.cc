// A separate project that finds an installed imbbop with find_package and steps a world.
#include <cstdio>

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

int main() {
  imbbop::Params p = imbbop::Params::Rcss19();
  p.ball_rand = 0.0;
  imbbop::World w = imbbop::MakeWorld(p, 1);
  w.play_mode = imbbop::PlayMode::kPlayOn;
  imbbop::TrainerMoveBall(w, {0.0, 0.0}, {1.0, 0.0});
  imbbop::Step(p, w);
  // a free ball moves by its velocity and keeps ball_decay of it
  const bool ok = w.ball.pos.x == 1.0 && w.ball.vel.x == p.ball_decay;
  std::printf("ball at %g, velocity %g: %s\n", w.ball.pos.x, w.ball.vel.x, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}

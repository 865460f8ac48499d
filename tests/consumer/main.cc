// A separate project that finds an installed imbbop with find_package, steps a world and draws
// a picture.
#include <cstdio>
#include <string>

#include "imbbop/draw/svg.h"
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
  // the drawing layer and its JSON dependency come along
  imbbop::draw::Drawing d(10, 10);
  d.Circle({5, 5}, 2, imbbop::draw::Style{});
  const std::string svg = d.ToSvg("consumer");
  const bool drawn = svg.find("<circle cx=\"5\" cy=\"5\" r=\"2\"") != std::string::npos &&
                     d.ToJson()["shapes"].size() == 1;
  std::printf("drawing: %s\n", drawn ? "ok" : "WRONG");
  return ok && drawn ? 0 : 1;
}

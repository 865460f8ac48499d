// runout(at=D): the paper's goalie strategies 2 (D = 24) and 3 (D = 35): once the ball is
// within D m of the goal centre, run out to take it.
#include "goalie.h"
#include "strategies.h"

#include "imbbop/sim/formulas.h"

namespace imbbop::agent::detail {
namespace {

class RunoutGoalie : public Goalie {
 public:
  explicit RunoutGoalie(const StrategySpec& s) : spec_(s), at_(s.params.at("at")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool GoForBall(const Belief& b) const override {
    const Vec2 goal = rcss::OwnGoal(b.side());
    return b.ball().pos.dist(goal) <= at_;
  }

 private:
  StrategySpec spec_;
  double at_;
};

}  // namespace

IMBBOP_REGISTER_STRATEGY(goalie_runout) {
  return {.name = "runout",
          .role = Role::kGoalie,
          .doc = "strategies 2, 3: run out to take the ball once it is within at of the goal",
          .params = {{"at", 24.0, 0.0, 120.0, "m, distance from the goal centre"}},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<RunoutGoalie>(s);
          },
          .aliases = {{"g2", "runout(at=24)"}, {"g3", "runout(at=35)"}}};
}

}  // namespace imbbop::agent::detail

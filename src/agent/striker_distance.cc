// distance(d=17): the paper's strategies 4 (d = 17) and 5 (d = 25): shoot as soon as the ball
// is within d m of the goal centre (no model).
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class DistanceStriker : public Striker {
 public:
  explicit DistanceStriker(const StrategySpec& s)
      : Striker(StrikerOptionsOf(s)), spec_(s), d_(s.params.at("d")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override { return c.goal_distance <= d_; }

 private:
  StrategySpec spec_;
  double d_;
};

}  // namespace

IMBBOP_REGISTER_STRATEGY(striker_distance) {
  return {.name = "distance",
          .role = Role::kStriker,
          .doc = "no model (strategies 4, 5): shoot once the ball is within d of the goal",
          .params = {{"d", 17.0, 0.0, 120.0, "m, distance from the goal centre"}, NoiseZParam()},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<DistanceStriker>(s);
          },
          .aliases = {{"s4", "distance(d=17)"}, {"s5", "distance(d=25)"}}};
}

}  // namespace imbbop::agent::detail

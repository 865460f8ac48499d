// steal(steal=6): the paper's strategy 2: shoot when the goalie's cycles-to-steal falls below
// steal (only the stealing model).
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class StealStriker : public Striker {
 public:
  explicit StealStriker(const StrategySpec& s)
      : Striker(StrikerOptionsOf(s)), spec_(s), steal_(s.params.at("steal")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override { return GoalieCanSteal(c, steal_); }

 private:
  StrategySpec spec_;
  double steal_;
};

}  // namespace

IMBBOP_REGISTER_STRATEGY(striker_steal) {
  return {.name = "steal",
          .role = Role::kStriker,
          .doc = "stealing model only (strategy 2): shoot when cycles-to-steal < steal",
          .params = {{"steal", 6.0, 0.0, 50.0, "cycles, cycles-to-steal threshold"}, NoiseZParam()},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<StealStriker>(s);
          },
          .aliases = {{"s2", "steal(steal=6)"}}};
}

}  // namespace imbbop::agent::detail

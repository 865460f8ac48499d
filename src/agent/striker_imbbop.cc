// imbbop(margin=1,steal=6): the paper's strategy 1, both models: shoot when the shot-margin
// falls below margin or the goalie's cycles-to-steal below steal.
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class ImbbopStriker : public Striker {
 public:
  explicit ImbbopStriker(const StrategySpec& s)
      : Striker(StrikerOptionsOf(s)),
        spec_(s),
        margin_(s.params.at("margin")),
        steal_(s.params.at("steal")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override {
    // the stealing model first: when it says shoot, the shot-margin need not be computed
    return GoalieCanSteal(c, steal_) || ShotMarginBelow(c, margin_);
  }

 private:
  StrategySpec spec_;
  double margin_, steal_;
};

}  // namespace

IMBBOP_REGISTER_STRATEGY(striker_imbbop) {
  return {.name = "imbbop",
          .role = Role::kStriker,
          .doc =
              "both models (paper's strategy 1): shoot when shot-margin < margin or the "
              "goalie's cycles-to-steal < steal",
          .params = {{"margin", 1.0, -50.0, 50.0, "cycles, shot-margin threshold"},
                     {"steal", 6.0, 0.0, 50.0, "cycles, cycles-to-steal threshold"},
                     NoiseZParam()},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<ImbbopStriker>(s);
          },
          .aliases = {{"s1", "imbbop(margin=1,steal=6)"}}};
}

}  // namespace imbbop::agent::detail

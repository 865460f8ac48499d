// margin(margin=1): the paper's strategy 3: shoot when the shot-margin falls below margin
// (only the ideal goalie model).
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class MarginStriker : public Striker {
 public:
  explicit MarginStriker(const StrategySpec& s)
      : Striker(StrikerOptionsOf(s)), spec_(s), margin_(s.params.at("margin")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override { return ShotMarginBelow(c, margin_); }

 private:
  StrategySpec spec_;
  double margin_;
};

}  // namespace

IMBBOP_REGISTER_STRATEGY(striker_margin) {
  return {.name = "margin",
          .role = Role::kStriker,
          .doc = "shot-margin model only (strategy 3): shoot when shot-margin < margin",
          .params = {{"margin", 1.0, -50.0, 50.0, "cycles, shot-margin threshold"}, NoiseZParam()},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<MarginStriker>(s);
          },
          .aliases = {{"s3", "margin(margin=1)"}}};
}

}  // namespace imbbop::agent::detail

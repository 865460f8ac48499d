// margin(margin=1): the paper's strategy 3: shoot when the shot-margin falls below margin
// (only the ideal goalie model).
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class MarginStriker : public Striker {
 public:
  MarginStriker(const Params& p, const StrategySpec& s)
      : Striker(p, StrikerOptionsOf(s)), spec_(s), margin_(s.params.at("margin")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override { return c.shot_margin() < margin_; }

 private:
  StrategySpec spec_;
  double margin_;
};

}  // namespace

std::unique_ptr<Agent> MakeMarginStriker(const Params& p, const StrategySpec& s) {
  return std::make_unique<MarginStriker>(p, s);
}

}  // namespace imbbop::agent::detail

// imbbop(margin=1,steal=6): the paper's strategy 1, both models: shoot when the shot-margin
// falls below margin or the goalie's cycles-to-steal below steal.
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class ImbbopStriker : public Striker {
 public:
  ImbbopStriker(const Params& p, const StrategySpec& s)
      : Striker(p, StrikerOptionsOf(s)),
        spec_(s),
        margin_(s.params.at("margin")),
        steal_(s.params.at("steal")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override {
    // the stealing model first: when it says shoot, the shot-margin need not be computed
    return c.cycles_to_steal < steal_ || c.shot_margin() < margin_;
  }

 private:
  StrategySpec spec_;
  double margin_, steal_;
};

}  // namespace

std::unique_ptr<Agent> MakeImbbopStriker(const Params& p, const StrategySpec& s) {
  return std::make_unique<ImbbopStriker>(p, s);
}

}  // namespace imbbop::agent::detail

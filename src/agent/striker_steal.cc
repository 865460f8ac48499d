// steal(steal=6): the paper's strategy 2: shoot when the goalie's cycles-to-steal falls below
// steal (only the stealing model).
#include "strategies.h"
#include "striker.h"

namespace imbbop::agent::detail {
namespace {

class StealStriker : public Striker {
 public:
  StealStriker(const Params& p, const StrategySpec& s)
      : Striker(p, StrikerOptionsOf(s)), spec_(s), steal_(s.params.at("steal")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool ShouldShoot(const ShotContext& c) const override { return c.cycles_to_steal < steal_; }

 private:
  StrategySpec spec_;
  double steal_;
};

}  // namespace

std::unique_ptr<Agent> MakeStealStriker(const Params& p, const StrategySpec& s) {
  return std::make_unique<StealStriker>(p, s);
}

}  // namespace imbbop::agent::detail

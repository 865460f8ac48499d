// wait: the paper's goalie strategy 1: stay on the ball-goal line and go for the ball only once
// the striker has shot.
#include "goalie.h"
#include "strategies.h"

namespace imbbop::agent::detail {
namespace {

class WaitGoalie : public Goalie {
 public:
  explicit WaitGoalie(const StrategySpec& s) : spec_(s) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool GoForBall(const Belief&) const override { return false; }

 private:
  StrategySpec spec_;
};

}  // namespace

std::unique_ptr<Agent> MakeWaitGoalie(const Params&, const StrategySpec& s) {
  return std::make_unique<WaitGoalie>(s);
}

}  // namespace imbbop::agent::detail

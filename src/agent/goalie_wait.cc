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

IMBBOP_REGISTER_STRATEGY(goalie_wait) {
  return {.name = "wait",
          .role = Role::kGoalie,
          .doc = "strategy 1: stay on the ball-goal line, go for the ball once it is shot",
          .params = {},
          .make = [](const StrategySpec& s) -> std::unique_ptr<Agent> {
            return std::make_unique<WaitGoalie>(s);
          },
          .aliases = {{"g1", "wait"}}};
}

}  // namespace imbbop::agent::detail

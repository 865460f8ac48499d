// runout(at=D): the paper's goalie strategies 2 (D = 24) and 3 (D = 35): once the ball is
// within D m of the goal centre, run out to take it.
#include "goalie.h"
#include "strategies.h"

namespace imbbop::agent::detail {
namespace {

class RunoutGoalie : public Goalie {
 public:
  explicit RunoutGoalie(const StrategySpec& s) : spec_(s), at_(s.params.at("at")) {}
  std::string Spec() const override { return spec_.ToString(); }

 protected:
  bool GoForBall(const Belief& b) const override {
    const Vec2 goal{(b.side() == Side::kLeft ? -1.0 : 1.0) * Params::kPitchLength * 0.5, 0.0};
    return b.ball.pos.dist(goal) <= at_;
  }

 private:
  StrategySpec spec_;
  double at_;
};

}  // namespace

std::unique_ptr<Agent> MakeRunoutGoalie(const Params&, const StrategySpec& s) {
  return std::make_unique<RunoutGoalie>(s);
}

}  // namespace imbbop::agent::detail

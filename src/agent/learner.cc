#include "imbbop/agent/learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "goalie.h"
#include "imbbop/agent/skills.h"
#include "imbbop/sim/formulas.h"
#include "striker.h"

namespace imbbop::agent {

Vec2 SupportSpot(const Belief& b, double offset) {
  const Vec2 ball = b.ball().pos;
  const Vec2 me = b.me().pos;
  const Vec2 goal = rcss::AttackedGoal(b.side());
  const double sign = goal.x > 0.0 ? 1.0 : -1.0;
  const double line = Params::kPitchLength * 0.5;
  // level with the ball plus 4 m toward the goal, at most 6 m from its line
  const double x = std::clamp(ball.x + sign * 4.0, -(line - 6.0), line - 6.0);
  const double side = me.y < ball.y ? -1.0 : 1.0;
  const double half_width = Params::kPitchWidth * 0.5 - 2.0;
  const double y = std::clamp(ball.y + side * offset, -half_width, half_width);
  return {std::clamp(x, -(line - 2.0), line - 2.0), y};
}

namespace {

using detail::Striker;

// The breakaway striker deciding on the learner's choice (the core of LearnerStrikerImpl).
class LearnerCore : public Striker {
 public:
  explicit LearnerCore(double noise_z) : Striker(OptionsOf(noise_z)) {}
  std::string Spec() const override { return "learner"; }
  void Choose(StrikerChoice c) { choice_ = c; }
  void set_teammate(int slot) { teammate_ = slot; }
  int teammate() const { return teammate_; }

  StrikerPreview Rate(const Belief& b) const {
    StrikerPreview out;
    Striker::Preview p;
    PreviewDecision(b, p);
    out.kickable = p.kickable;
    out.shooting = p.continuing;
    if (!p.decides) return out;
    out.decision = p.record;
    const PlayerBelief* mate = Teammate(b);
    if (mate != nullptr && p.has_input) {
      const model::BetterShotExplain e = ShotsFor(b).Better(p.input, mate->pos);
      out.teammate_gain = e.teammate_advantage - e.holder_advantage;
      out.teammate_open = e.teammate_beats_goalie;
    }
    return out;
  }

 protected:
  bool ShouldShoot(const detail::ShotContext&) const override {
    return choice_ == StrikerChoice::kShoot;
  }

  PlayerCommands Decide(const Belief& b) override {
    if (b.play_mode() != PlayMode::kPlayOn) return Striker::Decide(b);
    const Params& params = this->params();
    const PlayerBelief& me = b.me();
    const BallBelief& ball = b.ball();
    const double area = params.kickable_area();
    const bool kickable = ball.pos.dist2(me.pos) <= area * area;
    const PlayerBelief* mate = Teammate(b);
    if (choice_ == StrikerChoice::kPass && mate != nullptr && kickable && !AtEnd(b)) {
      Striker::Preview p;
      if (shooting()) PreviewDecision(b, p);
      if (!p.continuing) {
        // one kick arriving at the teammate at about 0.8 m/cycle
        const double d = ball.pos.dist(mate->pos);
        const double v0 = std::min(d * (1.0 - params.ball_decay) + 0.8, params.ball_speed_max);
        PlayerCommands out;
        out.body = KickToward(params, me, ball, mate->pos, v0);
        ForgetShot();
        ClearDecision();
        return out;
      }
    }
    PlayerCommands out = Striker::Decide(b);
    if (choice_ == StrikerChoice::kMove && !kickable) {
      // (Decide without the ball intercepts and drops a shot under way: run to the spot instead)
      out.body = GoTo(params, me, SupportSpot(b));
    }
    return out;
  }

 private:
  static detail::StrikerOptions OptionsOf(double noise_z) {
    detail::StrikerOptions o;
    o.noise_z = noise_z;
    return o;
  }
  const PlayerBelief* Teammate(const Belief& b) const {
    if (teammate_ < 0) return nullptr;
    const PlayerBelief& p = b.identified()[static_cast<std::size_t>(teammate_)];
    return p.known ? &p : nullptr;
  }

  StrikerChoice choice_ = StrikerChoice::kDribble;
  int teammate_ = -1;
};

class LearnerStrikerImpl : public LearnerStriker {
 public:
  explicit LearnerStrikerImpl(double noise_z) : core_(noise_z) {}
  void Choose(StrikerChoice choice) override { core_.Choose(choice); }
  void set_teammate(int slot) override { core_.set_teammate(slot); }
  void ShareModelsWith(const LearnerStriker& other) override {
    if (const auto* o = dynamic_cast<const LearnerStrikerImpl*>(&other); o != nullptr) {
      core_.ShareModels(o->core_.models());
    }
  }
  StrikerPreview Preview(const Belief& belief) const override { return core_.Rate(belief); }
  void Reset() override { core_.Reset(); }
  std::string Spec() const override { return "learner"; }
  std::optional<ShotRecord> shot() const override { return core_.shot(); }
  void RecordDecisions(bool on) override { core_.RecordDecisions(on); }
  const DecisionRecord* last_decision() const override { return core_.last_decision(); }

 protected:
  void OnStart() override { core_.Start(params()); }
  PlayerCommands Decide(const Belief& belief) override { return core_.Act(belief); }

 private:
  LearnerCore core_;
};

class LearnerGoalieImpl : public LearnerGoalie {
 public:
  void Choose(GoalieChoice choice) override { choice_ = choice; }
  void Reset() override { gone_ = false; }
  bool left_line() const override { return gone_; }
  std::string Spec() const override { return "learner"; }

 protected:
  PlayerCommands Decide(const Belief& b) override {
    PlayerCommands out;
    if (b.play_mode() != PlayMode::kPlayOn || b.holding_ball()) return out;
    const Params& params = this->params();
    out.body = CatchIfPossible(params, b);
    if (out.body.kind != BodyCommand::Kind::kNone) return out;
    if (choice_ == GoalieChoice::kIntercept) {
      gone_ = true;
      out.body = Intercept(params, b, params.catchable_area_l * 0.8);
      return out;
    }
    out.body = detail::Goalie::GuardCommand(params, b);
    return out;
  }

 private:
  GoalieChoice choice_ = GoalieChoice::kGuard;
  bool gone_ = false;
};

// A second striker: the striker strategy when it goes for the ball, else the support spot.
class SupportStriker : public Agent, public BreakawayStriker {
 public:
  SupportStriker(std::unique_ptr<Agent> striker, int teammate_slot)
      : striker_(std::move(striker)),
        reporter_(dynamic_cast<BreakawayStriker*>(striker_.get())),
        teammate_(teammate_slot) {}
  void Reset() override { striker_->Reset(); }
  std::string Spec() const override { return "support(" + striker_->Spec() + ")"; }
  std::optional<ShotRecord> shot() const override {
    return reporter_ != nullptr ? reporter_->shot() : std::nullopt;
  }
  void RecordDecisions(bool on) override {
    if (reporter_ != nullptr) reporter_->RecordDecisions(on);
  }
  const DecisionRecord* last_decision() const override {
    return reporter_ != nullptr && going_ ? reporter_->last_decision() : nullptr;
  }

 protected:
  PlayerCommands Decide(const Belief& b) override {
    going_ = Goes(b);
    if (going_) return striker_->Act(b);
    PlayerCommands out;
    if (b.play_mode() != PlayMode::kPlayOn) return out;
    out.body = GoTo(params(), b.me(), SupportSpot(b));
    return out;
  }

 private:
  // Whether this player is the one of the two who goes for the ball.
  bool Goes(const Belief& b) const {
    if (teammate_ < 0) return true;
    const PlayerBelief& mate = b.identified()[static_cast<std::size_t>(teammate_)];
    if (!mate.known) return true;
    const Params& params = this->params();
    const PlayerBelief& me = b.me();
    const BallBelief& ball = b.ball();
    const double area = params.kickable_area();
    const double mine = ball.pos.dist2(me.pos), theirs = ball.pos.dist2(mate.pos);
    const bool me_kickable = mine <= area * area, mate_kickable = theirs <= area * area;
    if (me_kickable || mate_kickable) return me_kickable && (!mate_kickable || mine <= theirs);
    const Interception a = PredictInterception(params, me, ball, area * 0.6);
    const Interception c = PredictInterception(params, mate, ball, area * 0.6);
    const int ta = a.reachable ? a.cycles : std::numeric_limits<int>::max();
    const int tc = c.reachable ? c.cycles : std::numeric_limits<int>::max();
    if (ta != tc) return ta < tc;
    return mine <= theirs;  // a tie: the one nearer the ball (the holder) goes
  }

  std::unique_ptr<Agent> striker_;
  BreakawayStriker* reporter_;
  int teammate_;
  bool going_ = true;
};

}  // namespace

std::unique_ptr<LearnerStriker> MakeLearnerStriker(double noise_z) {
  return std::make_unique<LearnerStrikerImpl>(noise_z);
}

std::unique_ptr<LearnerGoalie> MakeLearnerGoalie() {
  return std::make_unique<LearnerGoalieImpl>();
}

std::unique_ptr<Agent> MakeSupportStriker(std::unique_ptr<Agent> striker, int teammate_slot) {
  return std::make_unique<SupportStriker>(std::move(striker), teammate_slot);
}

}  // namespace imbbop::agent

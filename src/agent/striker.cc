#include "striker.h"

#include <algorithm>
#include <cmath>

#include "imbbop/agent/skills.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::agent::detail {

namespace {

model::ShotOptions Options(const model::KickPlan& ideal, Side attacking) {
  model::ShotOptions o;
  o.attacking = attacking;
  o.teammate_shot = ideal;  // better-shot's ideal teammate (not used by the breakaway)
  return o;
}

}  // namespace

StrikerOptions StrikerOptionsOf(const StrategySpec& spec) {
  StrikerOptions o;
  if (const auto it = spec.params.find("noise_z"); it != spec.params.end()) o.noise_z = it->second;
  return o;
}

ParamSpec NoiseZParam() {
  return {"noise_z",
          1.96,
          0.0,
          5.0,
          "sd: aim inside the post by this many standard deviations of the ball's sideways "
          "noise at the goal (0: 0.7 m inside the post, the plain rule)",
          true};
}

void ShotContext::Rate() const {
  if (rated_) return;
  rated_ = true;
  const Striker& s = *striker_;
  target_ = nominal_target_;
  if (s.options_.noise_z > 0.0) {
    // aim further inside, so that a shot at the ideal speed from here stays off the post by
    // noise_z sd of its sideways noise
    const Params& params = s.params();
    const double sd = model::LateralNoiseSd(params, s.left_->teammate_shot().speed,
                                            belief_->ball().pos.dist(target_));
    const double half = params.goal_width * 0.5;
    const double inset =
        std::min(half, Params::kGoalPostRadius + params.ball_size + s.options_.noise_z * sd);
    const double y = std::copysign(half - inset, target_.y);
    if (std::fabs(y) < std::fabs(target_.y)) target_.y = y;
  }
  plan_ = s.planner_->Plan(KickStateOf(*belief_), target_, s.options_.max_shot_kicks);
  margin_ = model::kNever;
  prediction_ = {model::kNever, 0.0};
  if (goalie_ == nullptr || !plan_.valid) return;
  model::ShotInput in;
  in.ball = plan_.release;
  in.speed = plan_.speed;
  in.kick_cycles = plan_.kicks;  // the goalie reacts to the first kick
  in.goalie = goalie_->estimate();
  in.goalie_body = goalie_->body;
  const model::ShotExplain e = s.Shots(*belief_).ExplainAt(in, target_);
  prediction_ = {e.ball_to_goalie_cycles, e.goalie_to_ball_cycles};
  margin_ = e.shot_margin();
  blocking_point_ = e.blocking_point;
}

StrikerModels::StrikerModels(const Params& params)
    : planner(params),
      left(params, Options(model::IdealShot(params), Side::kLeft)),
      right(params, Options(left.teammate_shot(), Side::kRight)) {}

void Striker::OnStart() {
  const Params& p = params();
  if (!models_) models_ = std::make_shared<const StrikerModels>(p);
  planner_ = &models_->planner;
  left_ = &models_->left;
  right_ = &models_->right;
}

void Striker::Reset() {
  shooting_ = false;
  kicks_done_ = 0;
  across_y_ = 0.0;
  shot_.reset();
  decided_ = false;
}

void Striker::FillRecord(const Belief& b, const ShotContext& c, const model::ShotModel& shots,
                         int chosen, bool at_end, DecisionRecord& r) const {
  c.Rate();  // rating is pure: forcing it changes no decision
  r.time = b.time();
  r.side = b.me().side;
  r.unum = b.me().unum;
  r.ball = b.ball().pos;
  r.targets = shots.targets();
  r.chosen = chosen;
  r.aim = c.target_;
  r.rated = true;
  r.planned = c.plan_.valid;
  r.shot_speed = c.plan_.valid ? c.plan_.speed : 0.0;
  r.shot_kicks = c.plan_.valid ? c.plan_.kicks : 0;
  r.has_blocking_point = c.goalie_ != nullptr && c.plan_.valid;
  r.blocking_point = r.has_blocking_point ? c.blocking_point_ : Vec2{};
  r.T = c.prediction_.T;
  r.t = c.prediction_.t;
  r.shot_margin = c.margin_;
  r.cycles_to_steal = c.cycles_to_steal;
  r.goal_distance = c.goal_distance;
  r.at_end = at_end;
  r.shoot = false;
}

void Striker::Record(const Belief& b, const ShotContext& c, const model::ShotModel& shots,
                     int chosen, bool at_end) {
  FillRecord(b, c, shots, chosen, at_end, record_);
  decided_ = true;
}

bool Striker::ContinueShot(const Belief& b, PlayerCommands& out) {
  model::ShotPlan plan;
  bool replanned = false;
  out.body = FollowShot(*planner_, b, committed_, kicks_done_, target_, &plan, &replanned);
  if (!plan.valid) {
    shooting_ = false;  // the ball got away (noise): the shot is lost
    return false;
  }
  if (replanned) {
    committed_ = plan;  // re-planned: follow the new plan from its first kick
    kicks_done_ = 0;
  }
  ++kicks_done_;
  ++shot_->kicks;
  if (plan.kicks == 1) {
    shot_->release_time = b.time();
    shooting_ = false;
  }
  return true;
}

bool Striker::WouldContinueShot(const Belief& b, bool kickable) const {
  if (!shooting_ || !kickable) return false;
  model::ShotPlan plan;
  bool replanned = false;
  FollowShot(*planner_, b, committed_, kicks_done_, target_, &plan, &replanned);
  return plan.valid;
}

double Striker::AcrossY(const Belief& b) const {
  if (across_y_ != 0.0) return across_y_;
  return b.ball().pos.y > 0.0 ? -options_.across_y : options_.across_y;
}

void Striker::Prepare(const Belief& b, double across_y, ShotContext& c, int& chosen, bool& at_end,
                      Vec2& across) const {
  const Params& params = this->params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  const Vec2 goal = rcss::AttackedGoal(me.side);
  c.striker_ = this;
  c.belief_ = &b;
  c.goal_distance = ball.pos.dist(goal);
  c.cycles_to_steal = model::kNever;
  const PlayerBelief* g = b.OpponentGoalie();
  c.goalie_ = g;
  // the shot-target: of the two, the one whose line from the ball is further from the goalie
  const model::ShotModel& shots = Shots(b);
  chosen = g != nullptr ? shots.ChooseTarget(ball.pos, g->pos) : (ball.pos.y > 0.0 ? 0 : 1);
  c.nominal_target_ = shots.targets()[chosen];
  if (g != nullptr) {
    c.cycles_to_steal =
        model::CyclesToSteal(params, ball.pos, me.pos, g->estimate()).cycles_to_steal;
  }
  at_end = DribbleEnd(b, across_y, across);
}

bool Striker::DribbleEnd(const Belief& b, double across_y, Vec2& across) const {
  // dribble toward a point slightly across the front of the goal, on the side away from where
  // the breakaway started (chosen once, so the target does not flip as the ball crosses y = 0);
  // at it, shoot regardless
  const Vec2 goal = rcss::AttackedGoal(b.me().side);
  const double sign = goal.x > 0.0 ? 1.0 : -1.0;
  const Vec2 ball = b.ball().pos;
  across = Vec2{goal.x - sign * options_.across_x, across_y};
  return ball.dist(across) < options_.end_radius || sign * ball.x > goal.x * sign - 3.0;
}

bool Striker::AtEnd(const Belief& b) const {
  Vec2 across;
  return DribbleEnd(b, AcrossY(b), across);
}

void Striker::PreviewDecision(const Belief& b, Preview& out) const {
  out.kickable = false;
  out.continuing = false;
  out.decides = false;
  out.has_input = false;
  out.record = DecisionRecord{};
  if (b.play_mode() != PlayMode::kPlayOn) return;
  const double area = params().kickable_area();
  out.kickable = b.ball().pos.dist2(b.me().pos) <= area * area;
  out.continuing = WouldContinueShot(b, out.kickable);
  if (!out.kickable || out.continuing) return;
  ShotContext c;
  int chosen = 0;
  bool at_end = false;
  Vec2 across;
  Prepare(b, AcrossY(b), c, chosen, at_end, across);
  FillRecord(b, c, Shots(b), chosen, at_end, out.record);
  out.decides = true;
  if (c.goalie_ != nullptr && c.plan_.valid) {
    out.has_input = true;
    out.input.ball = c.plan_.release;
    out.input.speed = c.plan_.speed;
    out.input.kick_cycles = c.plan_.kicks;
    out.input.goalie = c.goalie_->estimate();
    out.input.goalie_body = c.goalie_->body;
  }
}

PlayerCommands Striker::Decide(const Belief& b) {
  PlayerCommands out;
  decided_ = false;
  if (b.play_mode() != PlayMode::kPlayOn) return out;
  const Params& params = this->params();
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  const double area = params.kickable_area();
  const bool kickable = ball.pos.dist2(me.pos) <= area * area;

  // the kicks after the first of a shot
  if (shooting_) {
    if (kickable && ContinueShot(b, out)) return out;
    shooting_ = false;
  }
  if (!kickable) {
    out.body = Intercept(params, b, area * 0.6);
    return out;
  }

  if (across_y_ == 0.0) across_y_ = AcrossY(b);
  ShotContext c;
  int chosen = 0;
  bool at_end = false;
  Vec2 across;
  Prepare(b, across_y_, c, chosen, at_end, across);
  const model::ShotModel& shots = Shots(b);
  if (recording_) Record(b, c, shots, chosen, at_end);
  if ((at_end || ShouldShoot(c)) && c.plan().valid) {
    if (recording_) record_.shoot = true;
    const model::ShotPlan& plan = c.plan();
    shot_ = ShotRecord{
        b.time(), c.goal_distance, c.shot_margin(), c.cycles_to_steal, plan.speed, plan.kicks, 0,
        -1};
    target_ = c.shot_target();
    committed_ = plan;
    kicks_done_ = 1;
    shooting_ = plan.kicks > 1;
    // the plan just rated is the one executed: its first kick now, its spots after
    out.body = BodyCommand::Kick(plan.first_power, plan.first_dir);
    ++shot_->kicks;
    if (plan.kicks == 1) shot_->release_time = b.time();
    return out;
  }
  out.body = Dribble(params, b, across, options_.dribble_speed);
  return out;
}

}  // namespace imbbop::agent::detail

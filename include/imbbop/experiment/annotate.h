// The striker's reasoning per cycle as the replay viewer shows it: the ANNOTATIONS object of
// docs/viewer-format.md, built on the observer's side from the decisions the striker recorded
// (agent::DecisionRecord, what it computed, never a recomputation) and, from the world it
// decided on, the breakaway cone, the opponents in it and our-breakaway.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/world.h"

namespace imbbop::experiment {

// The ANNOTATIONS object's "thresholds" for a striker strategy: its margin (cycles), steal
// (cycles) and d (m) parameters, only those the strategy has.
nlohmann::json StrikerThresholds(const agent::StrategySpec& striker);

// One decision with what the viewer draws around it.
struct AnnotatedCycle {
  int time = 0;        // cycles, the show time of the frame it belongs to
  int decided_on = 0;  // cycles, the show time of the world it decided on (time - 1 in play)
  agent::DecisionRecord decision;        // the striker's own record
  model::BreakawayCone cone{};           // the breakaway cone from the holder (min_distance 18 m)
  std::array<int, kTeamSize> in_cone{};  // unums of the opponents inside the cone ...
  int in_cone_count = 0;                 // ... the first this many
  bool breakaway = false;                // our-breakaway held for the holder's team
};

// Collects a game log's or a trial's decisions and writes the ANNOTATIONS object.
class AnnotationBuilder {
 public:
  // For the pairing of striker and goalie played with params (the cone's goal width).
  AnnotationBuilder(const Params& params, agent::StrategySpec striker, agent::StrategySpec goalie);
  // Adds decision d, made on the world decided_on, shown in the frame of time show_time
  // (cycles; decisions must come in time order).
  void Add(const World& decided_on, int show_time, const agent::DecisionRecord& d);
  // The decisions added, in order.
  const std::vector<AnnotatedCycle>& cycles() const { return cycles_; }
  // The ANNOTATIONS object (docs/viewer-format.md).
  nlohmann::json Json() const;
  // The same as compact JSON text, equal to Json().dump() but built a cycle at a time (a long
  // game log's annotations never exist as one JSON tree).
  std::string Dump() const;

 private:
  const Params& params_;
  agent::StrategySpec striker_, goalie_;
  std::vector<AnnotatedCycle> cycles_;
};

// The JSON of one annotated cycle (a CYCLE of the ANNOTATIONS object).
nlohmann::json CycleJson(const AnnotatedCycle& c);

// An observer that annotates every decision of the striker into a builder, and passes every
// call on to next (if not null), e.g. a game log writer's observer.
class AnnotatingObserver : public CycleObserver {
 public:
  // builder and next must outlive it.
  explicit AnnotatingObserver(AnnotationBuilder& builder, CycleObserver* next = nullptr)
      : builder_(builder), next_(next) {}
  // Passes the cycle on to next.
  void OnCycle(const World& world) override {
    if (next_ != nullptr) next_->OnCycle(world);
  }
  // Passes the record on to next.
  void OnTrialEnd(const TrialRecord& r) override {
    if (next_ != nullptr) next_->OnTrialEnd(r);
  }
  // Always: it annotates decisions.
  bool WantsDecisions() const override { return true; }
  // Adds the decision at the shown frame's time, then passes it on to next if it wants them.
  void OnDecision(const World& decided_on, const World& shown,
                  const agent::DecisionRecord& d) override;

 private:
  AnnotationBuilder& builder_;
  CycleObserver* next_;
};

}  // namespace imbbop::experiment

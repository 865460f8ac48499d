// The factories of the registered strategies (internal; one strategy per file).
#pragma once

#include <memory>

#include "imbbop/agent/strategy.h"

namespace imbbop::agent::detail {

std::unique_ptr<Agent> MakeImbbopStriker(const Params& p, const StrategySpec& s);
std::unique_ptr<Agent> MakeStealStriker(const Params& p, const StrategySpec& s);
std::unique_ptr<Agent> MakeMarginStriker(const Params& p, const StrategySpec& s);
std::unique_ptr<Agent> MakeDistanceStriker(const Params& p, const StrategySpec& s);
std::unique_ptr<Agent> MakeWaitGoalie(const Params& p, const StrategySpec& s);
std::unique_ptr<Agent> MakeRunoutGoalie(const Params& p, const StrategySpec& s);

}  // namespace imbbop::agent::detail

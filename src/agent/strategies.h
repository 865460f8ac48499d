// How a strategy joins the registry (internal): one file per strategy, src/agent/FILE.cc, ends
// with
//
//   IMBBOP_REGISTER_STRATEGY(FILE) {
//     return {.name = "...", .role = Role::kGoalie, .doc = "...", .params = {...},
//             .make = &Make, .aliases = {{"g9", "name(k=v)"}}};
//   }
//
// and FILE is added to IMBBOP_STRATEGIES in CMakeLists.txt (the build list). From that list
// CMake generates strategy_list.inc, one IMBBOP_STRATEGY(FILE) line per strategy, which
// Strategies() expands into a call of each registration function, once, on first use. So no
// static initialisation order matters, and the linker cannot drop a strategy's object file from
// the static library (the registry references it); a FILE in the list without its
// IMBBOP_REGISTER_STRATEGY is a link error naming it.
#pragma once

#include "imbbop/agent/strategy.h"

namespace imbbop::agent::detail {

// The registration function of the strategy in src/agent/FILE.cc (its StrategyInfo).
#define IMBBOP_STRATEGY_FUNCTION(FILE) RegisterStrategy_##FILE

// Defines the registration function of the strategy in src/agent/FILE.cc: the body returns
// its StrategyInfo. Use it in namespace imbbop::agent::detail.
#define IMBBOP_REGISTER_STRATEGY(FILE)         \
  StrategyInfo IMBBOP_STRATEGY_FUNCTION(FILE)(); \
  StrategyInfo IMBBOP_STRATEGY_FUNCTION(FILE)()

}  // namespace imbbop::agent::detail

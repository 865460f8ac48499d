// The pieces of the Python module imbbop._imbbop (python/src/module.cc calls each): every
// binding file adds its classes and functions to the module m.
#pragma once

#include <pybind11/pybind11.h>

namespace imbbop::python {

// Params, World and its step, commands, the trainer, play modes (bind_sim.cc).
void BindSim(pybind11::module_& m);
// The ideal models: shot, better-shot, cycles-to-steal, breakaway, interception, pass; their
// Explain as dicts (bind_model.cc).
void BindModel(pybind11::module_& m);
// The strategy registry, the breakaway study, matches and Table 1's games (bind_experiment.cc).
void BindExperiment(pybind11::module_& m);
// The learning environments' C++ core (bind_env.cc; python/imbbop/envs.py wraps it).
void BindEnv(pybind11::module_& m);

}  // namespace imbbop::python

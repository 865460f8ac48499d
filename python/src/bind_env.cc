// The environments' C++ core for python/imbbop/envs.py: EnvConfig, _Env (one breakaway) and
// _VectorEnv (N stepped per call, numpy buffers in and out, the GIL released while it steps).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "bindings.h"
#include "convert.h"
#include "imbbop/env/breakaway_env.h"

namespace py = pybind11;

namespace imbbop::python {
namespace {

using env::ActionMode;
using env::BreakawayEnv;
using env::EnvConfig;
using env::VectorEnv;

using F64 = py::array_t<double, py::array::c_style>;
using U8 = py::array_t<std::uint8_t, py::array::c_style>;
using I64 = py::array_t<std::int64_t, py::array::c_style>;

// A writable contiguous buffer of exactly n elements, or ValueError naming it.
template <class T>
std::span<T> Span(py::array_t<T, py::array::c_style>& a, py::ssize_t n, const char* what) {
  if (a.size() != n) {
    throw py::value_error(std::string(what) + " must have " + std::to_string(n) +
                          " elements, not " + std::to_string(a.size()));
  }
  return {a.mutable_data(), static_cast<std::size_t>(n)};
}

// i as an index of v's environments, or IndexError.
int Index(const VectorEnv& v, int i) {
  if (i < 0 || i >= v.size()) {
    throw py::index_error("no environment " + std::to_string(i) + " of " +
                          std::to_string(v.size()));
  }
  return i;
}

py::list BoundsList(const std::vector<env::ActionBound>& b) {
  py::list l;
  for (const env::ActionBound& x : b) l.append(py::make_tuple(x.low, x.high));
  return l;
}

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<EnvConfig>(m, "EnvConfig", "the breakaway environments' configuration (C++)")
      .def(py::init<>())
      .def_readwrite("params", &EnvConfig::params, "the simulator's parameters")
      .def_readwrite("strikers", &EnvConfig::strikers, "strikers, 1 or 2 (left 9, 10)")
      .def_readwrite("learners", &EnvConfig::learners,
                     "seats that learn: 0..strikers-1 strikers, strikers the goalie")
      .def_readwrite("striker", &EnvConfig::striker, "strategy of scripted striker seats")
      .def_readwrite("goalie", &EnvConfig::goalie, "strategy of a scripted goalie seat")
      .def_property(
          "mode", [](const EnvConfig& c) { return c.mode == ActionMode::kHigh ? "high" : "low"; },
          [](EnvConfig& c, const std::string& s) {
            if (s != "high" && s != "low") {
              throw py::value_error("action mode must be \"high\" or \"low\", not \"" + s + "\"");
            }
            c.mode = s == "high" ? ActionMode::kHigh : ActionMode::kLow;
          },
          "\"high\" (choices) or \"low\" (commands)")
      .def_readwrite("model_features", &EnvConfig::model_features,
                     "compute the model features (false: they are 0)")
      .def_readwrite("teammate_offset", &EnvConfig::teammate_offset,
                     "m, the second striker's start beside the first")
      .def_readwrite("noise_z", &EnvConfig::noise_z, "sd, the learner strikers' aim")
      .def_property(
          "start_distance", [](const EnvConfig& c) { return c.setup.start_distance; },
          [](EnvConfig& c, double v) { c.setup.start_distance = v; }, "m, ball to goal at start")
      .def_property(
          "distance_jitter", [](const EnvConfig& c) { return c.setup.distance_jitter; },
          [](EnvConfig& c, double v) { c.setup.distance_jitter = v; }, "m, +/- start distance")
      .def_property(
          "angle_jitter", [](const EnvConfig& c) { return c.setup.angle_jitter; },
          [](EnvConfig& c, double v) { c.setup.angle_jitter = v; }, "deg, +/- start bearing")
      .def_property(
          "trial_cycle_limit", [](const EnvConfig& c) { return c.setup.trial_cycle_limit; },
          [](EnvConfig& c, int v) { c.setup.trial_cycle_limit = v; },
          "cycles before a trial is truncated")
      .def("validate", &env::ValidateConfig, "raises ValueError / StrategyError if invalid");

  m.def("_feature_names", &env::FeatureNames, py::arg("config"), py::arg("seat"),
        "the observation features of seat, in order");
  m.def(
      "_observation_bounds",
      [](const EnvConfig& c) { return BoundsList(env::ObservationBounds(c)); }, py::arg("config"),
      "(low, high) of every feature");
  m.def(
      "_action_bounds",
      [](const EnvConfig& c, int seat) { return BoundsList(env::ActionBounds(c, seat)); },
      py::arg("config"), py::arg("seat"), "(low, high) of seat's three action components");
  m.def("_action_count", &env::ActionCount, py::arg("config"), py::arg("seat"),
        "choices (high) or kinds (low) of seat");
  m.attr("_ACTION_WIDTH") = env::kActionWidth;
  m.attr("FEATURE_CLIP") = env::kFeatureClip;

  py::class_<BreakawayEnv>(m, "_Env", "one breakaway driven by actions (C++ core)")
      .def(py::init<const EnvConfig&>(), py::arg("config"))
      .def("reset", &BreakawayEnv::Reset, py::arg("seed"), "a fresh trial seeded seed")
      .def(
          "step",
          [](BreakawayEnv& e, F64 actions, F64 rewards) {
            const auto learners = static_cast<py::ssize_t>(e.config().learners.size());
            if (actions.size() != learners * env::kActionWidth) {
              throw py::value_error(
                  "actions must have " + std::to_string(learners * env::kActionWidth) +
                  " numbers (3 per learner), not " + std::to_string(actions.size()));
            }
            const env::StepOutcome o = e.Step(
                std::span<const double>(actions.data(), static_cast<std::size_t>(actions.size())));
            std::span<double> r = Span(rewards, learners, "rewards");
            for (py::ssize_t i = 0; i < learners; ++i) r[i] = e.reward(static_cast<int>(i));
            return py::make_tuple(o.terminated, o.truncated);
          },
          py::arg("actions"), py::arg("rewards"),
          "one cycle; fills rewards; returns (terminated, truncated)")
      .def(
          "observe",
          [](const BreakawayEnv& e, int seat, F64 out) {
            const int seats = e.config().strikers + 1;
            if (seat < 0 || seat >= seats) throw py::index_error("no seat " + std::to_string(seat));
            e.Observe(seat, Span(out, env::ObservationSize(e.config()), "out"));
          },
          py::arg("seat"), py::arg("out"), "seat's features into out")
      .def_property_readonly("done", &BreakawayEnv::done, "the trial ended: reset next")
      .def_property_readonly("cycles", &BreakawayEnv::cycles, "cycles of this trial")
      .def_property_readonly("seed", &BreakawayEnv::seed, "the trial's world seed")
      .def(
          "record", [](const BreakawayEnv& e) { return TrialRecordDict(e.record()); },
          "the trial's record (complete once done)")
      .def("slot", &BreakawayEnv::slot, py::arg("seat"), "the player slot of seat")
      .def(
          "world",
          [](const BreakawayEnv& e) {
            return PyWorld{e.config().params, e.world()};
          },
          "a copy of the world (imbbop.World)");

  py::class_<VectorEnv>(m, "_VectorEnv", "N breakaways stepped per call (C++ core)")
      .def(py::init<const EnvConfig&, int>(), py::arg("config"), py::arg("n"))
      .def(
          "reset",
          [](VectorEnv& v, std::uint64_t seed, F64 obs) {
            const EnvConfig& c = v.env(0).config();
            const auto n = static_cast<py::ssize_t>(v.size()) *
                           static_cast<py::ssize_t>(c.learners.size()) * env::ObservationSize(c);
            std::span<double> o = Span(obs, n, "obs");
            py::gil_scoped_release unlocked;
            v.Reset(seed, o);
          },
          py::arg("seed"), py::arg("obs"), "resets all from seed; fills obs")
      .def(
          "step",
          [](VectorEnv& v, F64 actions, F64 obs, F64 rewards, U8 terminated, U8 truncated,
             I64 cycles) {
            const EnvConfig& c = v.env(0).config();
            const auto n = static_cast<py::ssize_t>(v.size());
            const auto l = static_cast<py::ssize_t>(c.learners.size());
            if (actions.size() != n * l * env::kActionWidth) {
              throw py::value_error("actions must have " +
                                    std::to_string(n * l * env::kActionWidth) +
                                    " numbers (3 per learner per environment), not " +
                                    std::to_string(actions.size()));
            }
            std::span<const double> a(actions.data(), static_cast<std::size_t>(actions.size()));
            std::span<double> o = Span(obs, n * l * env::ObservationSize(c), "obs");
            std::span<double> r = Span(rewards, n * l, "rewards");
            std::span<std::uint8_t> te = Span(terminated, n, "terminated");
            std::span<std::uint8_t> tr = Span(truncated, n, "truncated");
            std::span<std::int64_t> cy = Span(cycles, n, "cycles");
            py::gil_scoped_release unlocked;
            v.Step(a, o, r, te, tr);
            for (int i = 0; i < v.size(); ++i) cy[i] = v.env(i).cycles();
          },
          py::arg("actions"), py::arg("obs"), py::arg("rewards"), py::arg("terminated"),
          py::arg("truncated"), py::arg("cycles"),
          "one step of all (next-step autoreset); fills the buffers (cycles: each trial's)")
      .def_property_readonly("size", &VectorEnv::size, "the number of environments")
      .def(
          "record",
          [](const VectorEnv& v, int i) { return TrialRecordDict(v.env(Index(v, i)).record()); },
          py::arg("i"), "environment i's trial record")
      .def(
          "cycles", [](const VectorEnv& v, int i) { return v.env(Index(v, i)).cycles(); },
          py::arg("i"), "environment i's cycles in its trial")
      .def(
          "world",
          [](const VectorEnv& v, int i) {
            return PyWorld{v.env(Index(v, i)).config().params, v.env(Index(v, i)).world()};
          },
          py::arg("i"), "a copy of environment i's world");
}

}  // namespace imbbop::python

// Conversions between imbbop's values and Python's, shared by the binding files.
#pragma once

#include <string>
#include <string_view>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/world.h"

namespace imbbop::experiment {
struct TrialRecord;
}

namespace imbbop::python {

// imbbop.World: a world with the parameters it steps with (bind_sim.cc binds it; the
// environments hand out copies of theirs).
struct PyWorld {
  Params params;
  World world;
};

// A JSON value (ordered or not) as the Python object json.loads would give (dict keys in
// order; null as None).
pybind11::object ToPython(const nlohmann::ordered_json& j);
pybind11::object ToPython(const nlohmann::json& j);

// A position or velocity given as any 2-sequence of numbers (tuple, list, numpy array); throws
// ValueError naming what (e.g. "ball") when it is not two finite numbers.
Vec2 ToVec2(pybind11::handle h, std::string_view what);
// (x, y) as a tuple of floats.
pybind11::tuple FromVec2(Vec2 v);

// A breakaway trial's record (experiment::TrialRecord) as a dict: the --trials columns by name,
// cause and outcome by name (units m, m/cycle, cycles).
pybind11::dict TrialRecordDict(const experiment::TrialRecord& r);

// "left" / "right" (also "l" / "r") as a Side; throws ValueError otherwise.
Side ToSide(std::string_view s);
// "left", "right" or "neutral".
std::string_view SideName(Side s);

}  // namespace imbbop::python

#include "convert.h"

#include "imbbop/experiment/breakaway.h"

#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace imbbop::python {
namespace {

template <class J>
py::object Convert(const J& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(Convert(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = Convert(it.value());
      return d;
    }
    default:
      return py::none();
  }
}

}  // namespace

py::object ToPython(const nlohmann::ordered_json& j) {
  return Convert(j);
}
py::object ToPython(const nlohmann::json& j) {
  return Convert(j);
}

Vec2 ToVec2(py::handle h, std::string_view what) {
  const std::string name(what);
  if (!py::isinstance<py::sequence>(h) && !py::hasattr(h, "__len__")) {
    throw py::value_error(name + " must be two numbers (x, y)");
  }
  py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  if (py::len(s) != 2) throw py::value_error(name + " must be two numbers (x, y)");
  double v[2];
  for (int i = 0; i < 2; ++i) {
    try {
      v[i] = py::cast<double>(s[static_cast<size_t>(i)]);
    } catch (const py::cast_error&) {
      throw py::value_error(name + " must be two numbers (x, y)");
    }
    if (!std::isfinite(v[i])) throw py::value_error(name + " must be finite");
  }
  return {v[0], v[1]};
}

py::tuple FromVec2(Vec2 v) {
  return py::make_tuple(v.x, v.y);
}

Side ToSide(std::string_view s) {
  if (s == "left" || s == "l") return Side::kLeft;
  if (s == "right" || s == "r") return Side::kRight;
  throw py::value_error("side must be \"left\" or \"right\", not \"" + std::string(s) + "\"");
}

std::string_view SideName(Side s) {
  return s == Side::kLeft ? "left" : s == Side::kRight ? "right" : "neutral";
}

py::dict TrialRecordDict(const experiment::TrialRecord& r) {
  py::dict d;
  d["cell"] = r.cell;
  d["shard"] = r.shard;
  d["index"] = r.index;
  d["seed"] = r.seed;
  d["start_time"] = r.start_time;
  d["start_x"] = r.start_x;
  d["start_y"] = r.start_y;
  d["cause"] = std::string(experiment::CauseName(r.cause));
  d["outcome"] = std::string(experiment::OutcomeName(experiment::OutcomeOf(r.cause)));
  d["cycles"] = r.cycles;
  d["shot"] = r.shot;
  d["decision_cycle"] = r.decision_cycle;
  d["decision_distance"] = r.decision_distance;
  d["shot_margin"] = r.shot_margin;
  d["cycles_to_steal"] = r.cycles_to_steal;
  d["model_shot_speed"] = r.model_shot_speed;
  d["model_kicks"] = r.model_kicks;
  d["shot_speed"] = r.shot_speed;
  d["kicks"] = r.kicks;
  d["goalie_x"] = r.goalie_x;
  d["goalie_y"] = r.goalie_y;
  return d;
}

}  // namespace imbbop::python

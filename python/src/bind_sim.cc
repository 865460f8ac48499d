// Params, World and its step, commands, the trainer and play modes as Python classes.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/eval.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/commands.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace py = pybind11;

namespace imbbop::python {
namespace {

// A World with the parameters it steps with.
std::string_view CheckName(ParamCheck c) {
  switch (c) {
    case ParamCheck::kAny:
      return "any";
    case ParamCheck::kPositive:
      return "positive";
    case ParamCheck::kNonNegative:
      return "non_negative";
    case ParamCheck::kUnitInterval:
      return "unit_interval";
    case ParamCheck::kInteger:
      return "integer";
    case ParamCheck::kBool:
      return "bool";
  }
  return "any";
}

// name without an optional "server::" prefix
std::string_view Bare(std::string_view name) {
  constexpr std::string_view kPrefix = "server::";
  if (name.substr(0, kPrefix.size()) == kPrefix) name.remove_prefix(kPrefix.size());
  return name;
}

const ParamInfo& FindParam(std::string_view name) {
  const ParamInfo* info = Params::Find(Bare(name));
  if (info == nullptr) throw py::key_error("unknown parameter '" + std::string(name) + "'");
  return *info;
}

double FiniteValue(std::string_view name, double v) {
  if (!std::isfinite(v)) {
    throw py::value_error(std::string(name) + " = " + std::to_string(v) + ": must be finite");
  }
  return v;
}

double Finite(std::string_view what, double v) {
  if (!std::isfinite(v)) throw py::value_error(std::string(what) + " must be finite");
  return v;
}

py::dict ParamsDict(const Params& p) {
  py::dict d;
  for (const ParamInfo& info : Params::Table()) d[py::str(std::string(info.name))] = p.*info.member;
  return d;
}

bool SameParams(const Params& a, const Params& b) {
  for (const ParamInfo& info : Params::Table()) {
    if (!(a.*info.member == b.*info.member)) return false;
  }
  return a.noise_model == b.noise_model && a.omni_dash == b.omni_dash && a.other == b.other;
}

// Params.from_server_conf: a path, or server.conf text when it holds a newline or '='
Params FromServerConf(py::object source, std::optional<Params> base) {
  Params p = base ? *base : Params::Rcss19();
  const Params start = p;
  std::vector<std::string> warnings;
  std::string text = py::str(source);
  const bool is_path = py::hasattr(source, "__fspath__") || (text.find('\n') == std::string::npos &&
                                                             text.find('=') == std::string::npos);
  try {
    if (is_path) {
      if (py::hasattr(source, "__fspath__")) text = py::str(source.attr("__fspath__")());
      io::ApplyConfFile(text, p, warnings);
    } else {
      io::ApplyConfText(text, "<text>", p, warnings);
    }
  } catch (const io::ConfError& e) {
    throw py::value_error(e.what());
  }
  for (std::string& w : io::UnsimulatedWarnings(p, start)) warnings.push_back(std::move(w));
  if (!warnings.empty()) {
    py::module_ warn = py::module_::import("warnings");
    for (const std::string& w : warnings) {
      warn.attr("warn")(w, py::handle(PyExc_UserWarning), 2);
    }
  }
  return p;
}

// --- slots, sides, modes ----------------------------------------------------------------------

int CheckedUnum(int unum) {
  if (unum < 1 || unum > kTeamSize) {
    throw py::value_error("unum must be in 1..11, not " + std::to_string(unum));
  }
  return unum;
}

int SlotFrom(std::string_view side, int unum) {
  return SlotOf(ToSide(side), CheckedUnum(unum));
}

// a commands-dict key: a slot 0..21 or (side, unum)
int SlotKey(py::handle key) {
  if (py::isinstance<py::tuple>(key) || py::isinstance<py::list>(key)) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(key);
    if (py::len(s) != 2) throw py::value_error("a player is (side, unum) or a slot 0..21");
    try {
      return SlotFrom(py::cast<std::string>(s[0]), py::cast<int>(s[1]));
    } catch (const py::cast_error&) {
      throw py::value_error("a player is (side, unum) or a slot 0..21");
    }
  }
  if (py::isinstance<py::int_>(key) && !py::isinstance<py::bool_>(key)) {
    const long slot = py::cast<long>(key);
    if (slot < 0 || slot >= kMaxPlayers) {
      throw py::value_error("unknown slot " + std::to_string(slot) + ": slots are 0..21");
    }
    return static_cast<int>(slot);
  }
  throw py::value_error("a player is (side, unum) or a slot 0..21, not " +
                        std::string(py::str(py::repr(key))));
}

PlayMode ModeFrom(std::string_view name) {
  const std::optional<PlayMode> m = ParsePlayMode(name);
  if (!m) throw py::value_error("unknown play mode '" + std::string(name) + "'");
  return *m;
}

py::object SideOrNone(Side s) {
  if (s == Side::kNeutral) return py::none();
  return py::str(std::string(SideName(s)));
}

std::string_view ViewWidthName(ViewWidth w) {
  return w == ViewWidth::kNarrow ? "narrow" : w == ViewWidth::kWide ? "wide" : "normal";
}

py::dict PlayerDict(const Player& p, int slot) {
  py::dict d;
  d["slot"] = slot;
  d["side"] = std::string(SideName(SideOfSlot(slot)));
  d["unum"] = UnumOfSlot(slot);
  d["enabled"] = p.enabled;
  d["goalie"] = p.goalie;
  d["pos"] = FromVec2(p.pos);
  d["vel"] = FromVec2(p.vel);
  d["accel"] = FromVec2(p.accel);
  d["body"] = p.body;
  d["neck"] = p.neck;
  d["stamina"] = p.stamina;
  d["effort"] = p.effort;
  d["recovery"] = p.recovery;
  d["capacity"] = p.capacity;
  d["catch_ban"] = p.catch_ban;
  d["goalie_moves"] = p.goalie_moves;
  d["tackle_cycles"] = p.tackle_cycles;
  d["foul_cycles"] = p.foul_cycles;
  d["yellow_card"] = p.yellow_card;
  d["red_card"] = p.red_card;
  d["foul_count"] = p.foul_count;
  d["view_width"] = std::string(ViewWidthName(p.view_width));
  d["view_high"] = p.view_high;
  d["synch_see"] = p.synch_see;
  py::dict counts;
  counts["kick"] = p.counts.kick;
  counts["dash"] = p.counts.dash;
  counts["turn"] = p.counts.turn;
  counts["catch"] = p.counts.catch_;
  counts["move"] = p.counts.move;
  counts["turn_neck"] = p.counts.turn_neck;
  counts["change_view"] = p.counts.change_view;
  counts["tackle"] = p.counts.tackle;
  d["counts"] = counts;
  return d;
}

py::dict EventsDict(const Events& e) {
  py::dict d;
  d["mode_before"] = std::string(PlayModeName(e.mode_before));
  d["mode_after"] = std::string(PlayModeName(e.mode_after));
  d["goal"] = SideOrNone(e.goal);
  d["caught"] = e.caught;
  d["out_of_play"] = e.out_of_play;
  d["ball_hit_post"] = e.ball_hit_post;
  return d;
}

// --- commands ---------------------------------------------------------------------------------

double Number(py::handle h, const std::string& what) {
  if (py::isinstance<py::str>(h)) throw py::value_error(what + " must be a number");
  double v = 0.0;
  try {
    v = py::cast<double>(h);
  } catch (const py::cast_error&) {
    throw py::value_error(what + " must be a number");
  }
  if (!std::isfinite(v)) throw py::value_error(what + " must be finite");
  return v;
}

// adds one command tuple to pc; throws ValueError (one line) for a malformed one
void AddCommand(py::handle h, PlayerCommands& pc, bool& body_set) {
  if (!py::isinstance<py::tuple>(h) && !py::isinstance<py::list>(h)) {
    throw py::value_error("a command is a tuple such as (\"dash\", 100), not " +
                          std::string(py::str(py::repr(h))));
  }
  py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  const std::size_t n = py::len(s);
  if (n == 0 || !py::isinstance<py::str>(s[0])) {
    throw py::value_error("a command starts with its name, e.g. (\"dash\", 100)");
  }
  const std::string name = py::cast<std::string>(s[0]);
  const std::size_t args = n - 1;
  const auto arity = [&](std::size_t lo, std::size_t hi, const char* usage) {
    if (args < lo || args > hi) {
      throw py::value_error("command " + name + " takes " + usage + ", got " +
                            std::to_string(args) + " argument" + (args == 1 ? "" : "s"));
    }
  };
  const auto num = [&](std::size_t i, const char* what) { return Number(s[i], name + " " + what); };
  const auto body = [&](BodyCommand c) {
    if (body_set) throw py::value_error("at most one body command per player and cycle");
    body_set = true;
    pc.body = c;
  };
  if (name == "dash") {
    arity(1, 2, "(power[, dir])");
    body(BodyCommand::Dash(num(1, "power"), args > 1 ? num(2, "dir") : 0.0));
  } else if (name == "turn") {
    arity(1, 1, "(moment)");
    body(BodyCommand::Turn(num(1, "moment")));
  } else if (name == "kick") {
    arity(2, 2, "(power, dir)");
    body(BodyCommand::Kick(num(1, "power"), num(2, "dir")));
  } else if (name == "catch") {
    arity(1, 1, "(dir)");
    body(BodyCommand::Catch(num(1, "dir")));
  } else if (name == "move") {
    arity(2, 2, "(x, y)");
    body(BodyCommand::Move(num(1, "x"), num(2, "y")));
  } else if (name == "tackle") {
    arity(1, 2, "(power[, foul])");
    bool foul = false;
    if (args > 1) {
      if (!py::isinstance<py::bool_>(s[2])) throw py::value_error("tackle foul must be a bool");
      foul = py::cast<bool>(s[2]);
    }
    body(BodyCommand::Tackle(num(1, "power"), foul));
  } else if (name == "turn_neck") {
    arity(1, 1, "(moment)");
    if (pc.turn_neck) throw py::value_error("at most one turn_neck per player and cycle");
    pc.turn_neck = true;
    pc.neck_moment = num(1, "moment");
  } else if (name == "change_view") {
    arity(1, 2, "(width[, quality])");
    const std::string w = py::str(s[1]);
    if (w == "narrow") {
      pc.view_width = ViewWidth::kNarrow;
    } else if (w == "normal") {
      pc.view_width = ViewWidth::kNormal;
    } else if (w == "wide") {
      pc.view_width = ViewWidth::kWide;
    } else {
      throw py::value_error("change_view width must be narrow, normal or wide, not '" + w + "'");
    }
    pc.view_quality = 0;
    if (args > 1) {
      const std::string q = py::str(s[2]);
      if (q == "high") {
        pc.view_quality = 1;
      } else if (q == "low") {
        pc.view_quality = -1;
      } else {
        throw py::value_error("change_view quality must be high or low, not '" + q + "'");
      }
    }
    pc.change_view = true;
  } else {
    throw py::value_error("unknown command '" + name +
                          "' (dash, turn, kick, catch, move, tackle, turn_neck, change_view)");
  }
}

// {(side, unum) or slot: command tuple, or a list of them} as a cycle's Commands
Commands ParseCommands(const py::dict& d, const World& world) {
  Commands cmds{};
  std::array<bool, kMaxPlayers> seen{};
  for (auto [key, value] : d) {
    const int slot = SlotKey(key);
    if (seen[static_cast<std::size_t>(slot)]) {
      throw py::value_error("player slot " + std::to_string(slot) + " is given twice");
    }
    seen[static_cast<std::size_t>(slot)] = true;
    if (!world.players[static_cast<std::size_t>(slot)].enabled) {
      throw py::value_error("no player " + std::string(SideName(SideOfSlot(slot))) + " " +
                            std::to_string(UnumOfSlot(slot)) + " in the world");
    }
    PlayerCommands& pc = cmds[static_cast<std::size_t>(slot)];
    bool body_set = false;
    if (py::isinstance<py::list>(value)) {
      for (py::handle c : value) AddCommand(c, pc, body_set);
    } else {
      AddCommand(value, pc, body_set);
    }
  }
  return cmds;
}

const Player& EnabledPlayer(const PyWorld& w, int slot) {
  const Player& p = w.world.players[static_cast<std::size_t>(slot)];
  if (!p.enabled) {
    throw py::value_error("no player " + std::string(SideName(SideOfSlot(slot))) + " " +
                          std::to_string(UnumOfSlot(slot)) + " in the world");
  }
  return p;
}

}  // namespace

void BindSim(py::module_& m) {
  py::class_<Params> params(m, "Params",
                            "Simulator parameters by rcssserver's names (units in info(name))");
  params.def(py::init([] { return Params::Rcss19(); }), "rcssserver 19's defaults (profile rcss19)")
      .def_static("profile_names", &Params::ProfileNames,
                  "The profile names Params.profile accepts")
      .def_static(
          "names",
          [] {
            std::vector<std::string> out;
            for (const ParamInfo& i : Params::Table()) out.emplace_back(i.name);
            return out;
          },
          "Every parameter's name, in declaration order")
      .def_static("from_server_conf", &FromServerConf, py::arg("source"),
                  py::arg("base") = py::none(),
                  "base (default rcss19) with a server.conf path or text applied over it")
      .def("__getitem__",
           [](const Params& p, const std::string& name) { return p.*FindParam(name).member; })
      .def("__setitem__",
           [](Params& p, const std::string& name, double v) {
             const ParamInfo& info = FindParam(name);
             p.*info.member = FiniteValue(info.name, v);
           })
      .def("__contains__",
           [](const Params&, const std::string& name) {
             return Params::Find(Bare(name)) != nullptr;
           })
      .def("__iter__", [](const Params& p) { return py::iter(ParamsDict(p)); })
      .def("__len__", [](const Params&) { return Params::Table().size(); })
      .def("to_dict", &ParamsDict, "Every parameter's value by name")
      .def(
          "info",
          [](const Params& p, const std::string& name) {
            const ParamInfo& info = FindParam(name);
            py::dict d;
            d["name"] = std::string(info.name);
            d["value"] = p.*info.member;
            d["rcss19_default"] = info.rcss19_default;
            d["doc"] = std::string(info.doc);
            d["check"] = std::string(CheckName(info.check));
            d["check_text"] = std::string(DescribeCheck(info.check));
            const std::string_view why = UnsimulatedReason(info.name);
            d["unsimulated"] = why.empty() ? py::object(py::none()) : py::str(std::string(why));
            return d;
          },
          py::arg("name"),
          "One parameter: name, value, rcss19_default, doc (unit, meaning), check, unsimulated")
      .def("validate", &Params::Validate, "Raises ValueError naming the first bad value")
      .def(
          "apply_option",
          [](Params& p, const std::string& key, const std::string& value) {
            std::string k = key.find("::") == std::string::npos ? "server::" + key : key;
            std::vector<std::string> unknown;
            try {
              io::ApplyOption(k, value, "apply_option", p, unknown);
            } catch (const io::ConfError& e) {
              throw py::value_error(e.what());
            }
            if (!unknown.empty()) throw py::key_error("unknown parameter '" + key + "'");
          },
          py::arg("key"), py::arg("value"),
          "Sets key (server::/player:: prefix optional) from its server.conf text, checked")
      .def("to_server_conf", &io::FormatServerConf, "The parameters in server.conf syntax")
      .def(py::pickle(
          [](const Params& p) {
            py::list other;
            for (const auto& [k, v] : p.other) other.append(py::make_tuple(k, v));
            return py::make_tuple(ParamsDict(p), p.noise_model == NoiseModel::kPolar, p.omni_dash,
                                  p.profile, other);
          },
          [](const py::tuple& t) {
            if (py::len(t) != 5) throw py::value_error("bad Params state");
            Params p = Params::Rcss19();
            for (auto [k, v] : py::cast<py::dict>(t[0])) {
              p.*FindParam(py::cast<std::string>(k)).member = py::cast<double>(v);
            }
            p.noise_model = py::cast<bool>(t[1]) ? NoiseModel::kPolar : NoiseModel::kPerComponent;
            p.omni_dash = py::cast<bool>(t[2]);
            p.profile = py::cast<std::string>(t[3]);
            p.other = py::cast<std::vector<std::pair<std::string, std::string>>>(t[4]);
            return p;
          }))
      .def(
          "copy", [](const Params& p) { return p; }, "A copy")
      .def("__copy__", [](const Params& p) { return p; })
      .def(
          "__deepcopy__", [](const Params& p, py::dict) { return p; }, py::arg("memo"))
      .def("__eq__", [](const Params& a, const Params& b) { return SameParams(a, b); })
      .def("__repr__",
           [](const Params& p) {
             int changed = 0;
             const Params base = Params::Profile(p.profile == "era1999" ? "era1999" : "rcss19");
             for (const ParamInfo& info : Params::Table()) {
               if (!(p.*info.member == base.*info.member)) ++changed;
             }
             return "Params(profile='" + p.profile + "', " + std::to_string(changed) + " changed)";
           })
      .def_property(
          "noise_model",
          [](const Params& p) {
            return std::string(p.noise_model == NoiseModel::kPolar ? "polar" : "per_component");
          },
          [](Params& p, const std::string& s) {
            if (s == "polar") {
              p.noise_model = NoiseModel::kPolar;
            } else if (s == "per_component") {
              p.noise_model = NoiseModel::kPerComponent;
            } else {
              throw py::value_error("noise_model must be polar or per_component, not '" + s + "'");
            }
          },
          "Movement noise: polar (rcssserver >= 8) or per_component (1999)")
      .def_readwrite("omni_dash", &Params::omni_dash,
                     "Dashes take a direction (false: along the body only, 1999)")
      .def_property_readonly(
          "other",
          [](const Params& p) {
            py::dict d;
            for (const auto& [k, v] : p.other) d[py::str(k)] = v;
            return d;
          },
          "Kept rcssserver keys the simulator does not use, as read")
      .def("kickable_area", &Params::kickable_area, "m, player_size + ball_size + kickable_margin")
      .def("half_time_cycles", &Params::half_time_cycles, "cycles of a normal half")
      .def("extra_half_time_cycles", &Params::extra_half_time_cycles, "cycles of an extra half");

  // Params.profile(name) on the class, the profile's name on an instance
  {
    py::dict ns;
    ns["__builtins__"] = py::module_::import("builtins");
    py::exec(R"(
class _ProfileAttr:
    """Params.profile(name): the profile called name; params.profile: the profile it started from"""
    def __init__(self, fget, fset, make):
        self._fget, self._fset, self._make = fget, fset, make
        self.__doc__ = make.__doc__
    def __get__(self, obj, cls=None):
        return self._make if obj is None else self._fget(obj)
    def __set__(self, obj, value):
        self._fset(obj, value)
)",
             ns);
    py::cpp_function fget([](const Params& p) { return p.profile; });
    py::cpp_function fset([](Params& p, const std::string& s) { p.profile = s; });
    py::cpp_function make([](const std::string& name) { return Params::Profile(name); },
                          py::arg("name"), "The profile called name (rcss19 or era1999)");
    py::setattr(params, "profile", ns["_ProfileAttr"](fget, fset, make));
  }

#define IMBBOP_PY_PARAM(name, def, check, doc)       \
  params.def_property(                               \
      #name, [](const Params& p) { return p.name; }, \
      [](Params& p, double v) { p.name = FiniteValue(#name, v); }, doc);
  IMBBOP_SERVER_PARAMS(IMBBOP_PY_PARAM)
#undef IMBBOP_PY_PARAM

  m.def(
      "play_mode_names",
      [] {
        std::vector<std::string> out;
        for (int i = 0; i < static_cast<int>(PlayMode::kCount); ++i) {
          out.emplace_back(PlayModeName(static_cast<PlayMode>(i)));
        }
        return out;
      },
      "rcssserver's names of every play mode");
  m.def(
      "player_slot", [](const std::string& side, int unum) { return SlotFrom(side, unum); },
      py::arg("side"), py::arg("unum"), "The slot (0..21) of side's player unum (1..11)");

  py::class_<PyWorld>(m, "World", "The simulated world with the Params it steps with")
      .def(py::init([](const Params& p, std::uint64_t seed) {
             p.Validate();
             return PyWorld{p, MakeWorld(p, seed)};
           }),
           py::arg("params"), py::arg("seed") = 0,
           "An empty world at time 0, before kick-off, its generator seeded with seed")
      .def_property_readonly(
          "params", [](const PyWorld& w) { return w.params; }, "A copy of the parameters")
      .def(
          "add_player",
          [](PyWorld& w, const std::string& side, int unum, py::object pos, double body,
             bool goalie) {
            const Side s = ToSide(side);
            CheckedUnum(unum);
            const Vec2 p = ToVec2(pos, "pos");
            AddPlayer(w.params, w.world, s, unum, goalie, p, Finite("body", body));
            return SlotOf(s, unum);
          },
          py::arg("side"), py::arg("unum"), py::arg("pos"), py::arg("body") = 0.0,
          py::arg("goalie") = false,
          "Enables side's player unum at pos (m) facing body (deg); returns its slot")
      .def_property_readonly(
          "time", [](const PyWorld& w) { return w.world.time; }, "cycles, the server's clock")
      .def_property_readonly(
          "stoppage_time", [](const PyWorld& w) { return w.world.stoppage_time; },
          "cycles since the clock last moved")
      .def_property_readonly(
          "play_mode",
          [](const PyWorld& w) { return std::string(PlayModeName(w.world.play_mode)); },
          "rcssserver's name of the play mode")
      .def_property_readonly(
          "kick_off_side",
          [](const PyWorld& w) { return std::string(SideName(w.world.kick_off_side)); },
          "The side that takes the next set play")
      .def_property_readonly(
          "score",
          [](const PyWorld& w) { return py::make_tuple(w.world.score[0], w.world.score[1]); },
          "(left, right) goals")
      .def_property_readonly(
          "ball",
          [](const PyWorld& w) {
            py::dict d;
            d["pos"] = FromVec2(w.world.ball.pos);
            d["vel"] = FromVec2(w.world.ball.vel);
            return d;
          },
          "The ball: pos (m) and vel (m/cycle)")
      .def_property_readonly(
          "ball_catcher",
          [](const PyWorld& w) {
            return w.world.ball_catcher < 0 ? py::object(py::none())
                                            : py::object(py::int_(w.world.ball_catcher));
          },
          "Slot of the goalie holding the ball, or None")
      .def(
          "player",
          [](const PyWorld& w, const std::string& side, int unum) {
            const int slot = SlotFrom(side, unum);
            return PlayerDict(w.world.players[static_cast<std::size_t>(slot)], slot);
          },
          py::arg("side"), py::arg("unum"),
          "side's player unum as a dict (pos m, vel m/cycle, body deg, stamina, ...)")
      .def(
          "players",
          [](const PyWorld& w) {
            py::list l;
            for (int slot = 0; slot < kMaxPlayers; ++slot) {
              const Player& p = w.world.players[static_cast<std::size_t>(slot)];
              if (p.enabled) l.append(PlayerDict(p, slot));
            }
            return l;
          },
          "Every enabled player's dict, by slot")
      .def(
          "kickable",
          [](const PyWorld& w, const std::string& side, int unum) {
            const int slot = SlotFrom(side, unum);
            return w.world.players[static_cast<std::size_t>(slot)].enabled &&
                   Kickable(w.params, w.world, slot);
          },
          py::arg("side"), py::arg("unum"), "Whether the player can kick the ball now")
      .def(
          "hash", [](const PyWorld& w) { return Hash(w.world); },
          "A 64-bit hash of every bit of the state")
      .def(
          "copy", [](const PyWorld& w) { return w; }, "A copy (the generator too)")
      .def("__copy__", [](const PyWorld& w) { return w; })
      .def(
          "__deepcopy__", [](const PyWorld& w, py::dict) { return w; }, py::arg("memo"))
      .def(
          "move_ball",
          [](PyWorld& w, py::object pos, py::object vel) {
            const Vec2 p = ToVec2(pos, "pos");
            const Vec2 v = vel.is_none() ? Vec2{} : ToVec2(vel, "vel");
            TrainerMoveBall(w.world, p, v);
          },
          py::arg("pos"), py::arg("vel") = py::none(),
          "The trainer moves the ball to pos (m) with vel (m/cycle)")
      .def(
          "move_player",
          [](PyWorld& w, const std::string& side, int unum, py::object pos,
             std::optional<double> body, py::object vel) {
            const int slot = SlotFrom(side, unum);
            EnabledPlayer(w, slot);
            const Vec2 p = ToVec2(pos, "pos");
            double b = 0.0;
            if (body) b = Finite("body", *body);
            Vec2 v;
            if (!vel.is_none()) v = ToVec2(vel, "vel");
            TrainerMovePlayer(w.params, w.world, slot, p, body ? &b : nullptr,
                              vel.is_none() ? nullptr : &v);
          },
          py::arg("side"), py::arg("unum"), py::arg("pos"), py::arg("body") = py::none(),
          py::arg("vel") = py::none(),
          "The trainer moves a player to pos (m), body (deg) and vel (m/cycle) if given")
      .def(
          "change_mode",
          [](PyWorld& w, const std::string& name) {
            TrainerChangeMode(w.params, w.world, ModeFrom(name));
          },
          py::arg("mode"), "The trainer's (change_mode MODE), by rcssserver's mode name")
      .def(
          "recover", [](PyWorld& w) { TrainerRecover(w.params, w.world); },
          "The trainer's (recover): stamina, recovery, effort and capacity restored")
      .def(
          "start", [](PyWorld& w) { TrainerStart(w.params, w.world); },
          "The trainer's (start): the kick-off of a half on its first cycle")
      .def(
          "step",
          [](PyWorld& w, std::optional<py::dict> commands) {
            if (!commands) return EventsDict(Step(w.params, w.world));
            const Commands cmds = ParseCommands(*commands, w.world);
            return EventsDict(Step(w.params, w.world, cmds));
          },
          py::arg("commands") = py::none(),
          "One cycle; commands {(side, unum) or slot: (\"dash\", power, dir) ...}; the events");
}

}  // namespace imbbop::python

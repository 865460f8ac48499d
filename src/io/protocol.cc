#include "imbbop/io/protocol.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/core.h>

#include "imbbop/io/escape.h"
#include "imbbop/io/limits.h"

namespace imbbop::io {
namespace {

// A tiny s-expression reader: atoms and nested lists.
struct Node {
  std::string atom;  // empty for a list
  std::vector<Node> list;
  bool is_list = false;
};

class Reader {
 public:
  explicit Reader(std::string_view text) : s_(text) {}

  bool AtEnd() {
    SkipSpace();
    return i_ >= s_.size();
  }

  // depth: the number of lists around the node (0 at the top); bounded by kMaxCommandDepth so
  // that the recursion cannot overflow the stack
  Node Read(int depth = 0) {
    SkipSpace();
    if (i_ >= s_.size()) throw ProtocolError("unexpected end of command");
    if (s_[i_] == ')') throw ProtocolError("unbalanced ')'");
    if (s_[i_] == '(') {
      if (depth >= limits::kMaxCommandDepth) {
        throw ProtocolError(
            fmt::format("command nested deeper than {} levels", limits::kMaxCommandDepth));
      }
      ++i_;
      Node n;
      n.is_list = true;
      for (;;) {
        SkipSpace();
        if (i_ >= s_.size()) throw ProtocolError("missing ')'");
        if (s_[i_] == ')') {
          ++i_;
          return n;
        }
        n.list.push_back(Read(depth + 1));
      }
    }
    Node n;
    if (s_[i_] == '"') {
      const std::size_t end = s_.find('"', i_ + 1);
      if (end == std::string_view::npos) throw ProtocolError("unterminated string");
      n.atom = std::string(s_.substr(i_, end + 1 - i_));
      i_ = end + 1;
      return n;
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && s_[i_] != '(' && s_[i_] != ')' && !IsSpace(s_[i_])) ++i_;
    n.atom = std::string(s_.substr(start, i_ - start));
    return n;
  }

 private:
  static bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0';
  }
  void SkipSpace() {
    while (i_ < s_.size() && IsSpace(s_[i_])) ++i_;
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

double Number(const Node& n, std::string_view what) {
  if (n.is_list) throw ProtocolError(fmt::format("{}: expected a number, got a list", what));
  double v = 0.0;
  const char* b = n.atom.data();
  const char* e = b + n.atom.size();
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) {
    throw ProtocolError(fmt::format("{}: '{}' is not a finite number", what, Escaped(n.atom)));
  }
  return v;
}

void Arity(const Node& n, std::size_t lo, std::size_t hi, std::string_view name) {
  const std::size_t args = n.list.size() - 1;
  if (args < lo || args > hi) {
    throw ProtocolError(
        lo == hi ? fmt::format("({}) takes {} argument(s), got {}", name, lo, args)
                 : fmt::format("({}) takes {} to {} arguments, got {}", name, lo, hi, args));
  }
}

}  // namespace

std::vector<ClientCommand> ParsePlayerCommands(std::string_view text) {
  std::vector<ClientCommand> out;
  Reader r(text);
  while (!r.AtEnd()) {
    const Node n = r.Read();
    if (!n.is_list || n.list.empty() || n.list[0].is_list) {
      throw ProtocolError(fmt::format("malformed command '{}'", Escaped(text)));
    }
    ClientCommand c;
    c.name = n.list[0].atom;
    const std::string& nm = c.name;
    auto arg = [&](std::size_t i) { return Number(n.list[i], nm); };
    if (nm == "dash") {
      Arity(n, 1, 2, nm);
      c.kind = ClientCommand::Kind::kBody;
      c.body = BodyCommand::Dash(arg(1), n.list.size() > 2 ? arg(2) : 0.0);
    } else if (nm == "turn") {
      Arity(n, 1, 1, nm);
      c.kind = ClientCommand::Kind::kBody;
      c.body = BodyCommand::Turn(arg(1));
    } else if (nm == "kick") {
      Arity(n, 2, 2, nm);
      c.kind = ClientCommand::Kind::kBody;
      c.body = BodyCommand::Kick(arg(1), arg(2));
    } else if (nm == "catch") {
      Arity(n, 1, 1, nm);
      c.kind = ClientCommand::Kind::kBody;
      c.body = BodyCommand::Catch(arg(1));
    } else if (nm == "move") {
      Arity(n, 2, 2, nm);
      c.kind = ClientCommand::Kind::kBody;
      c.body = BodyCommand::Move(arg(1), arg(2));
    } else if (nm == "tackle") {
      // rcssserver's Player::parseCommand: (tackle POWER) or (tackle POWER FOUL), FOUL one of
      // true, on (an intentional foul), false, off; the server only logs any other word and
      // does not tackle
      Arity(n, 1, 2, nm);
      const double power = arg(1);
      bool foul = false;
      c.kind = ClientCommand::Kind::kBody;
      if (n.list.size() > 2) {
        const Node& f = n.list[2];
        foul = !f.is_list && (f.atom == "true" || f.atom == "on");
        if (!foul && (f.is_list || (f.atom != "false" && f.atom != "off"))) {
          c.kind = ClientCommand::Kind::kIgnored;
        }
      }
      if (c.kind == ClientCommand::Kind::kBody) c.body = BodyCommand::Tackle(power, foul);
    } else if (nm == "turn_neck") {
      Arity(n, 1, 1, nm);
      c.kind = ClientCommand::Kind::kTurnNeck;
      c.neck_moment = arg(1);
    } else if (nm == "change_view") {
      // rcssserver's player command grammar: (change_view WIDTH) or (change_view WIDTH
      // QUALITY), WIDTH narrow|normal|wide, QUALITY high|low; anything else is an
      // illegal_command_form
      Arity(n, 1, 2, nm);
      auto word = [&](std::size_t i) -> const std::string& {
        if (n.list[i].is_list) throw ProtocolError("(change_view) takes words, not lists");
        return n.list[i].atom;
      };
      const std::string& w = word(1);
      c.kind = ClientCommand::Kind::kChangeView;
      if (w == "narrow") {
        c.view_width = ViewWidth::kNarrow;
      } else if (w == "normal") {
        c.view_width = ViewWidth::kNormal;
      } else if (w == "wide") {
        c.view_width = ViewWidth::kWide;
      } else {
        throw ProtocolError(
            fmt::format("(change_view) width '{}' is not narrow, normal or wide", Escaped(w)));
      }
      if (n.list.size() > 2) {
        const std::string& q = word(2);
        if (q != "high" && q != "low") {
          throw ProtocolError(
              fmt::format("(change_view) quality '{}' is not high or low", Escaped(q)));
        }
        c.view_quality = q == "high" ? 1 : -1;
      }
    } else if (nm == "synch_see") {
      Arity(n, 0, 0, nm);
      c.kind = ClientCommand::Kind::kSynchSee;
    } else if (nm == "say" || nm == "done" || nm == "bye" || nm == "sense_body" || nm == "score" ||
               nm == "ear" || nm == "pointto" || nm == "attentionto" || nm == "change_focus" ||
               nm == "clang" || nm == "compression") {
      // no effect in this simulator
      c.kind = ClientCommand::Kind::kIgnored;
    } else {
      throw ProtocolError(fmt::format("unknown player command '{}'", Escaped(nm)));
    }
    out.push_back(std::move(c));
  }
  if (out.empty()) throw ProtocolError("empty command");
  return out;
}

TrainerCommand ParseTrainerCommand(std::string_view text) {
  Reader r(text);
  const Node n = r.Read();
  if (!r.AtEnd()) throw ProtocolError(fmt::format("trailing text after '{}'", Escaped(text)));
  if (!n.is_list || n.list.empty() || n.list[0].is_list) {
    throw ProtocolError(fmt::format("malformed trainer command '{}'", Escaped(text)));
  }
  const std::string& nm = n.list[0].atom;
  TrainerCommand t;
  if (nm == "change_mode") {
    Arity(n, 1, 1, nm);
    const auto mode = ParsePlayMode(n.list[1].atom);
    if (!mode) {
      throw ProtocolError(fmt::format("unknown play mode '{}'", Escaped(n.list[1].atom)));
    }
    t.kind = TrainerCommand::Kind::kChangeMode;
    t.mode = *mode;
    return t;
  }
  if (nm == "move") {
    if (n.list.size() < 4 || !n.list[1].is_list || n.list[1].list.empty()) {
      throw ProtocolError(fmt::format("malformed trainer move '{}'", Escaped(text)));
    }
    const Node& obj = n.list[1];
    const std::size_t nums = n.list.size() - 2;
    // the server takes x y, x y dir, or x y dir vx vy; other counts are illegal
    if (nums != 2 && nums != 3 && nums != 5) {
      throw ProtocolError(fmt::format("trainer move takes 2, 3 or 5 numbers, got {}", nums));
    }
    t.pos = {Number(n.list[2], "move x"), Number(n.list[3], "move y")};
    if (nums >= 3) {
      t.has_body = true;
      t.body = Number(n.list[4], "move direction");
    }
    if (nums == 5) {
      t.has_vel = true;
      t.vel = {Number(n.list[5], "move vx"), Number(n.list[6], "move vy")};
    }
    if (obj.list[0].atom == "ball" && obj.list.size() == 1) {
      t.kind = TrainerCommand::Kind::kMoveBall;
      t.has_body = false;
      return t;
    }
    if (obj.list[0].atom == "player" && obj.list.size() == 3) {
      t.kind = TrainerCommand::Kind::kMovePlayer;
      t.team = obj.list[1].atom;
      if (t.team.size() >= 2 && t.team.front() == '"') t.team = t.team.substr(1, t.team.size() - 2);
      const double u = Number(obj.list[2], "player number");
      if (u < 1 || u > 11 || u != std::floor(u)) {
        throw ProtocolError(fmt::format("player number {} is not 1..11", obj.list[2].atom));
      }
      t.unum = static_cast<int>(u);
      return t;
    }
    throw ProtocolError(fmt::format("trainer move of unknown object in '{}'", Escaped(text)));
  }
  if (nm == "start") {
    t.kind = TrainerCommand::Kind::kStart;
    return t;
  }
  if (nm == "look" || nm == "eye" || nm == "ear" || nm == "recover" || nm == "check_ball" ||
      nm == "team_names" || nm == "say" || nm == "done") {
    t.kind = TrainerCommand::Kind::kIgnored;
    return t;
  }
  throw ProtocolError(fmt::format("unknown trainer command '{}'", Escaped(nm)));
}

}  // namespace imbbop::io

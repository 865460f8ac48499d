// Reading rcssserver game logs into an io::Replay.
//
// The formats, as rcssserver writes them (github.com/rcsoccersim/rcssserver, master of 2024-03,
// commit ce87001; facts read from src/logger.cpp, src/initsenderlogger.cpp, src/initsender.cpp,
// src/dispsender.cpp, src/serializermonitor.cpp, src/serializercommonjson.cpp, src/types.h):
//
// - Log version N >= 2 is written with the monitor serializer of version N - 1 (logger.cpp,
//   Logger::setSenders); the JSON log (game_log_version -1) with the JSON serializer.
// - ULG1 has no header (binary dispinfo_t records); ULG2 and ULG3 start with the four bytes
//   'U' 'L' 'G' and the byte 2 or 3 and are binary; ULG4, ULG5 and ULG6 start with the text line
//   "ULG4", "ULG5", "ULG6" (initsenderlogger.cpp). Version 4 to 6 all use DispSenderLoggerV4
//   (dispsender.cpp) for shows, one text line each:
//     (server_param (name value)...) (player_param (name value)...) (player_type (id N)(...)...)
//     (playmode T name)                        name from PLAYMODE_STRINGS (types.h)
//     (team T left right score_l score_r [pen_score_l pen_miss_l pen_score_r pen_miss_r])
//                                              a name is "null" when empty
//     (msg T board "text")                     text with newlines made spaces, nothing escaped
//   and the show line (serializermonitor.cpp):
//     ULG5 (SerializerMonitorStdv4):
//       (show T ((b) x y vx vy) ((l 1) type state x y vx vy body neck [px py] (v h|l width)
//              (s stamina effort recovery capacity) [(f l|r unum)]
//              (c kick dash turn catch move turn_neck change_view say tackle pointto
//                 attentionto)) ... )
//     ULG6 (SerializerMonitorStdv5): the same plus (fp dist dir) after (v ...) and a twelfth
//       count, change_focus:
//       (show T ((b) x y vx vy) ((l 1) type state x y vx vy body neck [px py] (v h 90)
//              (fp 0 0) (s 8000 1 1 130600) [(f l 2)] (c 0 0 0 0 0 0 0 0 0 0 0 0)) ...)
//     state in hex with 0x ("0x9"; 0 is written "0"), positions and velocities quantised to
//     1e-4, angles to 1e-3 deg, px py only while pointing; all 22 players, in slot order.
// - The JSON log (InitSenderLoggerJSON, DispSenderLoggerJSON, SerializerMonitorJSON,
//   SerializerCommonJSON): one array, "[" on the first line, then one object per line, each
//   line but the last followed by ",", and "]" on the last line:
//     {"version":"19.0.0"}  {"timestamp":"2024-03-25T12:00:00+0900"}
//     {"server_param":{"goal_width":14.02,...}}  (bool parameters as true/false)
//     {"player_param":{...}}  {"player_type":{"id":0,"player_speed_max":1.05,...}}
//     {"playmode":{"time":T[,"stime":S],"mode":"play_on"}}
//     {"team":{"time":T[,"stime":S],"l":{"name":"A"|null,"score":0[,"pen_score":..,
//             "pen_miss":..]},"r":{...}}}
//     {"show":{"time":T[,"stime":S],"ball":{"x":..,"y":..,"vx":..,"vy":..},
//             "players":[{"side":"l","unum":1,"type":0,"state":9,"x":..,"y":..,"vx":..,
//             "vy":..,"body":..,"neck":..[,"px":..,"py":..],"vq":"h","vw":90,"stamina":..,
//             "effort":..,"recovery":..,"capacity":..[,"fside":"l","fnum":2],"kick":0,...,
//             "change_focus":0},...]}}      (state in decimal; no focus point in the log)
//     {"msg":{"time":T[,"stime":S],"board":1,"message":"..."}}  {"team_graphic":{...}}
//   with the final team object before "]" (sendTail).
#include "imbbop/io/rcg_read.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imbbop/io/escape.h"
#include "imbbop/io/input_file.h"
#include "imbbop/io/limits.h"
#include "rcg_show.h"

namespace imbbop::io {
namespace {

using json = nlohmann::json;

// Largest magnitude of a position, velocity or angle, in m, m/cycle or deg.
constexpr double kMaxAbsValue = 1000.0;
// Largest magnitude of a stamina, effort, recovery or capacity value.
constexpr double kMaxAbsStamina = 1e9;
// Largest player type id accepted (rcssserver has 18 types).
constexpr int kMaxPlayerType = 999;
// Most numbers in one (c ...) group (rcssserver writes 11 or 12).
constexpr int kMaxCounts = 16;

std::string FileName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

[[noreturn]] void Fail(const std::string& path, int line, std::string_view what) {
  throw ReplayError(
      fmt::format("{}:{}: {}", Escaped(path, limits::kMaxMessageChars / 2), line, what));
}

[[noreturn]] void FailNoLine(const std::string& path, std::string_view what) {
  throw ReplayError(fmt::format("{}: {}", Escaped(path, limits::kMaxMessageChars / 2), what));
}

std::string Quoted(std::string_view s) {
  return "'" + Escaped(s) + "'";
}

// What a value is, for a message: "a b" ("show: player l 1" "x"), formatted only on failure.
struct What {
  What(std::string_view first) : a(first) {}    // NOLINT: implicit from a name
  What(const std::string& first) : a(first) {}  // NOLINT
  What(const char* first) : a(first) {}         // NOLINT
  What(std::string_view first, std::string_view second) : a(first), b(second) {}
  std::string Str() const { return b.empty() ? std::string(a) : fmt::format("{} {}", a, b); }
  std::string_view a, b;
};

// The replay being built, with the latest play mode and score.
class Builder {
 public:
  Builder(std::string_view text, const std::string& path) : path_(path) {
    if (text.size() > limits::kMaxReplayBytes) {
      FailNoLine(path, fmt::format("larger than {} bytes, not read", limits::kMaxReplayBytes));
    }
    replay_.title = FileName(path);
    replay_.path = path;
  }

  Replay& replay() { return replay_; }
  const std::string& path() const { return path_; }

  void SetMode(std::string_view name, int line) {
    if (name.size() > 64 ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                               "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string_view::npos) {
      Fail(path_, line, fmt::format("play mode {} is not a play mode name", Quoted(name)));
    }
    mode_ = ModeIndex(name, line);
  }

  void SetTeams(std::string_view left, std::string_view right, int score_l, int score_r) {
    replay_.teams = {left == "null" ? std::string() : std::string(left),
                     right == "null" ? std::string() : std::string(right)};
    score_ = {score_l, score_r};
  }

  // A new frame (time set by the caller), or a failure past kMaxReplayFrames.
  ReplayFrame& NewFrame(int line) {
    if (replay_.frames.size() >= limits::kMaxReplayFrames) {
      Fail(path_, line, fmt::format("more than {} shows in the log", limits::kMaxReplayFrames));
    }
    if (mode_ < 0) mode_ = ModeIndex("", line);
    ReplayFrame& f = replay_.frames.emplace_back();
    f.mode = mode_;
    f.score = score_;
    return f;
  }

  Replay Finish() {
    if (replay_.frames.empty()) FailNoLine(path_, "no (show ...) in the log");
    return std::move(replay_);
  }

 private:
  int ModeIndex(std::string_view name, int line) {
    for (std::size_t i = 0; i < replay_.modes.size(); ++i) {
      if (replay_.modes[i] == name) return static_cast<int>(i);
    }
    if (replay_.modes.size() >= limits::kMaxReplayModes) {
      Fail(path_, line, fmt::format("more than {} play mode names", limits::kMaxReplayModes));
    }
    replay_.modes.emplace_back(name);
    return static_cast<int>(replay_.modes.size() - 1);
  }

  std::string path_;
  Replay replay_;
  int mode_ = -1;  // index of the latest play mode, -1 before any
  std::array<int, 2> score_{};
};

// A finite number within bound, or a failure naming what.
double CheckNumber(double v, double bound, const std::string& path, int line, What what) {
  if (!std::isfinite(v) || std::abs(v) > bound) {
    Fail(path, line, fmt::format("{} {} is out of range (beyond {})", what.Str(), v, bound));
  }
  return v + 0.0;
}

double ParseDouble(std::string_view token, double bound, const std::string& path, int line,
                   What what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || ec == std::errc::invalid_argument || end != token.data() + token.size()) {
    Fail(path, line, fmt::format("{} {} is not a number", what.Str(), Quoted(token)));
  }
  if (ec != std::errc() || !std::isfinite(v) || std::abs(v) > bound) {
    Fail(path, line,
         fmt::format("{} {} is out of range (beyond {})", what.Str(), Escaped(token), bound));
  }
  return v + 0.0;  // rcssserver prints "-0"
}

long long ParseInt(std::string_view token, long long lo, long long hi, const std::string& path,
                   int line, What what, int base = 10) {
  long long v = 0;
  std::string_view digits = token;
  if (base == 16 && digits.size() > 2 && digits[0] == '0' &&
      (digits[1] == 'x' || digits[1] == 'X')) {
    digits.remove_prefix(2);
  }
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, base);
  if (digits.empty() || ec == std::errc::invalid_argument || end != digits.data() + digits.size()) {
    Fail(path, line,
         fmt::format("{} {} is not {}", what.Str(), Quoted(token),
                     base == 16 ? "a hexadecimal integer" : "an integer"));
  }
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) {
    Fail(path, line,
         fmt::format("{} {} is out of range ({}..{})", what.Str(), Escaped(token), lo, hi));
  }
  return v;
}

// ---- text logs ---------------------------------------------------------------------------------

// A cursor over one s-expression line; every failure names the line.
class Cursor {
 public:
  Cursor(std::string_view s, std::string_view kind, const std::string& path, int line)
      : s_(s), kind_(kind), path_(path), line_(line) {}

  [[noreturn]] void Truncated() const {
    Fail(path_, line_, fmt::format("truncated {} line", kind_));
  }
  [[noreturn]] void Malformed(std::string_view expected) const {
    const std::size_t end = std::min(s_.size(), i_ + 20);
    Fail(path_, line_,
         fmt::format("malformed {} line at column {}: expected {}, found {}", kind_, i_ + 1,
                     expected, Quoted(s_.substr(i_, end - i_))));
  }

  void SkipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool AtEnd() {
    SkipSpace();
    return i_ >= s_.size();
  }
  bool PeekOpen() {
    if (AtEnd()) Truncated();
    return s_[i_] == '(';
  }
  bool PeekClose() {
    if (AtEnd()) Truncated();
    return s_[i_] == ')';
  }
  void Open() {
    if (!PeekOpen()) Malformed("'('");
    ++i_;
  }
  void Close() {
    if (!PeekClose()) Malformed("')'");
    ++i_;
  }
  std::string_view Atom() {
    if (AtEnd()) Truncated();
    const std::size_t start = i_;
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '\t' && s_[i_] != '(' && s_[i_] != ')') {
      ++i_;
    }
    if (i_ == start) Malformed("a value");
    return s_.substr(start, i_ - start);
  }
  void Word(std::string_view w) {
    const std::size_t at = i_;
    if (Atom() != w) {
      i_ = at;
      SkipSpace();
      Malformed(Quoted(w));
    }
  }
  double Num(double bound, What what) { return ParseDouble(Atom(), bound, path_, line_, what); }
  int Int(int lo, int hi, What what) {
    return static_cast<int>(ParseInt(Atom(), lo, hi, path_, line_, what));
  }
  std::uint32_t Hex32(What what) {
    return static_cast<std::uint32_t>(ParseInt(Atom(), 0, 0xffffffffLL, path_, line_, what, 16));
  }
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::string_view s_;
  std::string_view kind_;
  const std::string& path_;
  int line_;
  std::size_t i_ = 0;
};

// (show T ((b) x y vx vy) ((l 1) ...) ...)
void ParseShowLine(std::string_view s, Builder& b, int line) {
  Cursor c(s, "show", b.path(), line);
  c.Open();
  c.Word("show");
  const int time = c.Int(0, INT_MAX, "show time");
  ReplayFrame& f = b.NewFrame(line);
  f.time = time;
  c.Open();
  c.Open();
  c.Word("b");
  c.Close();
  f.ball.x = c.Num(kMaxAbsValue, "ball x");
  f.ball.y = c.Num(kMaxAbsValue, "ball y");
  f.ball_vel.x = c.Num(kMaxAbsValue, "ball vx");
  f.ball_vel.y = c.Num(kMaxAbsValue, "ball vy");
  c.Close();
  std::array<bool, kMaxPlayers> seen{};
  while (!c.PeekClose()) {
    c.Open();
    c.Open();
    const std::string_view side = c.Atom();
    if (side != "l" && side != "r") {
      Fail(b.path(), line, fmt::format("show: player side {} is not l or r", Quoted(side)));
    }
    const int unum = c.Int(1, kTeamSize, "show: uniform number");
    c.Close();
    const int slot = SlotOf(side == "l" ? Side::kLeft : Side::kRight, unum);
    const std::string who = fmt::format("show: player {} {}", side, unum);
    if (seen[slot]) Fail(b.path(), line, What(who, "appears twice").Str());
    seen[slot] = true;
    ReplayPlayer& p = f.players[slot];
    p.type = c.Int(0, kMaxPlayerType, What(who, "type"));
    p.state = c.Hex32(What(who, "state"));
    p.pos.x = c.Num(kMaxAbsValue, What(who, "x"));
    p.pos.y = c.Num(kMaxAbsValue, What(who, "y"));
    p.vel.x = c.Num(kMaxAbsValue, What(who, "vx"));
    p.vel.y = c.Num(kMaxAbsValue, What(who, "vy"));
    p.body = c.Num(kMaxAbsValue, What(who, "body"));
    p.neck = c.Num(kMaxAbsValue, What(who, "neck"));
    if (!c.PeekOpen() && !c.PeekClose()) {  // the arm's point, while pointing
      c.Num(kMaxAbsValue, What(who, "point x"));
      c.Num(kMaxAbsValue, What(who, "point y"));
    }
    bool stamina = false;
    while (c.PeekOpen()) {
      c.Open();
      const std::string_view head = c.Atom();
      if (head == "v") {
        const std::string_view q = c.Atom();
        if (q != "h" && q != "l") {
          Fail(b.path(), line, fmt::format("{} view quality {} is not h or l", who, Quoted(q)));
        }
        c.Num(kMaxAbsValue, What(who, "view width"));
      } else if (head == "fp") {
        c.Num(kMaxAbsValue, What(who, "focus distance"));
        c.Num(kMaxAbsValue, What(who, "focus direction"));
      } else if (head == "s") {
        p.stamina = c.Num(kMaxAbsStamina, What(who, "stamina"));
        c.Num(kMaxAbsStamina, What(who, "effort"));
        c.Num(kMaxAbsStamina, What(who, "recovery"));
        if (!c.PeekClose()) c.Num(kMaxAbsStamina, What(who, "capacity"));
        stamina = true;
      } else if (head == "f") {
        const std::string_view fs = c.Atom();
        if (fs != "l" && fs != "r") {
          Fail(b.path(), line, fmt::format("{} focus side {} is not l or r", who, Quoted(fs)));
        }
        c.Int(1, kTeamSize, What(who, "focus uniform number"));
      } else if (head == "c") {
        for (int n = 0; !c.PeekClose(); ++n) {
          if (n == kMaxCounts) c.Malformed("')'");
          c.Int(0, INT_MAX, What(who, "count"));
        }
      } else {
        Fail(b.path(), line, fmt::format("{} has an unknown part ({} ...)", who, Quoted(head)));
      }
      c.Close();
    }
    if (!stamina) Fail(b.path(), line, who + " has no (s ...) stamina");
    c.Close();
  }
  c.Close();
  if (!c.AtEnd()) c.Malformed("the end of the line");
}

// (playmode T name)
void ParsePlayModeLine(std::string_view s, Builder& b, int line) {
  Cursor c(s, "playmode", b.path(), line);
  c.Open();
  c.Word("playmode");
  c.Int(0, INT_MAX, "playmode time");
  const std::string_view name = c.Atom();
  c.Close();
  if (!c.AtEnd()) c.Malformed("the end of the line");
  b.SetMode(name, line);
}

bool ValidTeamName(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char ch : name) {
    if (static_cast<unsigned char>(ch) <= 0x20 || static_cast<unsigned char>(ch) >= 0x7f ||
        ch == '"') {
      return false;
    }
  }
  return true;
}

// (team T left right score_l score_r [pen_score_l pen_miss_l pen_score_r pen_miss_r])
void ParseTeamLine(std::string_view s, Builder& b, int line) {
  Cursor c(s, "team", b.path(), line);
  c.Open();
  c.Word("team");
  c.Int(0, INT_MAX, "team time");
  const std::string_view left = c.Atom();
  const std::string_view right = c.Atom();
  for (const std::string_view name : {left, right}) {
    if (!ValidTeamName(name)) {
      Fail(b.path(), line, fmt::format("team name {} is not a team name", Quoted(name)));
    }
  }
  const int score_l = c.Int(0, 1000000, "team score");
  const int score_r = c.Int(0, 1000000, "team score");
  if (!c.PeekClose()) {
    for (int i = 0; i < 4; ++i) c.Int(0, 1000000, "team penalty count");
  }
  c.Close();
  if (!c.AtEnd()) c.Malformed("the end of the line");
  b.SetTeams(left, right, score_l, score_r);
}

// The (name value) groups of a (server_param ...) or (player_type ...) line, each passed to
// use(name, value); string values may hold parentheses inside their quotes.
template <typename Use>
void ParseParamLine(std::string_view s, std::string_view head, const std::string& path, int line,
                    Use use) {
  std::size_t i = 1 + head.size();  // the caller saw "(" head
  const auto truncated = [&] { Fail(path, line, fmt::format("truncated {} line", head)); };
  const auto malformed = [&](std::size_t at) {
    Fail(path, line,
         fmt::format("malformed {} line at column {}: expected '(name value)', found {}", head,
                     at + 1, Quoted(s.substr(at, 20))));
  };
  while (true) {
    while (i < s.size() && s[i] == ' ') ++i;
    if (i >= s.size()) truncated();
    if (s[i] == ')') {
      ++i;
      break;
    }
    if (s[i] != '(') malformed(i);
    const std::size_t sp = s.find(' ', i);
    if (sp == std::string_view::npos) truncated();
    const std::string_view name = s.substr(i + 1, sp - i - 1);
    if (name.empty() || name.find_first_of("()\"") != std::string_view::npos) malformed(i);
    std::size_t end = 0;
    if (sp + 1 < s.size() && s[sp + 1] == '"') {
      const std::size_t quote = s.find('"', sp + 2);
      if (quote == std::string_view::npos) truncated();
      end = quote + 1;
    } else {
      end = s.find(')', sp);
      if (end == std::string_view::npos) truncated();
    }
    if (end >= s.size()) truncated();
    if (s[end] != ')') malformed(end);
    use(name, s.substr(sp + 1, end - sp - 1));
    i = end + 1;
  }
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  if (i != s.size()) malformed(i);
}

struct FieldKey {
  std::string_view name;
  double ReplayField::*member;
};
constexpr FieldKey kServerFieldKeys[] = {
    {"goal_width", &ReplayField::goal_width},
    {"ball_size", &ReplayField::ball_size},
    {"catchable_area_l", &ReplayField::catchable_area_l},
    {"catchable_area_w", &ReplayField::catchable_area_w},
    {"player_size", &ReplayField::player_size},
    {"kickable_margin", &ReplayField::kickable_margin},
};
constexpr FieldKey kTypeFieldKeys[] = {
    {"player_size", &ReplayField::player_size},
    {"kickable_margin", &ReplayField::kickable_margin},
};

double CheckFieldSize(double v, const std::string& path, int line, std::string_view name) {
  if (!std::isfinite(v) || v <= 0.0 || v > kMaxAbsValue) {
    Fail(path, line, fmt::format("{} {} is out of range (0..{} m)", name, v, kMaxAbsValue));
  }
  return v;
}

Replay ReadText(std::string_view text, Builder& b, int version) {
  const std::string& path = b.path();
  Replay& r = b.replay();
  r.log_format = fmt::format("ULG{}", version);
  bool type0_sizes = false;  // player_type 0 gave player_size / kickable_margin
  std::size_t pos = text.find('\n');
  pos = pos == std::string_view::npos ? text.size() : pos + 1;
  int line = 1;
  while (pos < text.size()) {
    ++line;
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view s = text.substr(pos, nl - pos);
    pos = nl + 1;
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) {
      s.remove_suffix(1);
    }
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    if (s.empty()) continue;
    if (s.front() != '(') {
      Fail(path, line, fmt::format("expected a '(...)' line, found {}", Quoted(s.substr(0, 40))));
    }
    const std::size_t head_end = s.find_first_of(" ()", 1);
    const std::string_view head =
        s.substr(1, (head_end == std::string_view::npos ? s.size() : head_end) - 1);
    if (head == "show") {
      ParseShowLine(s, b, line);
    } else if (head == "playmode") {
      ParsePlayModeLine(s, b, line);
    } else if (head == "team") {
      ParseTeamLine(s, b, line);
    } else if (head == "server_param") {
      ParseParamLine(s, head, path, line, [&](std::string_view name, std::string_view value) {
        for (const FieldKey& k : kServerFieldKeys) {
          if (name != k.name ||
              (type0_sizes && (name == "player_size" || name == "kickable_margin"))) {
            continue;
          }
          r.field.*(k.member) = CheckFieldSize(
              ParseDouble(value, kMaxAbsValue, path, line, fmt::format("server_param {}", name)),
              path, line, name);
        }
      });
    } else if (head == "player_type") {
      bool type0 = false;
      bool first = true;
      ParseParamLine(s, head, path, line, [&](std::string_view name, std::string_view value) {
        if (first) {
          if (name != "id") Fail(path, line, "player_type does not start with (id N)");
          type0 = ParseInt(value, 0, kMaxPlayerType, path, line, "player_type id") == 0;
        } else if (type0) {
          for (const FieldKey& k : kTypeFieldKeys) {
            if (name != k.name) continue;
            r.field.*(k.member) = CheckFieldSize(
                ParseDouble(value, kMaxAbsValue, path, line, fmt::format("player_type {}", name)),
                path, line, name);
          }
        }
        first = false;
      });
      if (type0) type0_sizes = true;
    } else if (head.empty() || s.back() != ')') {
      // player_param, msg, anything newer: only whole lines
      Fail(path, line,
           head.empty() ? fmt::format("malformed line {}", Quoted(s.substr(0, 40)))
                        : fmt::format("truncated {} line", Escaped(head, 40)));
    }
  }
  return b.Finish();
}

// ---- JSON logs ---------------------------------------------------------------------------------

double JsonNumber(const json& obj, std::string_view key, double bound, const std::string& path,
                  int line, std::string_view what) {
  const auto it = obj.find(std::string(key));
  if (it == obj.end()) Fail(path, line, fmt::format("{} has no \"{}\"", what, key));
  if (!it->is_number()) {
    Fail(path, line, fmt::format("{} \"{}\" is not a number", what, key));
  }
  return CheckNumber(it->get<double>(), bound, path, line, What(what, key));
}

long long JsonInt(const json& obj, std::string_view key, long long lo, long long hi,
                  const std::string& path, int line, std::string_view what) {
  const auto it = obj.find(std::string(key));
  if (it == obj.end()) Fail(path, line, fmt::format("{} has no \"{}\"", what, key));
  long long v = 0;
  if (it->is_number_unsigned()) {
    const auto u = it->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) {
      Fail(path, line, fmt::format("{} \"{}\" is out of range ({}..{})", what, key, lo, hi));
    }
    v = static_cast<long long>(u);
  } else if (it->is_number_integer()) {
    v = it->get<long long>();
  } else {
    Fail(path, line, fmt::format("{} \"{}\" is not an integer", what, key));
  }
  if (v < lo || v > hi) {
    Fail(path, line, fmt::format("{} \"{}\" is out of range ({}..{})", what, key, lo, hi));
  }
  return v;
}

const json& JsonObject(const json& obj, std::string_view key, const std::string& path, int line,
                       std::string_view what) {
  const auto it = obj.find(std::string(key));
  if (it == obj.end() || !it->is_object()) {
    Fail(path, line, fmt::format("{} has no \"{}\" object", what, key));
  }
  return *it;
}

std::string_view JsonString(const json& obj, std::string_view key, const std::string& path,
                            int line, std::string_view what) {
  const auto it = obj.find(std::string(key));
  if (it == obj.end() || !it->is_string()) {
    Fail(path, line, fmt::format("{} has no \"{}\" string", what, key));
  }
  return it->get_ref<const std::string&>();
}

void JsonShow(const json& show, Builder& b, int line) {
  const std::string& path = b.path();
  if (!show.is_object()) Fail(path, line, "show is not an object");
  const int time = static_cast<int>(JsonInt(show, "time", 0, INT_MAX, path, line, "show"));
  ReplayFrame& f = b.NewFrame(line);
  f.time = time;
  const json& ball = JsonObject(show, "ball", path, line, "show");
  f.ball.x = JsonNumber(ball, "x", kMaxAbsValue, path, line, "show: ball");
  f.ball.y = JsonNumber(ball, "y", kMaxAbsValue, path, line, "show: ball");
  f.ball_vel.x = JsonNumber(ball, "vx", kMaxAbsValue, path, line, "show: ball");
  f.ball_vel.y = JsonNumber(ball, "vy", kMaxAbsValue, path, line, "show: ball");
  const auto players = show.find("players");
  if (players == show.end() || !players->is_array()) {
    Fail(path, line, "show has no \"players\" array");
  }
  if (players->size() > static_cast<std::size_t>(kMaxPlayers)) {
    Fail(path, line, fmt::format("show has more than {} players", kMaxPlayers));
  }
  std::array<bool, kMaxPlayers> seen{};
  for (const json& pj : *players) {
    if (!pj.is_object()) Fail(path, line, "show: a player is not an object");
    const std::string_view side = JsonString(pj, "side", path, line, "show: player");
    if (side != "l" && side != "r") {
      Fail(path, line, fmt::format("show: player side {} is not l or r", Quoted(side)));
    }
    const int unum =
        static_cast<int>(JsonInt(pj, "unum", 1, kTeamSize, path, line, "show: player"));
    const std::string who = fmt::format("show: player {} {}", side, unum);
    const int slot = SlotOf(side == "l" ? Side::kLeft : Side::kRight, unum);
    if (seen[slot]) Fail(path, line, What(who, "appears twice").Str());
    seen[slot] = true;
    ReplayPlayer& p = f.players[slot];
    p.type = static_cast<int>(JsonInt(pj, "type", 0, kMaxPlayerType, path, line, who));
    p.state = static_cast<std::uint32_t>(JsonInt(pj, "state", 0, 0xffffffffLL, path, line, who));
    p.pos.x = JsonNumber(pj, "x", kMaxAbsValue, path, line, who);
    p.pos.y = JsonNumber(pj, "y", kMaxAbsValue, path, line, who);
    p.vel.x = JsonNumber(pj, "vx", kMaxAbsValue, path, line, who);
    p.vel.y = JsonNumber(pj, "vy", kMaxAbsValue, path, line, who);
    p.body = JsonNumber(pj, "body", kMaxAbsValue, path, line, who);
    p.neck = JsonNumber(pj, "neck", kMaxAbsValue, path, line, who);
    p.stamina = JsonNumber(pj, "stamina", kMaxAbsStamina, path, line, who);
  }
}

void JsonEntry(const json& entry, Builder& b, int line, bool& type0_sizes) {
  const std::string& path = b.path();
  Replay& r = b.replay();
  if (!entry.is_object()) Fail(path, line, "a JSON log entry is not an object");
  for (auto item = entry.begin(); item != entry.end(); ++item) {
    const std::string& key = item.key();
    const json& value = item.value();
    if (key == "show") {
      JsonShow(value, b, line);
    } else if (key == "playmode") {
      if (!value.is_object()) Fail(path, line, "playmode is not an object");
      JsonInt(value, "time", 0, INT_MAX, path, line, "playmode");
      b.SetMode(JsonString(value, "mode", path, line, "playmode"), line);
    } else if (key == "team") {
      if (!value.is_object()) Fail(path, line, "team is not an object");
      JsonInt(value, "time", 0, INT_MAX, path, line, "team");
      std::array<std::string, 2> names;
      std::array<int, 2> scores{};
      for (int i = 0; i < 2; ++i) {
        const char* side = i == 0 ? "l" : "r";
        const auto t = value.find(side);
        if (t == value.end()) continue;  // rcssserver writes only sides it has
        if (!t->is_object()) Fail(path, line, fmt::format("team \"{}\" is not an object", side));
        const auto name = t->find("name");
        if (name != t->end() && !name->is_null()) {
          if (!name->is_string() || !ValidTeamName(name->get_ref<const std::string&>())) {
            Fail(path, line, fmt::format("team \"{}\" name is not a team name", side));
          }
          names[static_cast<std::size_t>(i)] = name->get<std::string>();
        }
        scores[static_cast<std::size_t>(i)] =
            static_cast<int>(JsonInt(*t, "score", 0, 1000000, path, line, "team"));
      }
      b.SetTeams(names[0], names[1], scores[0], scores[1]);
    } else if (key == "server_param" || key == "player_type") {
      if (!value.is_object()) Fail(path, line, fmt::format("{} is not an object", key));
      const bool server = key == "server_param";
      if (!server && JsonInt(value, "id", 0, kMaxPlayerType, path, line, key) != 0) continue;
      for (const FieldKey& k : server ? std::span<const FieldKey>(kServerFieldKeys)
                                      : std::span<const FieldKey>(kTypeFieldKeys)) {
        if (server && type0_sizes && (k.name == "player_size" || k.name == "kickable_margin")) {
          continue;
        }
        if (value.contains(std::string(k.name))) {
          r.field.*(k.member) = CheckFieldSize(
              JsonNumber(value, k.name, kMaxAbsValue, path, line, key), path, line, k.name);
        }
      }
      if (!server) type0_sizes = true;
    }
    // version, timestamp, player_param, msg, team_graphic: nothing the replay shows
  }
}

Replay ReadJson(std::string_view text, Builder& b) {
  const std::string& path = b.path();
  b.replay().log_format = "JSON";
  bool type0_sizes = false;
  int line = 1;
  std::size_t i = 0;
  const auto skip_space = [&] {
    while (i < text.size() &&
           (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) {
      if (text[i] == '\n') ++line;
      ++i;
    }
  };
  skip_space();
  ++i;                   // the '[' ReadReplay saw
  int last_line = line;  // the line of the last entry's end (or the '['), for a truncated log
  const auto truncated = [&] {
    Fail(path, last_line, "truncated JSON log: it ends before its closing ']'");
  };
  bool first = true;
  while (true) {
    skip_space();
    if (i >= text.size()) truncated();
    if (text[i] == ']') {
      ++i;
      break;
    }
    if (!first) {
      if (text[i] != ',') {
        Fail(path, line,
             fmt::format("expected ',' or ']' between JSON log entries, found {}",
                         Quoted(text.substr(i, 20))));
      }
      ++i;
      skip_space();
      if (i >= text.size()) truncated();
    }
    first = false;
    if (text[i] != '{') {
      Fail(
          path, line,
          fmt::format("expected a JSON log entry '{{...}}', found {}", Quoted(text.substr(i, 20))));
    }
    // the entry's extent: brackets outside strings, at most kMaxJsonDepth deep
    const std::size_t start = i;
    const int start_line = line;
    int depth = 0;
    bool in_string = false;
    for (; i < text.size(); ++i) {
      const char ch = text[i];
      if (ch == '\n') ++line;
      if (in_string) {
        if (ch == '\\') {
          ++i;
          if (i < text.size() && text[i] == '\n') ++line;
        } else if (ch == '"') {
          in_string = false;
        }
      } else if (ch == '"') {
        in_string = true;
      } else if (ch == '{' || ch == '[') {
        if (++depth > limits::kMaxJsonDepth) {
          Fail(path, start_line,
               fmt::format("JSON nested deeper than {} levels", limits::kMaxJsonDepth));
        }
      } else if (ch == '}' || ch == ']') {
        if (--depth == 0) break;
      }
    }
    if (i >= text.size()) {
      // name the entry ({"show":...) when its key is there
      std::string what = "JSON log entry";
      const std::size_t q = text.find('"', start + 1);
      if (q == start + 1) {
        const std::size_t q2 = text.find('"', q + 1);
        if (q2 != std::string_view::npos && q2 - q <= 20) {
          what = fmt::format("{} entry", Escaped(text.substr(q + 1, q2 - q - 1)));
        }
      }
      Fail(path, start_line, fmt::format("truncated {}", what));
    }
    ++i;
    last_line = line;
    json entry;
    try {
      entry = json::parse(text.substr(start, i - start));
    } catch (const json::exception& e) {
      Fail(path, start_line, fmt::format("not a JSON log entry ({})", Escaped(e.what(), 200)));
    }
    JsonEntry(entry, b, start_line, type0_sizes);
  }
  skip_space();
  if (i < text.size()) {
    Fail(path, line,
         fmt::format("text after the JSON log's closing ']': {}", Quoted(text.substr(i, 20))));
  }
  return b.Finish();
}

}  // namespace

Replay ReadReplay(std::string_view text, const std::string& path) {
  Builder b(text, path);
  const std::string_view expected = "(expected ULG5, ULG6 or a JSON log)";
  if (text.empty()) Fail(path, 1, fmt::format("not a game log: the file is empty {}", expected));
  if (text.size() >= 4 && text.substr(0, 3) == "ULG") {
    const auto v = static_cast<unsigned char>(text[3]);
    int version = -1;
    if (v < 10) {
      version = v;  // ULG2, ULG3: a binary version byte
    } else if (v >= '0' && v <= '9') {
      std::size_t end = 3;
      while (end < text.size() && end < 12 && text[end] >= '0' && text[end] <= '9') ++end;
      version = static_cast<int>(
          ParseInt(text.substr(3, end - 3), 0, INT_MAX, path, 1, "game log version"));
      std::size_t eol = end;
      while (eol < text.size() && (text[eol] == '\r' || text[eol] == ' ')) ++eol;
      if (version != 5 && version != 6) {
        // refused below
      } else if (eol < text.size() && text[eol] != '\n') {
        Fail(path, 1,
             fmt::format("not a game log: it starts with {} {}",
                         Quoted(text.substr(0, text.find('\n'))), expected));
      }
    }
    if (version >= 0 && version != 5 && version != 6) {
      Fail(path, 1,
           fmt::format("unsupported game log version {} (imbbop reads ULG5, ULG6 and "
                       "JSON logs)",
                       version));
    }
    if (version == 5 || version == 6) return ReadText(text, b, version);
  }
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '[') return ReadJson(text, b);
  const std::size_t eol = text.find('\n');
  const std::string_view head = text.substr(0, eol == std::string_view::npos ? text.size() : eol);
  Fail(path, 1,
       fmt::format("not a game log: it starts with {} {}", Quoted(head.substr(0, 40)), expected));
}

Replay LoadReplay(const std::string& path) {
  std::string text;
  try {
    text = ReadInputFile(path, limits::kMaxReplayBytes);
  } catch (const InputFileError& e) {
    throw ReplayError(e.what());
  }
  return ReadReplay(text, path);
}

// ---- ReplayRecorder ----------------------------------------------------------------------------

namespace {

// v as RcgWriter prints it ("{:.6g}") and ReadReplay reads it back.
double Printed6(double v) {
  const std::string s = fmt::format("{:.6g}", v + 0.0);
  double out = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return out;
}

}  // namespace

ReplayRecorder::ReplayRecorder(const Params& params, std::string title, std::string team_left,
                               std::string team_right)
    : stamina_max_(params.stamina_max) {
  replay_.title = std::move(title);
  replay_.log_format = "imbbop-trial";
  replay_.teams = {std::move(team_left), std::move(team_right)};
  replay_.field.goal_width = params.goal_width;
  replay_.field.ball_size = params.ball_size;
  replay_.field.player_size = params.player_size;
  replay_.field.kickable_margin = params.kickable_margin;
  replay_.field.catchable_area_l = params.catchable_area_l;
  replay_.field.catchable_area_w = params.catchable_area_w;
}

void ReplayRecorder::Add(const World& w) {
  if (replay_.frames.size() >= limits::kMaxReplayFrames) {
    throw std::length_error(fmt::format("replay '{}': more than {} frames", Escaped(replay_.title),
                                        limits::kMaxReplayFrames));
  }
  // the mode as the log's playmode lines give it: kNull writes none and keeps the previous one
  if (!added_ || w.play_mode != last_mode_) {
    const std::string_view name = PlayModeName(w.play_mode);
    if (!name.empty() || !added_) {
      std::size_t i = 0;
      while (i < replay_.modes.size() && replay_.modes[i] != name) ++i;
      if (i == replay_.modes.size()) replay_.modes.emplace_back(name);
      mode_index_ = static_cast<int>(i);
    }
    last_mode_ = w.play_mode;
  }
  const std::array<std::uint32_t, kMaxPlayers> states =
      detail::ShowStates(w, !added_, last_catches_);
  added_ = true;

  using detail::Round;
  ReplayFrame& f = replay_.frames.emplace_back();
  f.time = w.time;
  f.mode = mode_index_;
  f.score = w.score;
  f.ball = {Round(w.ball.pos.x, 1e4), Round(w.ball.pos.y, 1e4)};
  f.ball_vel = {Round(w.ball.vel.x, 1e4), Round(w.ball.vel.y, 1e4)};
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    const Player& p = w.players[static_cast<std::size_t>(slot)];
    ReplayPlayer& rp = f.players[static_cast<std::size_t>(slot)];
    rp.state = states[static_cast<std::size_t>(slot)];
    rp.type = 0;
    if (p.enabled) {
      rp.pos = {Round(p.pos.x, 1e4), Round(p.pos.y, 1e4)};
      rp.vel = {Round(p.vel.x, 1e4), Round(p.vel.y, 1e4)};
      rp.body = Round(p.body, 1e3);
      rp.neck = Round(p.neck, 1e3);
      rp.stamina = Printed6(p.stamina);
    } else {
      rp.pos = detail::ParkingSpot(slot);
      rp.vel = {0.0, 0.0};
      rp.body = 0.0;
      rp.neck = 0.0;
      rp.stamina = Printed6(stamina_max_);
    }
  }
}

}  // namespace imbbop::io

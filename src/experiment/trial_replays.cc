// Breakaway trials played again for the replay viewer (imbbop/experiment/trial_replays.h): a
// --trials file (JSON Lines or CSV, as experiment/trials.cc writes it) read row by row, a
// round-robin choice over its (pairing, cause) groups, and each chosen trial re-simulated from its
// seed with its frames (io::ReplayRecorder) and the striker's reasoning (AnnotationBuilder)
// recorded.
#include "imbbop/experiment/trial_replays.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include <fmt/core.h>

#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/annotate.h"
#include "imbbop/experiment/trials.h"
#include "imbbop/io/escape.h"
#include "imbbop/io/rcg_read.h"

namespace imbbop::experiment {
namespace {

using json = nlohmann::json;

// one row of a trials file: what the viewer needs of it
struct TrialRow {
  int line = 0;  // 1-based line in the file
  std::string pairing, striker, goalie;
  int trial_index = 0;
  std::uint64_t seed = 0;
  std::string outcome, cause;
  int cycles = 0;
  bool shot = false;
  std::optional<double> shot_margin, cycles_to_steal;  // none: empty, null or "inf"
};

// the file's lines without their line breaks
std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    start = end + 1;
  }
  return lines;
}

bool Blank(std::string_view l) {
  return l.find_first_not_of(" \t") == std::string_view::npos;
}

std::string CsvHeader() {
  std::string h;
  for (const std::string& c : TrialColumns()) h += (h.empty() ? "" : ",") + c;
  return h;
}

// the fields of one CSV line (RFC 4180 quoting within the line); nullopt if a quote is open
std::optional<std::vector<std::string>> CsvFields(std::string_view l) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const char ch = l[i];
    if (quoted) {
      if (ch == '"') {
        if (i + 1 < l.size() && l[i + 1] == '"') {
          fields.back() += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        fields.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

// a row's failure: "PATH:LINE: what"
[[noreturn]] void Bad(const std::string& path, int line, const std::string& what) {
  throw TrialsFileError(fmt::format("{}:{}: {}", io::Escaped(path), line, what));
}

template <typename T>
std::optional<T> Integer(std::string_view s) {
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// a row from its values by column name (JSON values: a JSONL object, or CSV fields as strings)
class RowReader {
 public:
  RowReader(const std::string& path, int line, bool csv) : path_(path), line_(line), csv_(csv) {}

  std::string String(const json& v, const char* key) const {
    if (!v.is_string() || v.get_ref<const std::string&>().empty()) Fail(key, "a non-empty string");
    return v.get<std::string>();
  }
  template <typename T>
  T Int(const json& v, const char* key, T lo) const {
    std::optional<T> r;
    if (csv_ && v.is_string()) {
      r = Integer<T>(v.get_ref<const std::string&>());
    } else if (v.is_number_integer()) {
      if constexpr (std::is_unsigned_v<T>) {
        if (v.is_number_unsigned()) r = v.get<T>();
      } else if (v.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
                 v.get<std::int64_t>() <= std::numeric_limits<T>::max()) {
        r = static_cast<T>(v.get<std::int64_t>());
      }
    }
    if (!r || *r < lo) Fail(key, fmt::format("an integer >= {}", lo));
    return *r;
  }
  bool Bool(const json& v, const char* key) const {
    if (csv_ && v.is_string()) {
      if (v == "1") return true;
      if (v == "0") return false;
    } else if (v.is_boolean()) {
      return v.get<bool>();
    }
    Fail(key, csv_ ? "0 or 1" : "true or false");
  }
  // a number, or none (empty, null or "inf")
  std::optional<double> Number(const json& v, const char* key) const {
    if (v.is_null() || v == "" || v == "inf") return std::nullopt;
    if (v.is_number()) return v.get<double>();
    if (csv_ && v.is_string()) {
      const std::string& s = v.get_ref<const std::string&>();
      double d = 0.0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
      if (ec == std::errc() && end == s.data() + s.size() && std::isfinite(d)) return d;
    }
    Fail(key, "a number, \"inf\" or empty");
  }

 private:
  [[noreturn]] void Fail(const char* key, const std::string& want) const {
    Bad(path_, line_, fmt::format("{} must be {}", key, want));
  }
  const std::string& path_;
  int line_;
  bool csv_;
};

// the row's fields; row[key] is the value of column key
template <typename Get>
TrialRow ReadRow(const std::string& path, int line, bool csv, Get get) {
  const RowReader r(path, line, csv);
  TrialRow t;
  t.line = line;
  t.pairing = r.String(get("pairing"), "pairing");
  t.striker = r.String(get("striker"), "striker");
  t.goalie = r.String(get("goalie"), "goalie");
  t.trial_index = r.Int<int>(get("trial_index"), "trial_index", 0);
  t.seed = r.Int<std::uint64_t>(get("seed"), "seed", 0);
  t.outcome = r.String(get("outcome"), "outcome");
  t.cause = r.String(get("cause"), "cause");
  t.cycles = r.Int<int>(get("cycles"), "cycles", 1);
  t.shot = r.Bool(get("shot"), "shot");
  t.shot_margin = r.Number(get("shot_margin"), "shot_margin");
  t.cycles_to_steal = r.Number(get("cycles_to_steal"), "cycles_to_steal");
  // the cause must be one the study writes, and the outcome the one it refines
  bool known = false;
  for (int k = 0; k < kCauseCount; ++k) {
    const auto c = static_cast<Cause>(k);
    if (CauseName(c) != t.cause) continue;
    known = true;
    if (OutcomeName(OutcomeOf(c)) != t.outcome) {
      Bad(path, line,
          fmt::format("outcome '{}' does not go with cause '{}'", io::Escaped(t.outcome), t.cause));
    }
  }
  if (!known) Bad(path, line, fmt::format("unknown cause '{}'", io::Escaped(t.cause)));
  return t;
}

std::vector<TrialRow> ReadRows(const std::string& path, const std::string& text) {
  const std::vector<std::string_view> lines = SplitLines(text);
  const std::vector<std::string>& cols = TrialColumns();
  std::vector<TrialRow> rows;
  std::size_t first = 0;
  while (first < lines.size() && Blank(lines[first])) ++first;
  if (first == lines.size()) return rows;
  const bool csv = lines[first].front() != '{';
  if (csv && lines[first] != CsvHeader()) {
    Bad(path, static_cast<int>(first) + 1, "not the header of a breakaway --trials CSV file");
  }
  for (std::size_t i = csv ? first + 1 : first; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (Blank(lines[i])) continue;
    if (csv) {
      const std::optional<std::vector<std::string>> f = CsvFields(lines[i]);
      if (!f || f->size() != cols.size()) {
        Bad(path, line, fmt::format("a trials row has {} fields", cols.size()));
      }
      rows.push_back(ReadRow(path, line, true, [&](const char* key) {
        const auto at = std::find(cols.begin(), cols.end(), key) - cols.begin();
        return json((*f)[static_cast<std::size_t>(at)]);
      }));
    } else {
      json o;
      try {
        o = json::parse(lines[i]);
      } catch (const json::exception&) {
        Bad(path, line, "not a JSON object");
      }
      if (!o.is_object()) Bad(path, line, "not a JSON object");
      rows.push_back(ReadRow(path, line, false, [&](const char* key) {
        const auto it = o.find(key);
        if (it == o.end()) Bad(path, line, fmt::format("no {}", key));
        return *it;
      }));
    }
  }
  return rows;
}

// indices of rows chosen: round-robin over the (pairing, cause) groups in the order each group
// first appears, at most max of them, returned in file order
std::vector<std::size_t> Choose(const std::vector<TrialRow>& rows, int max) {
  std::vector<std::vector<std::size_t>> groups;
  std::map<std::pair<std::string, std::string>, std::size_t> group_of;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto [it, fresh] = group_of.try_emplace({rows[i].pairing, rows[i].cause}, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(i);
  }
  std::vector<std::size_t> chosen;
  const std::size_t limit = static_cast<std::size_t>(std::max(0, max));
  for (std::size_t round = 0; chosen.size() < limit; ++round) {
    bool any = false;
    for (const std::vector<std::size_t>& g : groups) {
      if (round >= g.size()) continue;
      any = true;
      chosen.push_back(g[round]);
      if (chosen.size() == limit) break;
    }
    if (!any) break;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// the frames and the annotations of a trial played again
class ViewObserver : public CycleObserver {
 public:
  explicit ViewObserver(io::ReplayRecorder& frames) : frames_(frames) {}
  void OnCycle(const World& world) override { frames_.Add(world); }

 private:
  io::ReplayRecorder& frames_;
};

json Optional(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

agent::StrategySpec Strategy(const std::string& path, const TrialRow& t, const char* column,
                             const std::string& text, agent::Role role) {
  try {
    return agent::ParseStrategy(text, role);
  } catch (const agent::StrategyError& e) {
    Bad(path, t.line, fmt::format("{}: {}", column, e.what()));
  }
}

}  // namespace

bool IsTrialsFile(const std::string& text) {
  const std::string_view start = std::string_view(text).substr(0, 1 << 16);
  const std::vector<std::string_view> lines = SplitLines(start);
  for (std::string_view l : lines) {
    if (Blank(l)) continue;
    if (l == CsvHeader()) return true;
    if (l.front() != '{') return false;
    // the first JSON Lines object names the trial columns (the first line may be cut above)
    const json o = json::parse(l, nullptr, false);
    if (!o.is_object()) return false;
    for (const char* key : {"pairing", "striker", "goalie", "trial_index", "seed", "cause"}) {
      if (!o.contains(key)) return false;
    }
    return true;
  }
  return false;
}

std::vector<ViewReplay> TrialsForView(const std::string& path, const std::string& text,
                                      const Params& params, const TrialSetup& setup,
                                      int max_trials) {
  const std::vector<TrialRow> rows = ReadRows(path, text);
  // every row's strategies are checked, chosen or not
  std::vector<std::pair<agent::StrategySpec, agent::StrategySpec>> specs;
  specs.reserve(rows.size());
  for (const TrialRow& t : rows) {
    specs.emplace_back(Strategy(path, t, "striker", t.striker, agent::Role::kStriker),
                       Strategy(path, t, "goalie", t.goalie, agent::Role::kGoalie));
  }
  std::vector<ViewReplay> out;
  for (const std::size_t i : Choose(rows, max_trials)) {
    const TrialRow& t = rows[i];
    const auto& [striker, goalie] = specs[i];
    io::ReplayRecorder frames(params,
                              fmt::format("{} #{} ({})", t.pairing, t.trial_index, t.outcome),
                              "Striker", "Goalie");
    ViewObserver framing(frames);
    AnnotationBuilder annotations(params, striker, goalie);
    AnnotatingObserver observer(annotations, &framing);
    const TrialRecord rec = ReplayTrial(params, striker, goalie, t.seed, 0, setup, &observer);
    const std::string_view cause = CauseName(rec.cause);
    if (cause != t.cause || rec.cycles != t.cycles) {
      Bad(path, t.line,
          fmt::format("trial {} of {} does not replay as recorded (cause {}, {} cycles; replayed "
                      "{}, {} cycles): view it with the --profile/--conf/--set the study ran with",
                      t.trial_index, io::Escaped(t.pairing), t.cause, t.cycles, cause, rec.cycles));
    }
    ViewReplay v;
    v.replay = std::move(frames.replay());
    v.annotations = annotations.Json();
    v.trial = json{{"pairing", t.pairing},
                   {"striker", t.striker},
                   {"goalie", t.goalie},
                   {"trial_index", t.trial_index},
                   {"seed", t.seed},
                   {"outcome", t.outcome},
                   {"cause", t.cause},
                   {"cycles", t.cycles},
                   {"shot", t.shot},
                   {"shot_margin", Optional(t.shot_margin)},
                   {"cycles_to_steal", Optional(t.cycles_to_steal)}};
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace imbbop::experiment

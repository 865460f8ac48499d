#include "imbbop/experiment/trials.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace imbbop::experiment {
namespace {

using json = nlohmann::ordered_json;

// the pairing's label, "STRIKER vs GOALIE"
std::string Pairing(const StudyConfig& c, const TrialRecord& t) {
  const std::size_t ng = c.goalies.size();
  if (ng == 0 || t.cell >= c.strikers.size() * ng) {
    throw std::invalid_argument(fmt::format("trial of cell {} outside the study", t.cell));
  }
  return c.strikers[t.cell / ng].Label() + " vs " + c.goalies[t.cell % ng].Label();
}

// one trial's fields in TrialColumns' order, as JSON values (null: empty)
json Row(const StudyConfig& c, const TrialRecord& t, int trial_index) {
  const std::size_t ng = c.goalies.size();
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json("inf"); };
  json r = json::array();
  r.push_back(Pairing(c, t));
  r.push_back(c.strikers[t.cell / ng].Label());
  r.push_back(c.goalies[t.cell % ng].Label());
  r.push_back(trial_index);
  r.push_back(t.shard);
  r.push_back(t.seed);
  r.push_back(t.start_time);
  r.push_back(t.start_x);
  r.push_back(t.start_y);
  r.push_back(std::string(OutcomeName(OutcomeOf(t.cause))));
  r.push_back(std::string(CauseName(t.cause)));
  r.push_back(t.cycles);
  r.push_back(t.shot);
  if (t.shot) {
    r.push_back(t.decision_cycle);
    r.push_back(t.decision_distance);
    r.push_back(num(t.shot_margin));
    r.push_back(num(t.cycles_to_steal));
    r.push_back(t.model_shot_speed);
    r.push_back(t.model_kicks);
    r.push_back(t.shot_speed > 0.0 ? json(t.shot_speed) : json(nullptr));
    r.push_back(t.kicks);
  } else {
    for (int k = 0; k < 8; ++k) r.push_back(nullptr);  // the eight shot columns above
  }
  const bool caught = OutcomeOf(t.cause) == Outcome::kCaught;
  r.push_back(caught ? json(t.goalie_x) : json(nullptr));
  r.push_back(caught ? json(t.goalie_y) : json(nullptr));
  if (r.size() != TrialColumns().size()) {
    throw std::logic_error("trial row with " + std::to_string(r.size()) + " fields for " +
                           std::to_string(TrialColumns().size()) + " columns");
  }
  return r;
}

// calls row(values) for every trial, in order, with trial_index counting each pairing's trials
template <typename F>
void ForEachRow(const StudyConfig& config, const std::vector<TrialRecord>& trials, F row) {
  std::uint32_t cell = ~0u;
  int index = 0;
  for (const TrialRecord& t : trials) {
    index = t.cell == cell ? index + 1 : 0;
    cell = t.cell;
    row(Row(config, t, index));
  }
}

std::string CsvValue(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    // quoted when it holds a comma, a quote or a line break (RFC 4180)
    const std::string str = v.get<std::string>();
    if (str.find_first_of(",\"\r\n") == std::string::npos) return str;
    std::string q = "\"";
    for (const char ch : str) {
      if (ch == '"') q += '"';
      q += ch;
    }
    return q + '"';
  }
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  return v.dump();
}

}  // namespace

const std::vector<std::string>& TrialColumns() {
  static const std::vector<std::string> kColumns = {
      "pairing",     "striker",         "goalie",
      "trial_index", "shard",           "seed",
      "start_time",  "start_x",         "start_y",
      "outcome",     "cause",           "cycles",
      "shot",        "decision_cycle",  "decision_distance",
      "shot_margin", "cycles_to_steal", "model_shot_speed",
      "model_kicks", "shot_speed",      "kicks",
      "goalie_x",    "goalie_y"};
  return kColumns;
}

std::string TrialsCsv(const StudyConfig& config, const std::vector<TrialRecord>& trials) {
  std::string out;
  const auto& cols = TrialColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
  out += '\n';
  ForEachRow(config, trials, [&](const json& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i > 0) out += ',';
      out += CsvValue(r[i]);
    }
    out += '\n';
  });
  return out;
}

std::string TrialsJsonl(const StudyConfig& config, const std::vector<TrialRecord>& trials) {
  std::string out;
  const auto& cols = TrialColumns();
  ForEachRow(config, trials, [&](const json& r) {
    json o = json::object();
    for (std::size_t i = 0; i < cols.size(); ++i) o[cols[i]] = r[i];
    out += o.dump();
    out += '\n';
  });
  return out;
}

}  // namespace imbbop::experiment

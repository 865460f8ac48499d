#include "imbbop/experiment/results.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imbbop/experiment/result_set.h"
#include "imbbop/experiment/stats.h"

namespace imbbop::experiment {
namespace {

using json = nlohmann::ordered_json;

// a finite number as itself, anything else as null (JSON has no NaN or infinity)
json Num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

void CheckShape(const StudyConfig& config, const StudyResult& result) {
  if (result.cells.size() != config.strikers.size() * config.goalies.size()) {
    throw std::invalid_argument(
        fmt::format("study result has {} cells, the config {} strikers x {} goalies",
                    result.cells.size(), config.strikers.size(), config.goalies.size()));
  }
}

std::string_view NoiseModelName(NoiseModel m) {
  switch (m) {
    case NoiseModel::kPolar:
      return "polar";
    case NoiseModel::kPerComponent:
      return "per_component";
  }
  return "unknown";
}

json SpecList(const std::vector<agent::StrategySpec>& specs) {
  json out = json::array();
  for (const agent::StrategySpec& s : specs) {
    json e;
    e["label"] = s.Label();
    e["spec"] = s.ToString();
    out.push_back(std::move(e));
  }
  return out;
}

// a CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180)
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// a calibration table as JSON: one object per bin
json CalibrationJson(const std::vector<CalibrationRow>& rows) {
  json out = json::array();
  for (const CalibrationRow& r : rows) {
    json e;
    e["margin"] = r.label;
    e["shots"] = r.shots;
    e["goals"] = r.goals;
    e["goal_rate"] = Num(r.rate);
    e["wilson95"] = json::array({Num(r.wilson.lo), Num(r.wilson.hi)});
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<CalibrationRow> Rows(const std::array<int, kMarginBins>& shots,
                                 const std::array<int, kMarginBins>& goals) {
  std::vector<CalibrationRow> out;
  for (int k = 0; k < kMarginBins; ++k) {
    CalibrationRow r;
    r.bin = k;
    r.label = MarginBinLabel(k);
    r.shots = shots[k];
    r.goals = goals[k];
    r.rate = r.shots > 0 ? static_cast<double>(r.goals) / r.shots : 0.0;
    r.wilson = Wilson(r.goals, r.shots);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::string MarginBinLabel(int bin) {
  if (bin < 0 || bin >= kMarginBins) {
    throw std::invalid_argument(fmt::format("margin bin {} is not in 0..{}", bin, kMarginBins - 1));
  }
  if (bin == kMarginBins - 1) return "none";
  if (bin == 0) return fmt::format("<={}", kMarginBinMin);
  if (bin == kMarginBins - 2) return fmt::format(">={}", kMarginBinMax);
  return fmt::format("{}", kMarginBinMin + bin);
}

std::vector<CalibrationRow> CalibrationOf(const PairingResult& cell) {
  return Rows(cell.margin_shots, cell.margin_goals);
}

std::vector<GoalieCalibration> CalibrationByGoalie(const StudyConfig& config,
                                                   const StudyResult& result) {
  CheckShape(config, result);
  const std::size_t ng = config.goalies.size();
  std::vector<GoalieCalibration> out;
  for (std::size_t g = 0; g < ng; ++g) {
    std::array<int, kMarginBins> shots{}, goals{};
    for (std::size_t i = 0; i < config.strikers.size(); ++i) {
      const PairingResult& c = result.cells[i * ng + g];
      for (int k = 0; k < kMarginBins; ++k) {
        shots[k] += c.margin_shots[k];
        goals[k] += c.margin_goals[k];
      }
    }
    out.push_back({config.goalies[g], Rows(shots, goals)});
  }
  return out;
}

std::string TrialHashHex(std::uint64_t hash) {
  return fmt::format("{:016x}", hash);
}

std::vector<StrikerComparison> CompareStrikers(const StudyConfig& config,
                                               const StudyResult& result) {
  CheckShape(config, result);
  const std::size_t ns = config.strikers.size();
  const std::size_t ng = config.goalies.size();
  std::vector<StrikerComparison> out;
  for (std::size_t g = 0; g < ng; ++g) {
    // one family per goalie: its pairs, then Holm over their Fisher p-values
    const std::size_t first = out.size();
    std::vector<double> fisher;
    for (std::size_t a = 0; a < ns; ++a) {
      for (std::size_t b = a + 1; b < ns; ++b) {
        const PairingResult& ca = result.cells[a * ng + g];
        const PairingResult& cb = result.cells[b * ng + g];
        const ProportionTest t = TwoProportionZ(ca.goals, ca.attempts, cb.goals, cb.attempts);
        StrikerComparison c;
        c.goalie = g;
        c.a = a;
        c.b = b;
        c.rate_a = ca.goal_rate();
        c.rate_b = cb.goal_rate();
        c.z = t.z;
        c.p_z = t.p_value;
        c.p_fisher = FisherExactTwoSided(ca.goals, ca.attempts, cb.goals, cb.attempts);
        fisher.push_back(c.p_fisher);
        out.push_back(c);
      }
    }
    const std::vector<double> holm = HolmAdjust(fisher);
    for (std::size_t k = 0; k < holm.size(); ++k) out[first + k].p_holm = holm[k];
  }
  return out;
}

std::string StudyJson(const StudyConfig& config, const StudyResult& result, const StudyMeta& meta) {
  CheckShape(config, result);
  const std::size_t ng = config.goalies.size();
  json j;
  j["imbbop_version"] = meta.version;
  j["command"] = meta.command;
  j["profile"] = meta.profile;
  j["seed"] = config.seed;
  j["cycles_per_pairing"] = config.cycles_per_pairing;
  j["threads"] = config.threads;  // informational: the results do not depend on it

  const TrialSetup& s = config.setup;
  json setup;
  setup["start_distance"] = s.start_distance;
  setup["distance_jitter"] = s.distance_jitter;
  setup["angle_jitter"] = s.angle_jitter;
  setup["goalie_depth"] = s.goalie_depth;
  setup["trial_cycle_limit"] = s.trial_cycle_limit;
  setup["reset_cycles"] = s.reset_cycles;
  setup["shard_cycles"] = s.shard_cycles;
  j["setup"] = std::move(setup);

  json params;
  for (const ParamInfo& p : Params::Table())
    params[std::string(p.name)] = Num(config.params.*p.member);
  params["noise_model"] = NoiseModelName(config.params.noise_model);
  params["omni_dash"] = config.params.omni_dash;
  j["params"] = std::move(params);
  // server.conf keys the simulator does not use, as they were read
  json other = json::object();
  for (const auto& [key, value] : config.params.other) other[key] = value;
  j["params_other"] = std::move(other);

  j["strikers"] = SpecList(config.strikers);
  j["goalies"] = SpecList(config.goalies);

  json cells = json::array();
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    const PairingResult& c = result.cells[i];
    const Interval w = Wilson(c.goals, c.attempts);
    json e;
    e["striker"] = config.strikers[i / ng].Label();
    e["striker_spec"] = config.strikers[i / ng].ToString();
    e["goalie"] = config.goalies[i % ng].Label();
    e["goalie_spec"] = config.goalies[i % ng].ToString();
    e["cycles"] = c.cycles;
    e["attempts"] = c.attempts;
    e["goals"] = c.goals;
    e["caught"] = c.caught;
    e["missed"] = c.missed;
    e["timeouts"] = c.timeouts;
    e["shots"] = c.shots;
    e["mean_shot_distance_m"] = Num(c.mean_shot_distance());
    e["goal_rate"] = Num(c.goal_rate());
    e["wilson95"] = json::array({Num(w.lo), Num(w.hi)});
    json causes;
    for (int k = 0; k < kCauseCount; ++k)
      causes[std::string(CauseName(static_cast<Cause>(k)))] = c.causes[k];
    e["causes"] = std::move(causes);
    e["calibration"] = CalibrationJson(CalibrationOf(c));
    e["trial_hash"] = TrialHashHex(c.trial_hash);
    cells.push_back(std::move(e));
  }
  j["cells"] = std::move(cells);

  json by_goalie = json::array();
  for (const GoalieCalibration& g : CalibrationByGoalie(config, result)) {
    json e;
    e["goalie"] = g.goalie.Label();
    e["goalie_spec"] = g.goalie.ToString();
    e["calibration"] = CalibrationJson(g.rows);
    by_goalie.push_back(std::move(e));
  }
  j["calibration_by_goalie"] = std::move(by_goalie);

  json comparisons = json::array();
  for (const StrikerComparison& c : CompareStrikers(config, result)) {
    json e;
    e["goalie"] = config.goalies[c.goalie].Label();
    e["a"] = config.strikers[c.a].Label();
    e["b"] = config.strikers[c.b].Label();
    e["rate_a"] = Num(c.rate_a);
    e["rate_b"] = Num(c.rate_b);
    e["z"] = Num(c.z);
    e["p_z"] = Num(c.p_z);
    e["p_fisher"] = Num(c.p_fisher);
    e["p_holm"] = Num(c.p_holm);
    comparisons.push_back(std::move(e));
  }
  j["comparisons"] = std::move(comparisons);
  return j.dump(2) + "\n";
}

std::string StudyCsv(const StudyResult& result) {
  std::string out =
      "striker,goalie,cycles,attempts,goals,caught,missed,timeouts,goal_rate,wilson_lo,wilson_hi,"
      "mean_shot_distance_m";
  for (int k = 0; k < kCauseCount; ++k) out += fmt::format(",{}", CauseName(static_cast<Cause>(k)));
  out += '\n';
  for (const PairingResult& c : result.cells) {
    const Interval w = Wilson(c.goals, c.attempts);
    // {} prints a double in its shortest round-trip form
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", CsvField(c.striker.Label()),
                       CsvField(c.goalie.Label()), c.cycles, c.attempts, c.goals, c.caught,
                       c.missed, c.timeouts, c.goal_rate(), w.lo, w.hi, c.mean_shot_distance());
    for (int k = 0; k < kCauseCount; ++k) out += fmt::format(",{}", c.causes[k]);
    out += '\n';
  }
  return out;
}

void WriteFileAtomic(const std::string& path, std::string_view text) {
  // a name of this call's own (O_EXCL): two writers of one path never share a temporary file
  std::random_device rd;
  const std::string tmp =
      fmt::format("{}.{:08x}{:08x}.tmp", path, static_cast<unsigned>(rd()), static_cast<unsigned>(rd()));
  try {
    WriteNewFile(tmp, text);  // fsynced: on the disk before it takes the old file's place
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, e.what()));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(err)));
  }
}

namespace {

// "goals/attempts pct% [lo-hi]", its three parts
struct CellParts {
  std::string frac, pct, ci;
};

CellParts Parts(const PairingResult& r) {
  const Interval w = Wilson(r.goals, r.attempts);
  return {fmt::format("{}/{}", r.goals, r.attempts), fmt::format("{:.1f}%", 100.0 * r.goal_rate()),
          fmt::format("[{:.1f}-{:.1f}]", 100.0 * w.lo, 100.0 * w.hi)};
}

}  // namespace

std::string CellText(const PairingResult& cell) {
  const CellParts p = Parts(cell);
  return fmt::format("{} {} {}", p.frac, p.pct, p.ci);
}

std::string StudyTable(const StudyConfig& c, const StudyResult& r) {
  const std::size_t ng = c.goalies.size();
  std::vector<CellParts> cells;
  std::size_t fw = 0, pw = 0, cw = 0;
  for (const PairingResult& cell : r.cells) {
    cells.push_back(Parts(cell));
    fw = std::max(fw, cells.back().frac.size());
    pw = std::max(pw, cells.back().pct.size());
    cw = std::max(cw, cells.back().ci.size());
  }
  const std::string corner = "striker \\ goalie";
  std::size_t lw = corner.size();
  for (const agent::StrategySpec& s : c.strikers) lw = std::max(lw, s.Label().size());
  std::size_t colw = fw + 1 + pw + 1 + cw;
  for (const agent::StrategySpec& g : c.goalies) colw = std::max(colw, g.Label().size());

  std::string out = fmt::format("{:<{}}", corner, lw);
  for (const agent::StrategySpec& g : c.goalies) out += fmt::format("  {:<{}}", g.Label(), colw);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  out += '\n';
  for (std::size_t i = 0; i < c.strikers.size(); ++i) {
    std::string line = fmt::format("{:<{}}", c.strikers[i].Label(), lw);
    for (std::size_t j = 0; j < ng; ++j) {
      const CellParts& t = cells[i * ng + j];
      const std::string cell = fmt::format("{:>{}} {:>{}} {:<{}}", t.frac, fw, t.pct, pw, t.ci, cw);
      line += fmt::format("  {:<{}}", cell, colw);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line;
    out += '\n';
  }
  return out;
}

namespace {

// rows of cells as aligned text: the first column left-aligned, the others right-aligned
std::string Align(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w;
  for (const auto& r : rows) {
    if (w.size() < r.size()) w.resize(r.size(), 0);
    for (std::size_t k = 0; k < r.size(); ++k) w[k] = std::max(w[k], r[k].size());
  }
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t k = 0; k < r.size(); ++k) {
      line += k == 0 ? fmt::format("{:<{}}", r[k], w[k]) : fmt::format("  {:>{}}", r[k], w[k]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + '\n';
  }
  return out;
}

}  // namespace

std::string CauseTable(const StudyConfig& config, const StudyResult& result) {
  CheckShape(config, result);
  const std::size_t ng = config.goalies.size();
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"striker", "goalie", "attempts"});
  for (int k = 0; k < kCauseCount; ++k) rows[0].emplace_back(CauseName(static_cast<Cause>(k)));
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    const PairingResult& c = result.cells[i];
    std::vector<std::string> r = {config.strikers[i / ng].Label(), config.goalies[i % ng].Label(),
                                  fmt::format("{}", c.attempts)};
    for (int k = 0; k < kCauseCount; ++k) r.push_back(fmt::format("{}", c.causes[k]));
    rows.push_back(std::move(r));
  }
  return Align(rows);
}

std::string CalibrationTable(const StudyConfig& config, const StudyResult& result) {
  const std::vector<GoalieCalibration> cal = CalibrationByGoalie(config, result);
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"shot-margin"});
  for (const GoalieCalibration& g : cal) rows[0].push_back(g.goalie.Label());
  for (int k = 0; k < kMarginBins; ++k) {
    bool any = false;
    for (const GoalieCalibration& g : cal) any = any || g.rows[k].shots > 0;
    if (!any) continue;
    std::vector<std::string> r = {MarginBinLabel(k)};
    for (const GoalieCalibration& g : cal) {
      const CalibrationRow& c = g.rows[k];
      r.push_back(c.shots > 0 ? fmt::format("{}/{} {:.1f}%", c.goals, c.shots, 100.0 * c.rate)
                              : std::string("-"));
    }
    rows.push_back(std::move(r));
  }
  return Align(rows);
}

}  // namespace imbbop::experiment

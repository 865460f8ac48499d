#include "imbbop/experiment/results.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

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

}  // namespace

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
  setup["recover_stamina"] = s.recover_stamina;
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
    cells.push_back(std::move(e));
  }
  j["cells"] = std::move(cells);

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
      "mean_shot_distance_m\n";
  for (const PairingResult& c : result.cells) {
    const Interval w = Wilson(c.goals, c.attempts);
    // {} prints a double in its shortest round-trip form
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", CsvField(c.striker.Label()),
                       CsvField(c.goalie.Label()), c.cycles, c.attempts, c.goals, c.caught,
                       c.missed, c.timeouts, c.goal_rate(), w.lo, w.hi, c.mean_shot_distance());
  }
  return out;
}

void WriteFileAtomic(const std::string& path, std::string_view text) {
  const std::string tmp = path + ".tmp";
  const auto fail = [&](int err) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(err)));
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw fail(errno);
  int err = 0;
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), f) != text.size()) {
    err = errno != 0 ? errno : EIO;
  }
  if (std::fflush(f) != 0 && err == 0) err = errno;
  if (std::ferror(f) != 0 && err == 0) err = EIO;
  // on the disk before it takes the old file's place
  if (err == 0 && fsync(fileno(f)) != 0) err = errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err != 0) throw fail(err);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw fail(errno);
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

}  // namespace imbbop::experiment

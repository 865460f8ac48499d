// imbbop conformance: replay traces recorded from rcssserver and report the worst errors.
#include <fmt/core.h>

#include "commands.h"
#include "imbbop/io/trace.h"

namespace imbbop::cli {
namespace {

std::string Describe(const io::WorstError& w) {
  if (w.step == 0) return "0";
  return fmt::format("{:.2g} ({:.2f}x tol, step {}, {})", w.error, w.ratio, w.step, w.where);
}

}  // namespace

void AddConformance(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "conformance",
      "Replay conformance traces recorded from rcssserver 19 (JSON Lines, see\n"
      "tests/data/traces/FORMAT.md): build each trace's initial world from the rcss19 defaults\n"
      "plus the trace's server options, apply each cycle's trainer commands and then the\n"
      "players' commands, step, and compare with the server's fullstate. Prints per scenario the\n"
      "worst error in position, velocity, angle and stamina with the step where it happened.\n"
      "Exit status 1 if any error exceeds the server's print precision (6 significant digits)\n"
      "or a play mode, score or time differs, or the server's counters of the commands it\n"
      "accepted (kick, dash, turn, catch, move, turn_neck) differ from ours; 2 if a trace\n"
      "cannot be read.");
  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("traces", *files, "trace files (.jsonl)")->required();
  auto verbose = std::make_shared<bool>(false);
  cmd->add_flag("-q,--quiet", *quiet, "print only failing scenarios and the summary");
  cmd->add_flag("-v,--verbose", *verbose,
                "also print every value beyond tolerance, ours against the server's");
  cmd->callback([files, quiet, verbose] {
    // read every trace first, so a bad file is reported before any output
    std::vector<io::Trace> traces;
    for (const std::string& f : *files) {
      try {
        traces.push_back(io::LoadTrace(f));
      } catch (const io::TraceError& e) {
        throw InputError(e.what());
      }
    }
    int failed = 0;
    for (const io::Trace& t : traces) {
      io::ConformanceResult r;
      std::vector<std::string> log;
      try {
        r = io::ReplayTrace(t, *verbose ? &log : nullptr);
      } catch (const io::TraceError& e) {
        throw InputError(e.what());
      }
      const bool ok = r.passed();
      if (!ok) ++failed;
      if (ok && *quiet) continue;
      fmt::print("{} {} ({} steps)\n", ok ? "PASS" : "FAIL", r.scenario, r.steps);
      fmt::print("  pos {}\n  vel {}\n  angle {}\n  stamina {}\n", Describe(r.pos), Describe(r.vel),
                 Describe(r.angle), Describe(r.stamina));
      if (r.mode_mismatches > 0) {
        fmt::print("  mode/score/time differ in {} records, first at step {}: {}\n",
                   r.mode_mismatches, r.first_mode_mismatch, r.mode_detail);
      }
      if (r.count_mismatches > 0) {
        fmt::print("  accepted commands differ in {} records, first at step {}: {}\n",
                   r.count_mismatches, r.first_count_mismatch, r.count_detail);
      }
      for (const std::string& l : log) fmt::print("    {}\n", l);
    }
    fmt::print("{} of {} scenarios within tolerance\n", traces.size() - failed, traces.size());
    if (failed > 0) throw CheckFailed(fmt::format("{} scenario(s) beyond tolerance", failed));
  });
}

}  // namespace imbbop::cli

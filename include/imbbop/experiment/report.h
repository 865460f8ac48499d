// The reproduction's report (report.md) and its findings, built from the studies' results: the
// command-line program only runs the studies and writes the files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/findings.h"

namespace imbbop::experiment {

// One study as the report sees it.
struct ReportStudy {
  std::string profile;  // parameter profile name, e.g. "era1999"
  StudyConfig config;   // what was run
  StudyResult result;   // what came out
};

// Everything the report is built from.
struct ReportInput {
  std::string command;               // the command line that produced it
  std::string version;               // imbbop's version
  std::vector<ReportStudy> studies;  // the paper's 5 x 3 studies (at least one)
  std::size_t primary = 0;           // index into studies: the study the findings are read on
  std::optional<ReportStudy> distance_sweep;      // distance(d) strikers (finding 3), if run
  std::optional<ReportStudy> margin_steal_sweep;  // imbbop(margin,steal) strikers, if run
  bool figure = false;                            // figure2.png was drawn
  std::string figure_error;                       // why it was not ("" if it was)
  FindingOptions findings;  // alpha and the non-inferiority margin (proportion)
  // the Table 1 section (experiment/games.h GamesMarkdown), placed before "What differs from
  // the paper"; "" leaves it out
  std::string games_markdown;
};

// The report and what it was built from.
struct Report {
  std::string markdown;                        // report.md
  std::vector<std::vector<Finding>> findings;  // per study (studies order); finding 3 on the
                                               // distance sweep for the primary study
  std::vector<ThresholdGrid> grids;            // the margin x steal sweep per goalie (or none)
  std::vector<std::string> summary;            // the lines the CLI prints, one finding each
};

// Builds the report; throws std::invalid_argument without studies, with primary out of range,
// or if a study lacks the paper's strategies (EvaluateFindings).
Report BuildReport(const ReportInput& in);

// Findings as a JSON array text: id, claim, test, verdict, comparisons (structured), context,
// evidence, notes.
std::string FindingsJson(const std::vector<Finding>& findings);

// Margin x steal grids as a JSON array text: per goalie the margins and steals (cycles), the
// best cell, the paper's cell and its comparison with the best.
std::string GridsJson(const StudyConfig& config, const StudyResult& result,
                      const std::vector<ThresholdGrid>& grids);

}  // namespace imbbop::experiment

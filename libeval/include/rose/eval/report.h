#pragma once

// rose-bench report: tables, charts, pictures and machine-readable results for a set of benchmark
// runs of one catalog.
//
//   report.md     the summary table (rows = runs, column groups = split labels with EPE and
//                 Bad 3.0, then memory and time) under the hardware, protocol and what each
//                 column's pairs are, each published table in a block of its own, and per-split
//                 details
//   table.tex     the summary tables for a paper (booktabs): the measured one, then each
//                 published one
//   report.html   self-contained: the table, inline SVG charts (grouped bars per split, error
//                 curves bad-t over t, robustness curves of each metric against each weather's
//                 and rig corruption's physical severity, training curves of rose-train
//                 checkpoints) and embedded PNG panels of best and worst pairs
//   results.csv   one row per run x split x metric x aggregation
//   results.json  the same rows as objects {run, weather, metric, value, aggregation}
//
// Every table says which aggregation it shows; results.* hold both.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/training_log.h"
#include "rose/eval/column_sources.h"
#include "rose/eval/evaluation_protocol.h"
#include "rose/eval/metrics.h"
#include "rose/eval/published_results.h"
#include "rose/eval/run_results.h"

namespace rose::eval {

// The formats a report is written in: "md", "html", "csv", "tex", "json" (the files above).
const std::vector<std::string>& report_formats();
// Throws core::UsageError naming the first of `formats` that is none of report_formats().
void require_report_formats(const std::vector<std::string>& formats);

struct ReportOptions {
  std::vector<std::string> runs;  // benchmark names, in row order
  std::filesystem::path output_folder;
  std::vector<std::string> formats = report_formats();
  Aggregation aggregation = Aggregation::kImageMean;
  Region region = Region::kAll;
  std::vector<PublishedTable> published;  // comparison rows
  bool panels = true;                     // pictures in report.html
  // Put runs scored under different protocols (evaluation_protocol.h) in one table; without it
  // such a report is a UsageError naming the runs and their protocols.
  bool mixed_protocols = false;
};

// The training behind a reported run, when it scored a checkpoint that a training run of the
// catalog wrote (found by its weights hash): its loss per step and its validation scores.
struct TrainingCurves {
  std::string run;  // the benchmark run it belongs to
  catalog::TrainingRunRecord training;
  int checkpoint_step = 0;  // the step of the checkpoint the run scored
  std::vector<catalog::LoggedStep> steps;
  std::map<int, std::vector<catalog::ValidationScore>> validations;
};

// One weather or rig corruption scored at several severities: its split labels with the physical
// value each stands for (the preset's `axis` parameter as the renditions were made, --set
// overrides included), in increasing order of that value. report.html draws each metric of
// every run against it.
struct RobustnessPoint {
  std::string label;  // "syn-fog-s1", "rig-vshift", ...
  int severity = 0;
  double value = 0.0;  // on the axis: 300 (m of visibility), 2 (px of vertical shift), ...
};
struct RobustnessFamily {
  std::string weather;     // "fog", "rig-vshift", ...
  std::string translator;  // of its renditions: "fog", "turbo-night", ...
  std::string axis_label;  // "visibility (m)"; "severity" where the preset has no axis
  std::vector<RobustnessPoint> points;
};

struct ReportModel {
  std::string catalog;  // the catalog's path
  std::vector<RunResults> runs;
  std::vector<SuiteColumn> columns;             // suite columns, then weather-then-severity
  std::map<std::string, ColumnSource> sources;  // by split key: what each column's pairs are
  std::vector<PublishedTable> published;
  Aggregation aggregation = Aggregation::kImageMean;
  Region region = Region::kAll;
  std::vector<TrainingCurves> training;       // report.html draws them
  std::vector<RobustnessFamily> robustness;   // ... and these, where 2 or more severities
  std::vector<EvaluationProtocol> protocols;  // per run, in the order of `runs`
};

ReportModel build_report_model(catalog::Catalog& catalog, const ReportOptions& options);

// Writes the requested formats atomically; returns the files written. Throws UsageError for an
// unknown format.
std::vector<std::filesystem::path> write_report(catalog::Catalog& catalog,
                                                const ReportOptions& options);

}  // namespace rose::eval

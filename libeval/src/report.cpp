#include "rose/eval/report.h"

#include <algorithm>

#include "robustness_curves.h"
#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/text_list.h"
#include "rose/eval/report_writers.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

// Runs that scored weights a training run of this catalog wrote as a checkpoint (the benchmark
// and the checkpoint record the same weights hash, wherever the file was moved since).
std::vector<TrainingCurves> training_curves(catalog::Catalog& catalog,
                                            const std::vector<RunResults>& runs) {
  const catalog::TrainingLog log(catalog);
  const std::vector<catalog::TrainingRunRecord> trainings = log.runs();
  std::vector<TrainingCurves> curves;
  for (const RunResults& run : runs) {
    if (run.benchmark.weights_hash.empty()) continue;
    const auto checkpoint = log.checkpoint_with(run.benchmark.weights_hash);
    if (!checkpoint) continue;
    for (const catalog::TrainingRunRecord& training : trainings) {
      if (training.id != checkpoint->training_run) continue;
      curves.push_back({run.benchmark.name, training, checkpoint->step, log.steps(training.id),
                        log.validations(training.id)});
      break;
    }
  }
  return curves;
}

}  // namespace

ReportModel build_report_model(catalog::Catalog& catalog, const ReportOptions& options) {
  if (options.runs.empty()) throw core::UsageError("a report needs at least one run (--runs)");
  ReportModel model;
  model.catalog = catalog.path().string();
  for (const std::string& name : options.runs)
    model.runs.push_back(load_run_results(catalog, name, options.region));
  model.sources = column_sources(catalog, model.runs);
  model.columns = report_columns(model.runs, weather_then_severity(model.sources));
  model.published = options.published;
  model.aggregation = options.aggregation;
  model.region = options.region;
  model.training = training_curves(catalog, model.runs);
  model.robustness = robustness_families(catalog, model.runs);
  for (const RunResults& run : model.runs) model.protocols.push_back(run_protocol(run));
  for (std::size_t i = 1; i < model.runs.size() && !options.mixed_protocols; ++i)
    if (!scored_alike(model.protocols[0], model.protocols[i]))
      throw core::UsageError(
          "runs scored under different protocols: " + model.runs[0].benchmark.name + " (" +
          model.protocols[0].describe() + ") and " + model.runs[i].benchmark.name + " (" +
          model.protocols[i].describe() +
          "); score them alike, or give --mixed-protocols to put them in one "
          "table with each run's protocol printed");
  return model;
}

const std::vector<std::string>& report_formats() {
  static const std::vector<std::string> formats = {"md", "html", "csv", "tex", "json"};
  return formats;
}

void require_report_formats(const std::vector<std::string>& formats) {
  const std::vector<std::string>& known = report_formats();
  for (const std::string& format : formats)
    if (std::find(known.begin(), known.end(), format) == known.end())
      throw core::UsageError("unknown report format '" + format + "' (" +
                             core::joined(known, ", ") + ")");
}

std::vector<fs::path> write_report(catalog::Catalog& catalog, const ReportOptions& options) {
  require_report_formats(options.formats);
  const auto wants = [&](const char* format) {
    return std::find(options.formats.begin(), options.formats.end(), format) !=
           options.formats.end();
  };

  const ReportModel model = build_report_model(catalog, options);
  fs::create_directories(options.output_folder);
  std::vector<fs::path> written;
  const auto write = [&](const char* name, const std::string& text) {
    const fs::path path = options.output_folder / name;
    core::write_file_atomically(path, text);
    written.push_back(path);
  };
  if (wants("md")) write("report.md", markdown_report(model));
  if (wants("tex")) write("table.tex", latex_table(model));
  if (wants("csv")) write("results.csv", results_csv(model));
  if (wants("json")) write("results.json", results_json(model));
  if (wants("html")) {
    const PanelSet panels =
        options.panels ? make_qualitative_panels(catalog, model.runs) : PanelSet{};
    write("report.html", html_report(model, panels));
  }
  return written;
}

}  // namespace rose::eval

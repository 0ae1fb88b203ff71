// The option tables of docs/ are the tables the code declares (rose/core/option_table.h): each
// sits in its document between `<!-- option table: NAME -->` and `<!-- end of option table -->`.
// ROSE_UPDATE_DOCS=1 writes them there instead of comparing (then review the diff).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rose/catalog/catalog_selection.h"
#include "rose/catalog/index_request.h"
#include "rose/data/sample_request.h"
#include "rose/eval/benchmark_request.h"
#include "rose/eval/metrics_request.h"
#include "rose/eval/predict_request.h"
#include "rose/eval/predictor_parameters.h"
#include "rose/eval/report_request.h"
#include "rose/translate/contact_sheet.h"
#include "rose/translate/rendition_export.h"
#include "rose/translate/synthesis_request.h"
#ifdef ROSE_WITH_TORCH
#include "rose/model/checkpoint_export.h"
#include "rose/model/foundation_model_config.h"
#include "rose/model/legacy_checkpoint.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/rose_config.h"
#include "rose/train/recipe_fidelity.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_run_request.h"
#include "rose/train/training_status.h"
#endif

namespace rose {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// Compares (or, with ROSE_UPDATE_DOCS=1, writes) the table `name` of docs/`document`.
void expect_documented(const std::string& document, const std::string& name,
                       const std::string& table) {
  const fs::path path = fs::path(ROSE_SOURCE_DIR) / "docs" / document;
  std::string text = read_text(path);
  const std::string open = "<!-- option table: " + name + " -->\n";
  const std::string close = "<!-- end of option table -->";
  const std::size_t start = text.find(open);
  ASSERT_NE(start, std::string::npos) << path << " has no '" << open << "'";
  const std::size_t body = start + open.size();
  const std::size_t end = text.find(close, body);
  ASSERT_NE(end, std::string::npos) << path << ": '" << open << "' is not closed";
  if (const char* update = std::getenv("ROSE_UPDATE_DOCS"); update && std::string(update) == "1") {
    text.replace(body, end - body, table);
    std::ofstream(path) << text;
    return;
  }
  EXPECT_EQ(text.substr(body, end - body), table)
      << path << ": the table " << name << " is not the code's; ROSE_UPDATE_DOCS=1 rewrites it";
}

TEST(OptionDocs, RoseSynthRunIsDocumentedAsDeclared) {
  expect_documented("weather.md", "rose-synth run",
                    translate::synthesis_request_options().markdown(true));
}

TEST(OptionDocs, RoseSynthSampleIsDocumentedAsDeclared) {
  expect_documented("datasets.md", "rose-synth sample",
                    data::sample_request_options().markdown(true));
}

TEST(OptionDocs, RoseSynthIndexIsDocumentedAsDeclared) {
  expect_documented("datasets.md", "rose-synth index",
                    catalog::index_request_options().markdown(true));
}

TEST(OptionDocs, RoseSynthExportAndPreviewAreDocumentedAsDeclared) {
  expect_documented("weather.md", "rose-synth export",
                    translate::export_request_options().markdown(true));
  expect_documented("weather.md", "rose-synth preview",
                    translate::preview_request_options().markdown(true));
}

TEST(OptionDocs, RoseSynthListIsDocumentedAsDeclared) {
  expect_documented("datasets.md", "rose-synth list",
                    catalog::catalog_selection_options().markdown(true));
}

TEST(OptionDocs, RoseBenchRunIsDocumentedAsDeclared) {
  expect_documented("benchmark.md", "rose-bench run",
                    eval::benchmark_request_options().markdown(true));
}

TEST(OptionDocs, RoseBenchPredictIsDocumentedAsDeclared) {
  expect_documented("benchmark.md", "rose-bench predict",
                    eval::predict_request_options().markdown(true));
}

TEST(OptionDocs, RoseBenchMetricsIsDocumentedAsDeclared) {
  expect_documented("benchmark.md", "rose-bench metrics",
                    eval::metrics_request_options().markdown(true));
}

TEST(OptionDocs, RoseBenchReportIsDocumentedAsDeclared) {
  expect_documented("benchmark.md", "rose-bench report",
                    eval::report_request_options().markdown(true));
}

TEST(OptionDocs, EachPredictorsParametersAreDocumentedAsDeclared) {
  expect_documented("benchmark.md", "sgbm parameters",
                    eval::sgbm_parameter_options().markdown(false));
  expect_documented("benchmark.md", "dir parameters",
                    eval::directory_parameter_options().markdown(false));
  expect_documented("benchmark.md", "raft-stereo parameters",
                    eval::raft_stereo_parameter_options().markdown(false));
  expect_documented("benchmark.md", "rose parameters",
                    eval::rose_parameter_options().markdown(false));
  expect_documented("benchmark.md", "torchscript parameters",
                    eval::torchscript_parameter_options().markdown(false));
}

#ifdef ROSE_WITH_TORCH
TEST(OptionDocs, TheRecipeKeysAreDocumentedAsDeclared) {
  expect_documented("training.md", "training recipe",
                    train::training_recipe_options().markdown(false));
  expect_documented("training.md", "training recipe, augment",
                    train::training_augment_options().markdown(false));
  expect_documented("training.md", "training recipe, loss",
                    train::training_loss_options().markdown(false));
}

TEST(OptionDocs, RoseTrainsCommandsAreDocumentedAsDeclared) {
  expect_documented("training.md", "rose-train run",
                    train::training_run_request_options().markdown(true));
  expect_documented("training.md", "rose-train status",
                    train::training_status_request_options().markdown(true));
  expect_documented("training.md", "rose-train describe",
                    train::recipe_description_request_options().markdown(true));
  expect_documented("training.md", "rose-train export",
                    model::checkpoint_export_request_options().markdown(true));
  expect_documented("training.md", "rose-train upgrade-checkpoint",
                    model::checkpoint_upgrade_request_options().markdown(true));
}

TEST(OptionDocs, TheNetworkConfigurationsAreDocumentedAsDeclared) {
  expect_documented("formats.md", "RAFT-Stereo config",
                    model::raft_stereo_config_options().markdown(false));
  expect_documented("formats.md", "foundation model config",
                    model::foundation_model_config_options().markdown(false));
  expect_documented("formats.md", "RoSe config", model::rose_config_options().markdown(false));
}
#endif

}  // namespace
}  // namespace rose

#include "rose/train/training_status.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

TEST(TrainingStatus, WrittenAndReadBackIsTheSameStatus) {
  TrainingStatus status;
  status.name = "sample-self";
  status.step_kind = "self";
  status.state = "stopped";
  status.reason = "a full disk";
  status.step = 40;
  status.steps = 60;
  status.loss = 0.25;
  status.lr = 2e-5;
  status.samples_per_s = 1.5;
  status.eta_s = 30.0;
  status.skipped_examples = 2;
  status.modules = {{"enhance_block", {{"source", "initial"}}}};
  status.ground_truth_depth_renditions = 3;
  status.last_checkpoint = "/runs/x/last.ckpt";
  ValidationRecord validation;
  validation.step = 40;
  validation.modules_run = {"enhance_block"};
  validation.splits["syn-fog"] = SplitScore{4, 1.25, 12.5};
  validation.splits["no-labels"] = SplitScore{0, std::nullopt, std::nullopt};
  status.validation = validation;

  const TrainingStatus again = training_status_from_json(to_json(status), "status.json");
  EXPECT_EQ(to_json(again), to_json(status));
  ASSERT_TRUE(again.validation);
  EXPECT_EQ(again.validation->splits.at("syn-fog").epe, 1.25);
  EXPECT_FALSE(again.validation->splits.at("no-labels").bad_3);
  EXPECT_EQ(again.skipped_examples, 2u);

  // No validation yet: an empty record in the file, none in memory.
  status.validation.reset();
  EXPECT_FALSE(training_status_from_json(to_json(status), "status.json").validation);
}

TEST(TrainingStatus, ADamagedFileIsNamedWithItsKey) {
  testing::TemporaryFolder folder;
  EXPECT_THROW(read_training_status(folder.path()), core::FileError);
  for (const auto& [text, words] : std::vector<std::pair<std::string, std::string>>{
           {R"({"skipped_examples": -1})", "its skipped_examples is not a whole number"},
           {R"({"validation": {"splits": {"fog": {"epe": "low"}}}})", "its epe is not a number"},
           {R"({"validation": {"modules_run": [1]}})", "its modules_run is not a list of names"},
           {R"({"modules": [1]})", "its modules is not an object"},
           {"{", "unreadable status"}}) {
    testing::write_text(folder / "status.json", text);
    try {
      read_training_status(folder.path());
      ADD_FAILURE() << text;
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), folder / "status.json");
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace rose::train

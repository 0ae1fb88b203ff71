#include "rose/train/training_status.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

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
  status.modules = {{"enhance_block", model::ModuleSource{}}};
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
           {R"({"modules": {"fnet": {"source": "borrowed"}}})",
            "'borrowed' is no source of weights"},
           {"{", "not readable JSON"},
           // What the trainer always writes is there, and a state it writes.
           {"{}", "not a training status: it has no 'name'"},
           {R"({"name": "x", "step_kind": "self", "state": "paused", "step": 1, "steps": 2})",
            "its state 'paused' is not running, stopped or finished"},
           {std::string(65, '[') + std::string(65, ']'), "JSON nested deeper than 64 levels"}}) {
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

// A status that says running is a live run's only while a process holds the run's lock, which
// the kernel lets go however the process ends (kill -9 included).
TEST(TrainingStatus, ARunningStatusWithoutItsLockHolderReadsAsInterrupted) {
  testing::TemporaryFolder folder;
  TrainingStatus status;
  status.name = "sample-self";
  status.step_kind = "self";
  status.state = "running";
  testing::write_text(folder / "status.json", to_json(status).dump());
  EXPECT_FALSE(run_lock_held(folder.path()));
  const TrainingStatus dead = read_training_status(folder.path());
  EXPECT_EQ(dead.state, "interrupted");
  EXPECT_NE(dead.reason.find("killed or crashed"), std::string::npos) << dead.reason;

  const int lock = ::open(run_lock_path(folder.path()).c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(lock, 0);
  ASSERT_EQ(::flock(lock, LOCK_EX | LOCK_NB), 0);
  EXPECT_TRUE(run_lock_held(folder.path()));
  EXPECT_EQ(read_training_status(folder.path()).state, "running");
  ::close(lock);
  EXPECT_EQ(read_training_status(folder.path()).state, "interrupted");
}

// A run's folder is known by its status or its lock, for its last.ckpt and its step checkpoints.
TEST(TrainingStatus, ARunsCheckpointsAreKnownByTheirFolder) {
  testing::TemporaryFolder folder;
  fs::create_directories(folder / "run" / "checkpoints");
  fs::create_directories(folder / "loose");
  testing::write_text(folder / "run" / "status.json", "{}");
  EXPECT_EQ(run_folder_of(folder / "run" / "last.ckpt"), folder / "run");
  EXPECT_EQ(run_folder_of(folder / "run" / "checkpoints" / "step-000001.ckpt"), folder / "run");
  EXPECT_EQ(run_folder_of(folder / "loose" / "a.ckpt"), fs::path());
  EXPECT_EQ(run_folder_of(folder / "loose" / "checkpoints" / "a.ckpt"), fs::path());
}

}  // namespace
}  // namespace rose::train

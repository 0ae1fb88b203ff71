// rose-train end to end on the built-in street scene and its renditions: each step runs and writes
// checkpoints rose-bench reads, a resumed or killed run ends with the same weights as an
// uninterrupted one, two processes equal one with the doubled batch, and bad input fails by name
// before any compute.

#include <SQLiteCpp/SQLiteCpp.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <torch/cuda.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "rose/catalog/catalog.h"
#include "rose/catalog/training_log.h"
#include "rose/data/dataset_manifest.h"
#include "rose/model/checkpoint.h"
#include "rose_train_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::recipe;
using testing::run_command;
using testing::TemporaryFolder;
using testing::train;

// A small scene (4 pairs of 160x64) with night, fog and rain renditions, shared by the tests.
class RoseTrainTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    testing::index_scene_with_renditions(folder_->path(), 4, "night,fog,rain");
  }
  static void TearDownTestSuite() { delete folder_; }

  static std::string catalog() { return (folder_->path() / "c.db").string(); }
  static fs::path path(const std::string& name) { return folder_->path() / name; }

  // The options every test run shares: the small network on 128x64 crops, 3 iterations.
  static std::string common(const std::string& out, int steps) {
    return " --quiet --out " + path(out).string() + " --set catalog=" + catalog() +
           " --set crop=128,64 --set train_iterations=3 --set validation_iterations=3 --set "
           "steps=" +
           std::to_string(steps) +
           " --set checkpoint_every=1 --set validate_every=0 --set threads=1";
  }

  static std::string weights_hash(const std::string& out) {
    return model::weights_hash(model::load_checkpoint(path(out) / "last.ckpt").weights);
  }

  static const std::string& pretrained() {
    static const std::string checkpoint = [] {
      const auto result =
          run_command(train("run --manifest " + recipe("sample-pretrain") + common("pretrain", 3)));
      EXPECT_EQ(result.exit_code, 0) << result.err;
      return (path("pretrain") / "last.ckpt").string();
    }();
    return checkpoint;
  }

  // Files below `folder` named as temporaries of atomic writes.
  static int temporaries_under(const fs::path& folder) {
    int count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      if (entry.path().filename().string().find(".rose-tmp") != std::string::npos) ++count;
    return count;
  }

  static TemporaryFolder* folder_;
};
TemporaryFolder* RoseTrainTest::folder_ = nullptr;

TEST_F(RoseTrainTest, PretrainWritesCheckpointsStatusAndTheCatalogLog) {
  const std::string checkpoint = pretrained();
  EXPECT_TRUE(fs::exists(path("pretrain") / "checkpoints" / "step-000003.ckpt"));
  EXPECT_TRUE(fs::exists(checkpoint));
  const auto status = run_command(train("status --json --out " + path("pretrain").string()));
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const nlohmann::json json = nlohmann::json::parse(status.out);
  for (const char* key : {"step", "steps", "loss", "lr", "samples_per_s", "eta_s", "validation"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["step"], 3);
  EXPECT_EQ(json["state"], "finished");
  EXPECT_TRUE(std::isfinite(json["loss"].get<double>()));
  const auto text = run_command(train("status --out " + path("pretrain").string()));
  EXPECT_NE(text.out.find("step 3 of 3"), std::string::npos) << text.out;

  // rose-bench reads it as it is.
  const fs::path left = folder_->path() / "sample" / "training" / "image_2" / "000000_10.png";
  const fs::path right = folder_->path() / "sample" / "training" / "image_3" / "000000_10.png";
  const auto predicted =
      run_command(std::string(ROSE_BENCH_EXECUTABLE) + " predict --predictor rose:" + checkpoint +
                  " --param iters=2 --left " + left.string() + " --right " + right.string() +
                  " --out " + path("d.pfm").string());
  EXPECT_EQ(predicted.exit_code, 0) << predicted.err;

  // The catalog has the run and its steps.
  SQLite::Database database(catalog(), SQLite::OPEN_READONLY);
  EXPECT_EQ(database
                .execAndGet("SELECT count(*) FROM training_steps s JOIN training_runs r ON "
                            "r.id = s.training_run_id WHERE r.out_dir LIKE '%/pretrain'")
                .getInt(),
            3);
  // And each checkpoint's weights, by which a benchmark of one finds the run (report.h).
  catalog::Catalog read_back(catalog(), catalog::CatalogAccess::kReadOnly);
  const auto written = catalog::TrainingLog(read_back).checkpoint_with(weights_hash("pretrain"));
  ASSERT_TRUE(written);
  EXPECT_EQ(written->step, 3);
}

// --stop-after ends the process after some updates, as a kill would, and the same command goes
// on from there. That the resumed run ends with the weights of one never stopped, and that a
// finished run run again changes nothing, is tested in this process (tests/train/trainer_test.cc);
// which checkpoint a run resumes from, and the refusals of another recipe's or another network's
// run, where they are decided (tests/train/resume_plan_test.cc).
TEST_F(RoseTrainTest, StopAfterEndsTheProcessAndTheSameCommandGoesOn) {
  const std::string resumed =
      train("run --manifest " + recipe("sample-pretrain") + common("resumed", 4));
  const auto first = run_command(resumed + " --stop-after 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto status = [] {
    return nlohmann::json::parse(
        run_command(train("status --json --out " + path("resumed").string())).out);
  };
  EXPECT_EQ(status()["step"], 2);
  EXPECT_EQ(status()["state"], "stopped");
  const auto second = run_command(resumed);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(status()["step"], 4);
  EXPECT_EQ(status()["state"], "finished");
}

// Where and in which precision a run trains comes from the recipe: an explicit cpu is the default
// bit for bit in a CPU build, CUDA where the build has none is a usage error naming the build,
// fp16 autocast is refused off CUDA, and bf16 autocast trains on the CPU close to fp32.
TEST_F(RoseTrainTest, TheDeviceAndPrecisionComeFromTheRecipe) {
  const std::string pretrain = "run --manifest " + recipe("sample-pretrain");
  ASSERT_EQ(run_command(train(pretrain + common("device-default", 3))).exit_code, 0);
  const auto on_cpu = run_command(train(pretrain + common("device-cpu", 3) + " --set device=cpu"));
  ASSERT_EQ(on_cpu.exit_code, 0) << on_cpu.err;
  EXPECT_EQ(weights_hash("device-default"), weights_hash("device-cpu"));

  if (!torch::cuda::is_available()) {
    const auto cuda =
        run_command(train(pretrain + common("device-cuda", 1) + " --set device=cuda"));
    EXPECT_EQ(cuda.exit_code, 2) << cuda.err;
    EXPECT_NE(cuda.err.find("device cuda: this"), std::string::npos) << cuda.err;
    EXPECT_FALSE(fs::exists(path("device-cuda") / "last.ckpt"));
    const auto half = run_command(train(pretrain + common("fp16", 1) + " --set precision=fp16"));
    EXPECT_EQ(half.exit_code, 2) << half.err;
    EXPECT_NE(half.err.find("fp16 runs on CUDA only"), std::string::npos) << half.err;
  }
  const auto unknown = run_command(train(pretrain + common("device-gpu", 1) + " --set device=gpu"));
  EXPECT_EQ(unknown.exit_code, 1) << unknown.err;  // a recipe value, named with its manifest
  EXPECT_NE(unknown.err.find("device: unknown device 'gpu' (cpu, cuda, auto)"), std::string::npos)
      << unknown.err;

  const auto bf16 = run_command(train(pretrain + common("bf16", 3) + " --set precision=bf16"));
  ASSERT_EQ(bf16.exit_code, 0) << bf16.err;
  EXPECT_NE(weights_hash("bf16"), weights_hash("device-default"));  // autocast did run
  const auto loss_of = [&](const std::string& out) {
    return nlohmann::json::parse(
               run_command(train("status --json --out " + path(out).string())).out)["loss"]
        .get<double>();
  };
  const double fp32_loss = loss_of("device-default"), bf16_loss = loss_of("bf16");
  EXPECT_TRUE(std::isfinite(bf16_loss));
  // The stated tolerance (docs/training.md): the last loss within 5 % of fp32's.
  EXPECT_NEAR(bf16_loss, fp32_loss, 0.05 * fp32_loss);
  const model::Checkpoint checkpoint = model::load_checkpoint(path("bf16") / "last.ckpt");
  EXPECT_EQ(checkpoint.training["recipe"]["precision"], "bf16");
  for (const auto& [name, tensor] : checkpoint.weights) {
    if (tensor.is_floating_point()) {
      EXPECT_EQ(tensor.scalar_type(), torch::kFloat) << name;
    }
  }
}

TEST_F(RoseTrainTest, AKilledRunResumesToTheSameWeights) {
  const std::string straight =
      train("run --manifest " + recipe("sample-pretrain") + common("uncut", 5));
  ASSERT_EQ(run_command(straight).exit_code, 0);
  const std::string command =
      train("run --manifest " + recipe("sample-pretrain") + common("killed", 5));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path second = path("killed") / "checkpoints" / "step-000002.ckpt";
  for (int i = 0; i < 600 && !fs::exists(second); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(fs::exists(second));
  const auto resumed = run_command(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(weights_hash("uncut"), weights_hash("killed"));
  EXPECT_EQ(temporaries_under(path("killed")), 0) << "a killed write's temporary stayed";
}

// A status.json of the wrong types, or garbage that is no status at all, is named, not printed as
// if it were a status.
TEST_F(RoseTrainTest, ADamagedStatusIsNamedNotPrinted) {
  fs::create_directories(path("damaged"));
  for (const auto& [text, words] : std::vector<std::pair<std::string, std::string>>{
           {R"({"step": "three", "steps": 5})", "its step is not a whole number"},
           {R"([1, 2])", "not a training status"},
           {R"({"state": 7})", "its state is not a string"},
           {R"({"garbage": true})", "not a training status: it has no 'name'"},
           {"\x01\x02 not json", "not readable JSON"}}) {
    testing::write_text(path("damaged") / "status.json", text);
    for (const char* flag : {" --json", ""}) {
      const auto result = run_command(train("status --out " + path("damaged").string() + flag));
      EXPECT_EQ(result.exit_code, 1) << text;
      EXPECT_NE(result.err.find(words), std::string::npos) << text << "\n" << result.err;
      EXPECT_EQ(result.out, "") << text;
    }
  }
}

// A status that says running is a live run's only while a process holds the run's lock: a run
// killed with kill -9 (which leaves "running" in its status.json) reads as interrupted.
TEST_F(RoseTrainTest, TheStatusOfAKilledRunSaysInterruptedNotRunning) {
  pretrained();
  fs::create_directories(path("dead"));
  nlohmann::json status =
      nlohmann::json::parse(testing::read_bytes(path("pretrain") / "status.json"));
  status["state"] = "running";
  testing::write_text(path("dead") / "status.json", status.dump());
  auto result = run_command(train("status --out " + path("dead").string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("): interrupted, step 3 of 3"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("interrupted: the process ended without finishing the run"),
            std::string::npos)
      << result.out;
  // While a process holds the lock, as a training run does, the run is running.
  const int lock = ::open((path("dead") / ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(lock, 0);
  ASSERT_EQ(::flock(lock, LOCK_EX | LOCK_NB), 0);
  result = run_command(train("status --json --out " + path("dead").string()));
  ::close(lock);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["state"], "running") << result.out;
}

// A learning rate that makes the weights explode stops the run with the step and the reason
// instead of writing weights or losses that are not numbers.
TEST_F(RoseTrainTest, ARunWhoseLossTurnsNonFiniteStops) {
  const auto result = run_command(train("run --manifest " + recipe("sample-pretrain") +
                                        common("diverged", 4) + " --set lr=1e30"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("not finite"), std::string::npos) << result.err;
  const nlohmann::json status =
      nlohmann::json::parse(testing::read_bytes(path("diverged") / "status.json"));
  EXPECT_EQ(status["state"], "stopped");
  if (fs::exists(path("diverged") / "last.ckpt")) {
    for (const auto& [name, tensor] :
         model::load_checkpoint(path("diverged") / "last.ckpt").weights)
      EXPECT_TRUE(torch::isfinite(tensor).all().item<bool>()) << name;
  }
}

// Another writer holding the catalog past its busy timeout does not stop a training: the steps
// are logged once it lets go.
TEST_F(RoseTrainTest, ABusyCatalogDelaysTheLogAndLosesNothing) {
  const std::string command = train("run --manifest " + recipe("sample-pretrain") +
                                    common("busy", 8) + " --set log_every=1");
  const fs::path log = path("busy.log");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl("/bin/sh", "sh", "-c",
          ("ROSE_CATALOG_BUSY_TIMEOUT_MS=500 exec " + command + " 2>" + log.string()).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path status = path("busy") / "status.json";
  for (int i = 0; i < 1200 && !fs::exists(status); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  {
    // Held until the run has met it (it says so), however slow its steps are on this machine.
    SQLite::Database holder(catalog(), SQLite::OPEN_READWRITE);
    holder.exec("BEGIN EXCLUSIVE");
    for (int i = 0; i < 1200 && testing::read_bytes(log).find("is busy") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    holder.exec("ROLLBACK");
  }
  int exit_status = 0;
  waitpid(child, &exit_status, 0);
  const std::string said = testing::read_bytes(log);
  ASSERT_TRUE(WIFEXITED(exit_status)) << said;
  EXPECT_EQ(WEXITSTATUS(exit_status), 0) << said;
  EXPECT_NE(said.find("is busy (another writer holds it); training goes on"), std::string::npos)
      << said;
  SQLite::Database database(catalog(), SQLite::OPEN_READONLY);
  EXPECT_EQ(database
                .execAndGet("SELECT count(*) FROM training_steps s JOIN training_runs r ON "
                            "r.id = s.training_run_id WHERE r.out_dir LIKE '%/busy'")
                .getInt(),
            8)
      << said;
}

// A full disk while a checkpoint is written stops the run with the reason and keeps the last good
// checkpoint, leaving no temporary. With last.ckpt damaged the run resumes from the newest step
// checkpoint that reads (to the weights of an uninterrupted run), and with none readable it
// refuses rather than start over on top of them.
TEST_F(RoseTrainTest, AFullDiskOrADamagedCheckpointLosesNothing) {
  const std::string command =
      train("run --manifest " + recipe("sample-pretrain") + common("full", 3));
  const auto first = run_command(command + " --stop-after 1");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const fs::path last = path("full") / "last.ckpt";
  const std::string good = testing::read_bytes(last);
  // A file size limit of 16-32 MiB: the catalog and the status fit, a checkpoint (>100 MB) not.
  const auto full = run_command("trap '' XFSZ; ulimit -f 32768; " + command);
  EXPECT_NE(full.exit_code, 0);
  EXPECT_NE(full.err.find("cannot write"), std::string::npos) << full.err;
  EXPECT_EQ(testing::read_bytes(last), good);
  EXPECT_EQ(temporaries_under(path("full")), 0);
  const nlohmann::json stopped =
      nlohmann::json::parse(testing::read_bytes(path("full") / "status.json"));
  EXPECT_EQ(stopped["state"], "stopped");
  EXPECT_NE(stopped.value("reason", "").find("cannot write"), std::string::npos) << stopped;

  // last.ckpt cut short (a file of its own: it was a hard link to the step checkpoint), a killed
  // write's temporary beside the step checkpoints.
  fs::remove(last);
  testing::write_bytes(last, good.substr(0, good.size() / 2));
  testing::write_bytes(path("full") / "checkpoints" / ".step-000002.999999-0.rose-tmp.ckpt",
                       "partial");
  const auto resumed = run_command(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const std::string said = resumed.out + resumed.err;
  EXPECT_NE(
      said.find("resuming from " + (path("full") / "checkpoints" / "step-000001.ckpt").string()),
      std::string::npos)
      << said;
  EXPECT_NE(said.find("removed 1 temporary file"), std::string::npos) << said;
  EXPECT_EQ(temporaries_under(path("full")), 0);
  pretrained();
  EXPECT_EQ(weights_hash("full"), weights_hash("pretrain"));
  // Nothing readable is refused, the files left as they are: ResumePlanTest.
}

// Renditions whose weather took the ground truth as depth carry the labels into the inputs: the
// self-supervised steps refuse them by name unless the recipe asks for them.
TEST(RoseTrainInputs, GroundTruthDepthRenditionsAreRefusedUnlessTheRecipeAsks) {
  TemporaryFolder folder;
  testing::index_scene_with_renditions(folder.path(), 2, "fog", "gt");
  const std::string common = " --quiet --set catalog=" + (folder / "c.db").string() +
                             " --set crop=128,64 --set train_iterations=2 --set steps=1 "
                             "--set checkpoint_every=1 --set validate_every=0 --set threads=1 "
                             "--set weathers=fog";
  for (const char* step : {"sample-photometric", "sample-self"}) {
    const auto refused = run_command(
        train("run --manifest " + recipe(step) + common + " --out " + (folder / step).string()));
    EXPECT_EQ(refused.exit_code, 1) << step << "\n" << refused.err;
    for (const std::string& expected :
         {std::string("2 of the 2 renditions the "), std::string("with the ground truth as depth"),
          (folder / "renders").string(), std::string("--depth sgbm"),
          std::string("rendition_depth: any")})
      EXPECT_NE(refused.err.find(expected), std::string::npos) << step << ": " << refused.err;
    EXPECT_FALSE(fs::exists(folder / step / "last.ckpt")) << step;
  }
  const auto asked =
      run_command(train("run --manifest " + recipe("sample-photometric") + common + " --out " +
                        (folder / "asked").string() + " --set rendition_depth=any"));
  ASSERT_EQ(asked.exit_code, 0) << asked.err;
  EXPECT_NE(asked.err.find("warning: 2 of the 2 renditions drawn from were made with the ground "
                           "truth as depth"),
            std::string::npos)
      << asked.err;
  EXPECT_EQ(
      nlohmann::json::parse(run_command(train("status --json --out " + (folder / "asked").string()))
                                .out)["ground_truth_depth_renditions"],
      2);
  EXPECT_EQ(run_command(train("run --manifest " + recipe("sample-self") + common + " --out " +
                              (folder / "typo").string() + " --set rendition_depth=labels"))
                .exit_code,
            1);
}

TEST_F(RoseTrainTest, SelfSupervisedDistillationAndPhotometricStepsRun) {
  const std::string start = pretrained();
  auto self = run_command(train("run --manifest " + recipe("sample-self") + common("self", 2) +
                                " --set init=" + start));
  ASSERT_EQ(self.exit_code, 0) << self.err;
  // The fixture's renditions took SGBM's depth: no label reached them.
  EXPECT_EQ(self.err.find("made with the ground truth as depth"), std::string::npos) << self.err;
  EXPECT_EQ(nlohmann::json::parse(run_command(train("status --json --out " + path("self").string()))
                                      .out)["ground_truth_depth_renditions"],
            0);
  const auto distill =
      run_command(train("run --manifest " + recipe("sample-distill") + common("distill", 2) +
                        " --set teacher=" + (path("self") / "last.ckpt").string()));
  ASSERT_EQ(distill.exit_code, 0) << distill.err;
  const auto photometric = run_command(train("run --manifest " + recipe("sample-photometric") +
                                             common("photometric", 1) + " --set init=" + start));
  ASSERT_EQ(photometric.exit_code, 0) << photometric.err;
  for (const char* out : {"self", "distill", "photometric"}) {
    const nlohmann::json status =
        nlohmann::json::parse(run_command(train("status --json --out " + path(out).string())).out);
    EXPECT_TRUE(std::isfinite(status["loss"].get<double>())) << out;
  }
  // The student has seen what its teacher and the teacher's start saw.
  const nlohmann::json seen =
      model::load_checkpoint(path("distill") / "last.ckpt").training["seen"];
  EXPECT_EQ(seen["runs"],
            nlohmann::json({"sample-distill (distill, 4 samples)", "sample-self (self, 4 samples)",
                            "sample-pretrain (pretrain, 4 samples)"}));
  EXPECT_EQ(seen["frames"].size(), 4u);
  EXPECT_EQ(seen["samples"].size(), 4u);  // their file heads
}

// A checkpoint is never scored on the frames it was trained on, in its own catalog or in another
// that indexes the same files or the same pixels in other bytes; --allow-seen scores them and the
// report marks them. Other frames at the same relative paths (another rendering of the scene) are
// scored.
TEST_F(RoseTrainTest, ACheckpointIsNotScoredOnTheFramesItTrainedOn) {
  const std::string checkpoint = pretrained();
  catalog::Catalog own(catalog());
  catalog::TrainingLog log(own);
  ASSERT_FALSE(log.runs().empty());
  for (const catalog::TrainingRunRecord& run : log.runs()) {
    if (run.out_dir == fs::weakly_canonical(path("pretrain")).string()) {
      EXPECT_EQ(log.samples(run.id).size(), 4u);
    }
  }

  const std::string bench = ROSE_BENCH_EXECUTABLE;
  const auto score = [&](const std::string& db, const std::string& name, const std::string& more) {
    return run_command(
        bench + " run --quiet --db " + db + " --name " + name +
        " --weather clear --param iters=2 --param threads=1 --predictor rose:" + checkpoint + more);
  };
  const auto refused = score(catalog(), "seen", "");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("was trained on 4 of the 4 pairs to score (4 samples"),
            std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("sample-pretrain (pretrain, 4 samples)"), std::string::npos);
  EXPECT_NE(refused.err.find("--allow-seen"), std::string::npos);

  const std::string synth = ROSE_SYNTH_EXECUTABLE;
  const std::string again = path("again.db").string();
  ASSERT_EQ(run_command(synth + " index --quiet --db " + again + " --dataset kitti2015 --root " +
                        (folder_->path() / "sample").string())
                .exit_code,
            0);
  EXPECT_EQ(score(again, "seen", "").exit_code, 2);
  // Nor in a copy whose images are re-encoded (the same pixels in other bytes), indexed apart.
  const fs::path reencoded = path("reencoded");
  fs::copy(folder_->path() / "sample", reencoded, fs::copy_options::recursive);
  int images = 0;
  for (const auto& entry : fs::recursive_directory_iterator(reencoded)) {
    const std::string name = entry.path().string();
    if (name.find("image_") == std::string::npos || entry.path().extension() != ".png") continue;
    const cv::Mat pixels = cv::imread(name, cv::IMREAD_UNCHANGED);
    const std::string before = testing::read_bytes(entry.path());
    ASSERT_TRUE(cv::imwrite(name, pixels, {cv::IMWRITE_PNG_COMPRESSION, 0}));
    ASSERT_NE(testing::read_bytes(entry.path()), before);
    ++images;
  }
  ASSERT_GT(images, 0);
  const std::string reencoded_db = path("reencoded.db").string();
  ASSERT_EQ(run_command(synth + " index --quiet --db " + reencoded_db +
                        " --dataset kitti2015 --root " + reencoded.string())
                .exit_code,
            0);
  const auto reencoded_run = score(reencoded_db, "seen", "");
  EXPECT_EQ(reencoded_run.exit_code, 2) << reencoded_run.err;
  EXPECT_NE(reencoded_run.err.find("was trained on 4 of the 4 pairs"), std::string::npos)
      << reencoded_run.err;

  const auto allowed = score(catalog(), "seen", " --allow-seen");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  const auto report =
      run_command(bench + " report --db " + catalog() + " --runs seen --no-panels " +
                  "--format md --out " + path("seen-report").string());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string markdown = testing::read_bytes(path("seen-report") / "report.md");
  EXPECT_NE(markdown.find("†"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("--allow-seen"), std::string::npos);

  const fs::path others = path("other-frames");
  ASSERT_EQ(
      run_command(synth + " sample --out " + others.string() + " --frames 2 --size 160x64 --seed 9")
          .exit_code,
      0);
  const std::string other_db = path("other.db").string();
  ASSERT_EQ(run_command(synth + " index --quiet --db " + other_db + " --dataset kitti2015 --root " +
                        others.string())
                .exit_code,
            0);
  const auto unseen = score(other_db, "unseen", "");
  EXPECT_EQ(unseen.exit_code, 0) << unseen.err;
  EXPECT_NE(unseen.out.find("scored 2 pairs"), std::string::npos) << unseen.out;
}

// Step 1 trains AFEM's batch norm with batch statistics (the paper's BN || IN selector works on
// the statistics of degraded images); every other buffer and the foundation model stay as loaded.
TEST_F(RoseTrainTest, StepOneMovesAfemBatchStatisticsAndNothingElseFrozen) {
  const std::string start = pretrained();
  const auto paper = run_command(train("run --manifest " + recipe("sample-self") +
                                       common("bn-paper", 2) + " --set init=" + start));
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  const auto frozen =
      run_command(train("run --manifest " + recipe("sample-self") + common("bn-frozen", 2) +
                        " --set init=" + start + " --set batch_statistics="));
  ASSERT_EQ(frozen.exit_code, 0) << frozen.err;
  const model::StateDict before = model::load_checkpoint(start).weights;
  const model::StateDict trained = model::load_checkpoint(path("bn-paper") / "last.ckpt").weights;
  const model::StateDict kept = model::load_checkpoint(path("bn-frozen") / "last.ckpt").weights;
  int afem_statistics = 0;
  for (const auto& [name, tensor] : before) {
    const bool statistic = name.find("running_") != std::string::npos;
    const bool afem = name.rfind("enhance_block.", 0) == 0;
    if (statistic && afem) {
      ++afem_statistics;
      EXPECT_FALSE(torch::equal(trained.at(name), tensor)) << name << " did not move";
      EXPECT_TRUE(torch::equal(kept.at(name), tensor)) << name << " moved while frozen";
    } else if (statistic || name.rfind("backbone.", 0) == 0) {
      EXPECT_TRUE(torch::equal(trained.at(name), tensor)) << name << " moved";
    }
  }
  EXPECT_GT(afem_statistics, 0);
  const auto unknown =
      run_command(train("run --manifest " + recipe("sample-self") + common("bn-unknown", 1) +
                        " --set init=" + start + " --set batch_statistics=afem"));
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("batch_statistics: the network has no module 'afem'"),
            std::string::npos)
      << unknown.err;
}

// The AFEM warm-up of step 1 trains AFEM alone, on L_fc: every other weight stays as loaded.
TEST_F(RoseTrainTest, TheAfemWarmUpTrainsAfemAlone) {
  const std::string start = pretrained();
  const auto result =
      run_command(train("run --manifest " + recipe("sample-self") + common("afem-warmup", 2) +
                        " --set init=" + start + " --set afem_warmup_steps=2"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const model::StateDict before = model::load_checkpoint(start).weights;
  const model::Checkpoint after = model::load_checkpoint(path("afem-warmup") / "last.ckpt");
  int afem_moved = 0;
  for (const auto& [name, tensor] : before) {
    if (name.rfind("enhance_block.", 0) == 0)
      afem_moved += torch::equal(after.weights.at(name), tensor) ? 0 : 1;
    else
      EXPECT_TRUE(torch::equal(after.weights.at(name), tensor)) << name << " moved";
  }
  EXPECT_GT(afem_moved, 5);
  EXPECT_EQ(after.training["modules"]["enhance_block"]["step"], "self");
  EXPECT_EQ(after.training["modules"]["update_block"]["step"], "pretrain");
  const auto pretrain =
      run_command(train("run --manifest " + recipe("sample-pretrain") +
                        common("afem-warmup-pretrain", 1) + " --set afem_warmup_steps=1"));
  EXPECT_EQ(pretrain.exit_code, 1);
  EXPECT_NE(pretrain.err.find("afem_warmup_steps: only step 1"), std::string::npos) << pretrain.err;
}

// The validation EPE of the clear pairs that a finished run recorded in OUT/status.json.
double clear_epe(const fs::path& out) {
  const nlohmann::json status = nlohmann::json::parse(testing::read_bytes(out / "status.json"));
  return status.at("validation").at("splits").at("clear").at("epe").get<double>();
}

// A network that already predicts well must stay near its predictions under a photometric
// fine-tune on the very frames it learnt (the drift that made the self-supervised steps collapse
// to flat maps). The photometric step with every adverse copy replaced by its clear pair is the
// plain self-supervised fine-tune.
TEST_F(RoseTrainTest, APhotometricFineTuneOnItsOwnFramesKeepsTheSupervisedAccuracy) {
  const std::string scored =
      " --set validate_every=1000 --set validation_pairs=4 --set checkpoint_every=1000";
  const auto pretrain = run_command(
      train("run --manifest " + recipe("sample-pretrain") + common("drift-pretrain", 60) + scored));
  ASSERT_EQ(pretrain.exit_code, 0) << pretrain.err;
  const double supervised = clear_epe(path("drift-pretrain"));
  const auto tuned = run_command(train("run --manifest " + recipe("sample-photometric") +
                                       common("drift-photometric", 20) + scored +
                                       " --set clear_as_adverse_probability=1 --set init=" +
                                       (path("drift-pretrain") / "last.ckpt").string()));
  ASSERT_EQ(tuned.exit_code, 0) << tuned.err;
  const double photometric = clear_epe(path("drift-photometric"));
  EXPECT_LT(supervised, 6.0) << "the pre-training did not learn: nothing to keep";
  // Within 10 % and 0.1 px: on these 160-pixel-wide frames the pre-trained EPE is about 0.5 px
  // and the fine-tune ends 0.05 px above it (0.53 -> 0.58 measured), where the old smoothness
  // scale (loss.smoothness_scale=released, D/20) ends at 1.07; on the ablation's 640x192 frames
  // 1.14 -> 1.16, and 6.23 with D/20 (docs/training.md).
  EXPECT_LE(photometric, 1.1 * supervised + 0.1)
      << "EPE " << supervised << " after pre-training, " << photometric << " after the fine-tune";
}

TEST_F(RoseTrainTest, ValidationScoresEveryWeatherSplit) {
  const auto result = run_command(train("run --manifest " + recipe("sample-self") +
                                        common("validated", 1) + " --set init=" + pretrained() +
                                        " --set validate_every=1 --set validation_pairs=1"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json status = nlohmann::json::parse(
      run_command(train("status --json --out " + path("validated").string())).out);
  const nlohmann::json splits = status["validation"]["splits"];
  // Step 1 trained AFEM, so validation ran it.
  const nlohmann::json ran = status["validation"]["modules_run"];
  EXPECT_NE(std::find(ran.begin(), ran.end(), "enhance_block"), ran.end()) << status.dump();
  for (const char* label : {"clear", "syn-fog", "syn-night", "syn-rain"}) {
    ASSERT_TRUE(splits.contains(label)) << status.dump();
    EXPECT_EQ(splits[label]["pairs"], 1);
    EXPECT_TRUE(splits[label]["epe"].is_number());
  }
}

TEST_F(RoseTrainTest, BadInputFailsByNameBeforeAnyCompute) {
  auto result = run_command(
      train("run --manifest " + recipe("sample-self") + common("bad", 1) + " --set loss.tua=2"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("loss.tua: unknown key"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("sample-self.yaml"), std::string::npos) << result.err;

  result = run_command(train("run --manifest " + recipe("sample-self") + common("bad", 1) +
                             " --set weathers=night,snow"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no finished renditions of snow"), std::string::npos) << result.err;

  // A teacher of another network configuration.
  result = run_command(train("run --manifest " + recipe("sample-distill") + common("bad", 1) +
                             " --set teacher=" + pretrained() + " --set network=paper"));
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_NE(result.err.find("differs"), std::string::npos) << result.err;

  // A crop wider than the frames takes them padded, as the released transforms do.
  result = run_command(train("run --manifest " + recipe("sample-pretrain") + common("padded", 1) +
                             " --set crop=192,96"));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("crop 192x96: larger than the smallest images (160 wide, 64 high)"),
            std::string::npos)
      << result.err;

  result = run_command(train("run --manifest " + recipe("sample-self") + common("bad", 1) +
                             " --set init=" + path("nothing.ckpt").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("nothing.ckpt"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("bad") / "last.ckpt"));

  // Numbers read whole.
  for (const auto& [setting, words] : std::vector<std::pair<std::string, std::string>>{
           {"crop=128abc,64", "crop: '128abc' is not a whole number"},
           {"crop=128.9,64", "crop: '128.9' is not a whole number"},
           {"seed=-1", "seed: '-1' is not a whole number, 0 or more"},
           {"lr=nan", "lr: 'nan' is not a finite number"},
           {"init=", "init: is empty; name a file"},
           {"augment.brightness=-1,2", "augment.brightness: must lie within [0, 10]"}}) {
    result = run_command(train("run --manifest " + recipe("sample-pretrain") + common("bad", 1) +
                               " --set " + setting));
    EXPECT_EQ(result.exit_code, 1) << setting << "\n" << result.err;
    EXPECT_NE(result.err.find(words), std::string::npos) << setting << "\n" << result.err;
  }

  // Output folders that are not the run's own, and a name that would become a path.
  const auto into = [&](const std::string& out) {
    return run_command(train("run --manifest " + recipe("sample-pretrain") + " --quiet --out " +
                             out + " --set catalog=" + catalog() + " --set steps=1"));
  };
  for (const auto& [out, words] : std::vector<std::pair<std::string, std::string>>{
           {"/", "the root of the file system"},
           {"/usr/share/rose-run", "inside the system folder /usr"},
           {"/tmp", "the shared folder /tmp"},
           {folder_->path().string(), "is the folder of the catalog"},
           {(folder_->path() / "sample").string(), "inside the indexed dataset"},
           {(folder_->path() / "sample" / "training" / "run").string(),
            "inside the indexed dataset"}}) {
    result = into(out);
    EXPECT_EQ(result.exit_code, 2) << out << "\n" << result.err;
    EXPECT_NE(result.err.find(words), std::string::npos) << out << "\n" << result.err;
  }
  EXPECT_FALSE(fs::exists(folder_->path() / "sample" / "training" / "run"));
  result = run_command(train("run --manifest " + recipe("sample-pretrain") +
                             " --quiet --set catalog=" + catalog() +
                             " --set name=../../escaped --set steps=1"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("sample-pretrain.yaml"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("not a plain name"), std::string::npos) << result.err;
}

TEST_F(RoseTrainTest, AnUnreadableSampleIsLeftOutRecordedAndExitsThree) {
  TemporaryFolder own;
  testing::index_street_scene(own.path(), 3, 160, 64);
  // One right image replaced after indexing: its sample fails by name, the others train.
  const fs::path broken = own / "sample" / "training" / "image_3" / "000001_10.png";
  testing::write_text(broken, "not a png");
  const auto result = run_command(
      train("run --manifest " + recipe("sample-pretrain") + " --out " + (own / "run").string() +
            " --set catalog=" + (own / "c.db").string() +
            " --set crop=128,64 --set train_iterations=2 --set steps=2 --set batch_size=3 "
            "--set checkpoint_every=1 --set validate_every=0 --set threads=1"));
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("000001_10.png"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(own / "run" / "last.ckpt"));
  const nlohmann::json status = nlohmann::json::parse(
      run_command(train("status --json --out " + (own / "run").string())).out);
  EXPECT_EQ(status["step"], 2);
  EXPECT_EQ(status["skipped_examples"], 2);  // once per step
}

TEST_F(RoseTrainTest, TwoRunsIntoOneFolderAreRefused) {
  fs::create_directories(path("locked"));
  const int lock = open((path("locked") / ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(lock, 0);
  ASSERT_EQ(flock(lock, LOCK_EX | LOCK_NB), 0);  // as a running rose-train holds it
  const auto result =
      run_command(train("run --manifest " + recipe("sample-pretrain") + common("locked", 1)));
  close(lock);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("another rose-train run is training into"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(path("locked") / "last.ckpt"));
}

// Two processes with batch 1 each take the steps one process with batch 2 takes.
TEST_F(RoseTrainTest, TwoProcessesEqualOneWithTheDoubledBatch) {
  const std::string base =
      "run --manifest " + recipe("sample-pretrain") + " --set init=" + pretrained();
  ASSERT_EQ(run_command(train(base + common("one", 2) + " --set batch_size=2")).exit_code, 0);
  const int port = 29500 + static_cast<int>(getpid() % 1000);
  const std::string environment =
      "WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(port) + " ";
  const std::string command = train(base + common("two", 2) + " --set batch_size=1");
  const auto result = run_command("(" + environment + "RANK=1 " + command + " & " + environment +
                                  "RANK=0 " + command + "; wait)");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const model::Checkpoint one = model::load_checkpoint(path("one") / "last.ckpt");
  const model::Checkpoint two = model::load_checkpoint(path("two") / "last.ckpt");
  // The averaged gradients equal the batch-2 gradients up to the order of float sums. AdamW's
  // first steps move each weight by about lr * sign(gradient), so a weight whose true gradient is
  // 0 (a bias before an instance norm) can go either way by up to lr per step on float noise:
  // almost every weight must agree to 1e-6 and none may differ by more than 2 steps of lr.
  double largest = 0, total = 0;
  std::int64_t count = 0, beyond = 0;
  for (const auto& [name, tensor] : one.weights) {
    const torch::Tensor difference = (tensor - two.weights.at(name)).abs();
    largest = std::max(largest, difference.max().item<double>());
    total += difference.sum().item<double>();
    count += difference.numel();
    beyond += (difference > 1e-6).sum().item<int64_t>();
  }
  const double peak_lr = one.training["recipe"]["lr"].get<double>();
  EXPECT_LT(static_cast<double>(beyond) / static_cast<double>(count), 1e-3);
  EXPECT_LT(total / static_cast<double>(count), 1e-7);
  EXPECT_LE(largest, 2 * peak_lr * 1.01);
  EXPECT_GT(model::weights_hash(one.weights).size(), 0u);
}

// PyTorch's own launcher: its agent serves the store, the processes join it as clients.
TEST_F(RoseTrainTest, PyTorchsLauncherStartsTheProcesses) {
  if (run_command("/usr/bin/python3 -c 'import torch.distributed.run'").exit_code != 0)
    GTEST_SKIP() << "python3-torch is not installed (scripts/setup installs it)";
  const int port = 31500 + static_cast<int>(getpid() % 1000);
  // --redirects/--tee 1: with Python 3.11, torch 1.13's launcher cannot parse its default 0.
  const auto result = run_command(
      "/usr/bin/python3 -m torch.distributed.run --redirects 1 --tee 1 --no_python "
      "--nproc_per_node 2 --master_port " +
      std::to_string(port) + " " +
      train("run --manifest " + recipe("sample-pretrain") + common("launched", 1) +
            " --set batch_size=1"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("distributed: 2 processes"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(path("launched") / "last.ckpt"));
}

// A process whose peers never come stops after the rendezvous wait and says who is missing,
// where, and which variable sets the wait; rank 0 as clearly as the others.
TEST_F(RoseTrainTest, AMissingPeerIsNamedAfterTheRendezvousWait) {
  const int port = 31500 + static_cast<int>(getpid() % 1000);
  const std::string command =
      train("run --manifest " + recipe("sample-pretrain") + common("alone", 2));
  const std::string environment =
      "ROSE_RENDEZVOUS_TIMEOUT_S=3 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 "
      "MASTER_PORT=" +
      std::to_string(port) + " ";
  const auto rank0 = run_command(environment + "RANK=0 timeout 120 " + command);
  EXPECT_EQ(rank0.exit_code, 2) << rank0.err;
  EXPECT_NE(rank0.err.find("rank 0 of 2: rank 1 did not join at 127.0.0.1:" + std::to_string(port) +
                           " within 3 s "
                           "(ROSE_RENDEZVOUS_TIMEOUT_S sets the wait)"),
            std::string::npos)
      << rank0.err;
  const auto rank1 = run_command(environment + "RANK=1 timeout 120 " + command);
  EXPECT_EQ(rank1.exit_code, 2) << rank1.err;
  EXPECT_NE(rank1.err.find("rank 1 of 2: cannot join rank 0 at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << rank1.err;
  const auto bad_port =
      run_command("WORLD_SIZE=2 RANK=0 MASTER_ADDR=127.0.0.1 MASTER_PORT=99999 " + command);
  EXPECT_EQ(bad_port.exit_code, 2);
  EXPECT_NE(bad_port.err.find("MASTER_PORT='99999' is not a port"), std::string::npos)
      << bad_port.err;
}

TEST_F(RoseTrainTest, AProcessThatDiesStopsTheOthersWithAClearError) {
  const int port = 30500 + static_cast<int>(getpid() % 1000);
  const std::string environment =
      "WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(port) + " ";
  const std::string command = train("run --manifest " + recipe("sample-pretrain") +
                                    common("lost", 50) + " --set batch_size=1");
  // Rank 1 is killed after its first steps; rank 0 must stop with an error, not hang.
  const auto result =
      run_command("(" + environment + "RANK=1 timeout -s KILL 20 " + command + " & " + environment +
                  "RANK=0 timeout 240 " + command + "; echo rank0=$?; wait)");
  EXPECT_NE(result.out.find("rank0=1"), std::string::npos) << result.out << result.err;
  EXPECT_NE(result.err.find("another process stopped"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace rose

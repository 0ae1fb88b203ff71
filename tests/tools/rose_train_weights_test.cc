// The weights rose-train starts from and the modules a network runs: Depth Anything V2's file in
// the foundation model (frozen, recorded by SHA-256), the authors' RoSe and RAFT-Stereo files as
// `init`, the paper recipes refused without foundation weights, and a pre-training checkpoint
// that predicts as the network without the AFEM it never trained.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <tuple>

#include "deterministic_weights.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/pfm.h"
#include "rose/model/checkpoint.h"
#include "rose/model/foundation_model.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/rose_network.h"
#include "rose_train_commands.h"
#include "test_support.h"
#include "torch_save_with_python.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::recipe;
using testing::run_command;
using testing::TemporaryFolder;
using testing::train;

// Two pairs of 160x64 with fog renditions and one short pre-training on them, shared by the tests.
class RoseTrainWeightsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    testing::index_scene_with_renditions(folder_->path(), 2, "fog");
  }
  static void TearDownTestSuite() { delete folder_; }

  static fs::path path(const std::string& name) { return folder_->path() / name; }

  static std::string run(const std::string& manifest, const std::string& out, int steps,
                         const std::string& more = "") {
    return train("run --manifest " + recipe(manifest) + " --quiet --out " + path(out).string() +
                 " --set catalog=" + (folder_->path() / "c.db").string() +
                 " --set crop=128,64 --set train_iterations=2 --set validation_iterations=2" +
                 " --set steps=" + std::to_string(steps) +
                 " --set checkpoint_every=1 --set validate_every=0 --set threads=1" + more);
  }

  // The small network's configuration, from a pre-training of one step.
  static const model::Checkpoint& pretrained() {
    static const model::Checkpoint checkpoint = [] {
      const auto result = run_command(run("sample-pretrain", "pretrain", 1));
      EXPECT_EQ(result.exit_code, 0) << result.err;
      return model::load_checkpoint(path("pretrain") / "last.ckpt");
    }();
    return checkpoint;
  }
  static model::RoseConfig small_config() {
    return model::rose_config_from_json(pretrained().config);
  }

  // rose-bench predict with `predictor` on the first sample pair, writing `out` in the folder.
  static std::string predict(const std::string& predictor, const std::string& out,
                             const std::string& more = "") {
    const fs::path image = folder_->path() / "sample" / "training";
    return std::string(ROSE_BENCH_EXECUTABLE) + " predict --predictor " + predictor + more +
           " --left " + (image / "image_2" / "000000_10.png").string() + " --right " +
           (image / "image_3" / "000000_10.png").string() + " --out " + path(out).string();
  }

  static TemporaryFolder* folder_;
};
TemporaryFolder* RoseTrainWeightsTest::folder_ = nullptr;

TEST_F(RoseTrainWeightsTest, PaperRecipesRefuseToStartWithoutFoundationWeights) {
  for (const std::string manifest : {"sceneflow-pretrain", "sceneflow-pretrain-released"}) {
    const auto result =
        run_command(run(manifest, "refused-" + manifest, 1,
                        " --set dataset=kitti2015 --set split=training --set batch_size=1"));
    EXPECT_EQ(result.exit_code, 1) << manifest;
    EXPECT_NE(result.err.find(manifest + ".yaml"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("foundation: the vitb foundation model needs Depth Anything V2's "
                              "weights"),
              std::string::npos)
        << result.err;
    EXPECT_NE(result.err.find("depth_anything_v2_vitb.pth"), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(path("refused-" + manifest) / "last.ckpt"));
  }
  // A toolkit checkpoint is no foundation file: the run says where it belongs.
  pretrained();
  const fs::path checkpoint = path("pretrain") / "last.ckpt";
  const auto misplaced = run_command(
      run("sample-pretrain", "misplaced", 1, " --set foundation=" + checkpoint.string()));
  EXPECT_EQ(misplaced.exit_code, 1) << misplaced.err;
  EXPECT_NE(misplaced.err.find(checkpoint.string() + ": foundation: a toolkit checkpoint"),
            std::string::npos)
      << misplaced.err;
  EXPECT_NE(misplaced.err.find("give it as init"), std::string::npos) << misplaced.err;
}

// A Depth Anything V2 file as published (torch.save of the whole model, decoder included) loads
// into the frozen foundation model, stays there through training and is named by its SHA-256.
TEST_F(RoseTrainWeightsTest, AFoundationFileLoadsFrozenAndIsRecordedBySha256) {
  model::DepthAnythingEncoder encoder(small_config().vfm);
  testing::fill_deterministic_weights(*encoder);
  model::StateDict published = model::state_dict_of(*encoder);
  published["depth_head.scratch.output_conv1.weight"] = torch::ones({4, 16, 3, 3});
  published["depth_head.scratch.refinenet1.out_conv.bias"] = torch::ones({16});
  const fs::path file = path("depth_anything_v2_small.pth");
  testing::torch_save_with_python(published, file);

  const auto result =
      run_command(run("sample-pretrain", "foundation", 2, " --set foundation=" + file.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const model::Checkpoint trained = model::load_checkpoint(path("foundation") / "last.ckpt");
  int compared = 0;
  for (const auto& [name, tensor] : model::state_dict_of(*encoder)) {
    EXPECT_TRUE(torch::equal(trained.weights.at("backbone.model." + name), tensor)) << name;
    ++compared;
  }
  EXPECT_GT(compared, 10);
  const auto sha256sum = run_command("sha256sum " + file.string());
  ASSERT_EQ(sha256sum.exit_code, 0);
  const nlohmann::json backbone = trained.training["modules"]["backbone"];
  EXPECT_EQ(backbone["source"], "loaded");
  EXPECT_EQ(backbone["file"], file.string());
  EXPECT_EQ(backbone["sha256"], sha256sum.out.substr(0, 64));

  // rose-train status and the benchmark report (the predictor's version) name it.
  const std::string named =
      "backbone loaded (depth_anything_v2_small.pth, sha256 " + sha256sum.out.substr(0, 64) + ")";
  const auto status = run_command(train("status --out " + path("foundation").string()));
  EXPECT_NE(status.out.find(named), std::string::npos) << status.out;
  const std::string bench = ROSE_BENCH_EXECUTABLE;
  const std::string db = (folder_->path() / "c.db").string();
  const auto scored =
      run_command(bench + " run --quiet --db " + db + " --weather clear --name f" +
                  " --param iters=2 --param threads=1 --allow-seen --predictor rose:" +
                  (path("foundation") / "last.ckpt").string());
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const auto report = run_command(bench + " report --db " + db + " --runs f --no-panels --out " +
                                  path("foundation-report").string());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_NE(testing::read_bytes(path("foundation-report") / "report.md").find(named),
            std::string::npos);
}

// The authors' files as downloaded: a released RoSe training checkpoint (DataParallel names inside
// {"model": ...}, the Depth Anything decoder included) and official RAFT-Stereo weights, whose
// update block and context gates RoSe shares.
TEST_F(RoseTrainWeightsTest, StartsFromAReleasedRoseCheckpointAndFromRaftStereoWeights) {
  model::RoseConfig released = small_config();
  released.variant = model::RoseVariant::kReleased;
  model::RoseNetwork authors(released);
  testing::fill_deterministic_weights(*authors);
  model::StateDict saved = model::state_dict_of(*authors);
  saved["backbone.model.depth_head.scratch.output_conv2.0.weight"] = torch::ones({8, 4, 3, 3});
  const fs::path rose_file = path("rose_step1.pth");
  testing::torch_save_with_python(saved, rose_file, "module.", /*as_training_checkpoint=*/true);
  // A learning rate that moves nothing measurable: the checkpoint holds the loaded weights.
  const std::string still = " --set lr=1e-12 --set warmup_fraction=0";
  // The released pre-training has no AFEM; the checkpoint of a later step has one.
  const auto from_rose = run_command(
      run("sample-pretrain-released", "from-rose", 1,
          " --set init=" + rose_file.string() + " --set network=small-released" + still));
  ASSERT_EQ(from_rose.exit_code, 0) << from_rose.err;
  const model::Checkpoint rose_start = model::load_checkpoint(path("from-rose") / "last.ckpt");
  for (const char* name : {"fnet.conv1.weight", "enhance_block.conv_layer.0.weight",
                           "backbone.model.pretrained.patch_embed.proj.weight"})
    EXPECT_TRUE(torch::allclose(rose_start.weights.at(name), saved.at(name), 0, 1e-6)) << name;
  EXPECT_EQ(rose_start.training["modules"]["backbone"]["source"], "loaded");
  EXPECT_EQ(rose_start.training["modules"]["backbone"]["file"], rose_file.string());

  model::RaftStereoConfig raft;
  raft.hidden_dims = released.raft.hidden_dims;
  raft.n_gru_layers = released.raft.n_gru_layers;
  raft.corr_levels = released.raft.corr_levels;
  raft.corr_radius = released.raft.corr_radius;
  model::RaftStereo official(raft);
  testing::fill_deterministic_weights(*official);
  const model::StateDict official_weights = model::state_dict_of(*official);
  const fs::path raft_file = path("raftstereo-small.pth");
  testing::torch_save_with_python(official_weights, raft_file, "module.");
  const auto from_raft = run_command(
      run("sample-pretrain", "from-raft", 1, " --set init=" + raft_file.string() + still));
  ASSERT_EQ(from_raft.exit_code, 0) << from_raft.err;
  const model::Checkpoint raft_start = model::load_checkpoint(path("from-raft") / "last.ckpt");
  int shared = 0;
  for (const auto& [name, tensor] : official_weights) {
    if (name.rfind("update_block.", 0) != 0 && name.rfind("context_zqr_convs.", 0) != 0) continue;
    EXPECT_TRUE(torch::allclose(raft_start.weights.at(name), tensor, 0, 1e-6)) << name;
    ++shared;
  }
  EXPECT_GT(shared, 10);
  // The run says what it loaded: the shared modules, the others initial.
  const std::string said = from_raft.out + from_raft.err;
  EXPECT_NE(said.find("update_block loaded (raftstereo-small.pth)"), std::string::npos) << said;
  EXPECT_NE(said.find("fnet initial"), std::string::npos) << said;

  // Official RAFT-Stereo weights (the released SceneFlow model's configuration) teach step 2 as
  // a whole RAFT-Stereo network; the student starts from its own initial weights.
  model::RaftStereo sceneflow;
  testing::fill_deterministic_weights(*sceneflow);
  const fs::path teacher_file = path("raftstereo-sceneflow.pth");
  testing::torch_save_with_python(model::state_dict_of(*sceneflow), teacher_file, "module.");
  const auto taught =
      run_command(run("sample-distill", "raft-teacher", 1,
                      " --set teacher=" + teacher_file.string() + " --set weathers=fog"));
  ASSERT_EQ(taught.exit_code, 0) << taught.err;
  EXPECT_NE((taught.out + taught.err).find("teacher: RAFT-Stereo weights " + teacher_file.string()),
            std::string::npos)
      << taught.err;
  const nlohmann::json status = nlohmann::json::parse(
      run_command(train("status --json --out " + path("raft-teacher").string())).out);
  EXPECT_TRUE(std::isfinite(status["loss"].get<double>())) << status.dump();
}

// The paper's pre-training never runs AFEM: its checkpoint predicts exactly what the same weights
// predict as a network without AFEM, and the predictor says which modules ran.
TEST_F(RoseTrainWeightsTest, APretrainingCheckpointPredictsAsTheNetworkWithoutAfem) {
  model::Checkpoint without = pretrained();
  ASSERT_TRUE(without.config["enhancement"].get<bool>());
  without.config["enhancement"] = false;
  without.training = nlohmann::json::object();
  for (auto it = without.weights.begin(); it != without.weights.end();)
    it = it->first.rfind("enhance_block.", 0) == 0 ? without.weights.erase(it) : std::next(it);
  model::save_checkpoint(path("without-afem.ckpt"), without);

  const auto predict_with = [&](const fs::path& checkpoint, const std::string& out) {
    return run_command(
        predict("rose:" + checkpoint.string(), out, " --param iters=3 --param threads=1"));
  };
  const auto with_record = predict_with(path("pretrain") / "last.ckpt", "pretrained.pfm");
  ASSERT_EQ(with_record.exit_code, 0) << with_record.err;
  EXPECT_NE(with_record.err.find("AFEM not run (its weights are initial)"), std::string::npos)
      << with_record.err;
  EXPECT_NE(with_record.err.find("modules run: backbone, cnet"), std::string::npos)
      << with_record.err;
  EXPECT_EQ(with_record.err.find("enhance_block,"), std::string::npos) << with_record.err;
  const auto no_afem = predict_with(path("without-afem.ckpt"), "without-afem.pfm");
  ASSERT_EQ(no_afem.exit_code, 0) << no_afem.err;
  const cv::Mat a = data::read_pfm(path("pretrained.pfm"));
  const cv::Mat b = data::read_pfm(path("without-afem.pfm"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

// The released pre-training builds no AFEM and its step 1 adds it: sample-self-released starts
// from sample-pretrain-released with every other module loaded and AFEM from its initial weights,
// trains it, and a network that differs from the start in anything else is still refused.
TEST_F(RoseTrainWeightsTest, TheReleasedStepOneAddsAfemToAPreTrainingWithoutIt) {
  auto result = run_command(run("sample-pretrain-released", "pretrain-released", 1));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const fs::path start = path("pretrain-released") / "last.ckpt";
  const model::Checkpoint pretraining = model::load_checkpoint(start);
  ASSERT_FALSE(pretraining.config["enhancement"].get<bool>());

  result = run_command(run("sample-self-released", "self-released", 1,
                           " --set init=" + start.string() + " --set weathers=fog"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const model::Checkpoint stepped = model::load_checkpoint(path("self-released") / "last.ckpt");
  EXPECT_TRUE(stepped.config["enhancement"].get<bool>());
  EXPECT_EQ(stepped.config["variant"], "released");
  const nlohmann::json& modules = stepped.training["modules"];
  EXPECT_EQ(modules["enhance_block"]["source"], "trained") << modules.dump();
  EXPECT_EQ(modules["cnet"]["source"], "trained") << modules.dump();
  for (const auto& [name, tensor] : stepped.weights) {
    if (name.rfind("backbone.", 0) == 0) {  // frozen: the start's weights, as loaded
      EXPECT_TRUE(torch::equal(tensor, pretraining.weights.at(name))) << name;
    }
  }

  result = run_command(
      run("sample-self-released", "self-released-other", 1,
          " --set init=" + start.string() + " --set weathers=fog" + " --set network=small"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("the checkpoint's network differs from the recipe's"),
            std::string::npos)
      << result.err;
}

// The ablation's row 1 (network small-fpn: RAFT-Stereo's encoders, no foundation model) trains
// and predicts without foundation weights, records no backbone, and a foundation file given to
// it is refused rather than ignored.
TEST_F(RoseTrainWeightsTest, TheAblationsFpnRowTrainsAndPredictsWithoutAFoundationModel) {
  auto result = run_command(run("sample-pretrain", "fpn", 1, " --set network=small-fpn"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const fs::path checkpoint = path("fpn") / "last.ckpt";
  const model::Checkpoint trained = model::load_checkpoint(checkpoint);
  EXPECT_EQ(trained.config["feature_extractor"], "fpn");
  EXPECT_FALSE(trained.config["enhancement"].get<bool>());
  for (const auto& [name, tensor] : trained.weights)
    EXPECT_NE(name.rfind("backbone.", 0), 0u) << name;
  EXPECT_TRUE(trained.weights.count("fnet.conv2.weight"));  // RAFT-Stereo's feature encoder

  result = run_command(
      predict("rose:" + checkpoint.string(), "fpn.pfm", " --param iters=2 --param threads=1"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("RAFT-Stereo's encoders, no foundation model"), std::string::npos)
      << result.err;

  result = run_command(run("sample-pretrain", "fpn-with-foundation", 1,
                           " --set network=small-fpn --set foundation=" + checkpoint.string()));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("the network has no foundation model"), std::string::npos)
      << result.err;
}

// `rose-train export` hands the network to the released code's layout: python3-torch loads it as
// {'model': state_dict}, and rose:FILE.pth predicts bit for bit what the checkpoint predicts
// (its description says the network, the configuration and that AFEM never trained).
TEST_F(RoseTrainWeightsTest, AnExportLoadsInPythonAndPredictsWhatItsCheckpointPredicts) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  const fs::path checkpoint = path("pretrain") / "last.ckpt";
  pretrained();
  const std::string exported = path("exported.pth").string();
  auto result = run_command(
      train("export --checkpoint " + checkpoint.string() + " --format released --out " + exported));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::size_t entries = pretrained().weights.size() + 46;
  EXPECT_NE(result.out.find(std::to_string(entries) + " state-dict entries"), std::string::npos)
      << result.out;
  EXPECT_NE(result.err.find("AFEM's weights (enhance_block) are initial"), std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::exists(path("exported.json")));
  testing::write_text(
      path("load.py"),
      "import sys, torch\n"
      "d = torch.load(sys.argv[1], map_location='cpu')\n"
      "print(sorted(d.keys()), len(d['model']), d['model']['cnet.conv1.weight'].dtype)\n");
  result = run_command("/usr/bin/python3 " + path("load.py").string() + " " + exported);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "['model'] " + std::to_string(entries) + " torch.float32\n");

  const auto predict_with = [&](const std::string& weights, const std::string& out) {
    return run_command(predict("rose:" + weights, out, " --param iters=3 --param threads=1"));
  };
  ASSERT_EQ(predict_with(checkpoint.string(), "from-ckpt.pfm").exit_code, 0);
  result = predict_with(exported, "from-export.pfm");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("AFEM not run (its weights are initial)"), std::string::npos)
      << result.err;
  const cv::Mat a = data::read_pfm(path("from-ckpt.pfm"));
  const cv::Mat b = data::read_pfm(path("from-export.pfm"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);

  // What the target code cannot hold: another network's layout, the paper variant's trained
  // amplitude filter.
  result = run_command(train("export --checkpoint " + checkpoint.string() +
                             " --format raft-stereo --out " + path("raft.pth").string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("holds a raft-stereo network"), std::string::npos) << result.err;
  model::Checkpoint trained = pretrained();
  trained.training["modules"]["enhance_block"] = {{"source", "trained"}, {"step", "self"}};
  model::save_checkpoint(path("afem-trained.ckpt"), trained);
  result = run_command(train("export --checkpoint " + path("afem-trained.ckpt").string() +
                             " --format released --out " + path("refused.pth").string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("enhance_block.fgm_block"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("refused.pth")));
}

// Weights are data wherever a user gives them: a TorchScript archive whose loading would write a
// file is refused by every tool and option that takes weights, and writes nothing.
TEST_F(RoseTrainWeightsTest, ACraftedArchiveRunsNothingWhereverWeightsAreGiven) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  const fs::path armed = path("armed.ckpt"), marker = path("armed-wrote-this");
  ASSERT_TRUE(testing::write_code_running_archive(armed, marker));
  fs::create_directories(path("planted"));
  fs::copy_file(armed, path("planted") / "last.ckpt");
  const std::vector<std::pair<std::string, std::string>> uses = {
      {predict("rose:" + armed.string(), "armed.pfm"), "a TorchScript archive, which is a program"},
      {predict("raft-stereo:" + armed.string(), "armed.pfm"),
       "a TorchScript archive, which is a program"},
      {run("sample-pretrain", "from-armed", 1, " --set init=" + armed.string()), "TorchScript"},
      {run("sample-distill", "taught-by-armed", 1,
           " --set weathers=fog --set teacher=" + armed.string()),
       "TorchScript"},
      {run("sample-pretrain", "planted", 1), "none of them reads"},
      {train("upgrade-checkpoint " + armed.string() + " --out " + path("upgraded.ckpt").string()),
       "unsupported state"}};
  for (const auto& [command, words] : uses) {
    const auto result = run_command(command);
    EXPECT_NE(result.exit_code, 0) << command;
    EXPECT_NE(result.err.find(words), std::string::npos) << command << "\n" << result.err;
    EXPECT_FALSE(fs::exists(marker)) << command;
  }
  EXPECT_FALSE(fs::exists(path("upgraded.ckpt")));
  EXPECT_FALSE(fs::exists(path("armed.pfm")));
}

// Weights that are not finite predict maps that are not numbers: a failure, never a map.
TEST_F(RoseTrainWeightsTest, APredictionThatIsNotFiniteIsAFailure) {
  model::Checkpoint broken = pretrained();
  torch::Tensor& weight = broken.weights.at("fnet.conv1.weight");
  weight = torch::full_like(weight, std::nan(""));  // not in place: pretrained() is shared
  model::save_checkpoint(path("broken.ckpt"), broken);
  const auto result = run_command(
      predict("rose:" + path("broken.ckpt").string(), "broken.pfm", " --param iters=2"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("disparities that are not numbers"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("broken.pfm")));
}

// A header that asks for a network larger than any genuine one is refused before it is built.
TEST_F(RoseTrainWeightsTest, AHeaderAskingForAHugeNetworkIsRefusedByName) {
  model::Checkpoint huge = pretrained();
  huge.config["raft"]["hidden_dims"] = nlohmann::json::array({100000, 100000, 100000});
  model::save_checkpoint(path("huge.ckpt"), huge);
  const auto result = run_command(predict("rose:" + path("huge.ckpt").string(), "huge.pfm"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(path("huge.ckpt").string() +
                            ": its network configuration: RAFT-Stereo config: hidden_dims must be "
                            "1 to 256"),
            std::string::npos)
      << result.err;
}

// A header is data someone may have written by hand: a value of the wrong type is refused naming
// the file by each tool that reads checkpoints, before anything runs, never in the JSON
// library's words. Every kind of crafted header, through each reader in this process:
// TrainerTest.CraftedHeadersAreRefusedByNameByEveryReader.
TEST_F(RoseTrainWeightsTest, ACraftedHeaderIsRefusedByNameByEveryTool) {
  model::Checkpoint checkpoint = pretrained();
  checkpoint.config["raft"]["hidden_dims"] = "big";
  const fs::path file = path("crafted.ckpt");
  model::save_checkpoint(file, checkpoint);
  const fs::path planted = path("resume-crafted") / "last.ckpt";
  fs::create_directories(planted.parent_path());
  model::save_checkpoint(planted, checkpoint);
  for (const auto& [command, named] : std::vector<std::pair<std::string, fs::path>>{
           {predict("rose:" + file.string(), "crafted.pfm"), file},
           {run("sample-pretrain", "init-crafted", 1, " --set init=" + file.string()), file},
           {run("sample-pretrain", "resume-crafted", 2), planted}}) {
    const auto result = run_command(command);
    EXPECT_NE(result.exit_code, 0) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(named.string() + ": "), std::string::npos) << command << "\n"
                                                                         << result.err;
    for (const char* raw : {"json.exception", "type_error", "basic_string", "terminate"})
      EXPECT_EQ(result.err.find(raw), std::string::npos) << result.err;
  }
}

// A checkpoint of an earlier toolkit is refused with the command that converts it, which converts
// it in place, once.
TEST_F(RoseTrainWeightsTest, AnEarlierCheckpointIsConvertedOnceByCommand) {
  const fs::path old = path("v1.ckpt");
  fs::copy_file(fs::path(ROSE_MODEL_TEST_DATA) / "tiny_v1.ckpt", old);
  const auto refused = run_command(predict("raft-stereo:" + old.string(), "v1.pfm"));
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("rose-train upgrade-checkpoint " + old.string()), std::string::npos)
      << refused.err;
  const auto upgraded = run_command(train("upgrade-checkpoint " + old.string()));
  ASSERT_EQ(upgraded.exit_code, 0) << upgraded.err;
  EXPECT_NE(upgraded.out.find("upgraded to the current format (3 tensors, raft-stereo)"),
            std::string::npos)
      << upgraded.out;
  const model::Checkpoint converted = model::load_checkpoint(old);
  EXPECT_EQ(converted.training["step"], 12);
  EXPECT_TRUE(torch::equal(converted.weights.at("cnet.conv1.weight"),
                           torch::arange(6, torch::kFloat).view({3, 2, 1, 1}) + 10));
  const auto again = run_command(train("upgrade-checkpoint " + old.string()));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("already in the current format"), std::string::npos) << again.out;
}

// `export --out` and `upgrade-checkpoint --out` replace only an earlier file of their own kind,
// and only with --force: never the checkpoint, another of the run's, the catalog, a dataset's
// image, a link or a device.
TEST_F(RoseTrainWeightsTest, AnExportOrAnUpgradeNeverReplacesAFileItDidNotMake) {
  pretrained();
  const fs::path checkpoint = path("pretrain") / "last.ckpt";
  const fs::path step = path("pretrain") / "checkpoints" / "step-000001.ckpt";
  const fs::path catalog = folder_->path() / "c.db";
  const fs::path image = folder_->path() / "sample" / "training" / "image_2" / "000000_10.png";
  const fs::path link = path("link.pth");
  fs::create_symlink(path("nowhere"), link);
  std::vector<fs::path> devices;
  if (::mknod(path("device.pth").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
    devices.push_back(path("device.pth"));  // as root: a copy of /dev/null's node

  const std::string to_export =
      "export --checkpoint " + checkpoint.string() + " --format released --out ";
  const std::string to_upgrade = "upgrade-checkpoint " + checkpoint.string() + " --out ";
  for (const auto& [command, out, kind] :
       {std::tuple{to_export, path("x.pth"), std::string("an earlier export")},
        std::tuple{to_upgrade, path("copy.ckpt"),
                   std::string("a toolkit checkpoint outside any training run's folder")}}) {
    ASSERT_EQ(run_command(train(command + out.string())).exit_code, 0) << command;
    const auto again = run_command(train(command + out.string()));
    EXPECT_EQ(again.exit_code, 2) << again.err;
    EXPECT_NE(again.err.find("--out " + out.string() + " exists (" + kind), std::string::npos)
        << again.err;
    EXPECT_EQ(run_command(train(command + out.string() + " --force")).exit_code, 0) << command;
  }
  std::vector<std::tuple<std::string, fs::path, std::string>> refused = {
      {to_export, checkpoint, "exists and is a toolkit checkpoint, not an earlier export"},
      {to_export, step, "exists and is a toolkit checkpoint"},
      {to_export, catalog, "is an SQLite database"},
      {to_export, image, "exists and is no PyTorch zip archive"},
      {to_export, link, "is a symbolic link"},
      {to_upgrade, step,
       "exists and is a checkpoint of the training run in " + path("pretrain").string()},
      {to_upgrade, catalog, "is an SQLite database"},
      {to_upgrade, image, "exists and is no toolkit checkpoint"},
      {to_upgrade, path("x.pth"), "exists and is no toolkit checkpoint"},
      {to_upgrade, link, "is a symbolic link"}};
  for (const fs::path& device : devices) {
    refused.emplace_back(to_export, device, "is a device");
    refused.emplace_back(to_upgrade, device, "is a device");
  }
  for (const auto& [command, out, words] : refused) {
    const bool regular = fs::is_regular_file(fs::symlink_status(out));
    const std::string before = regular ? testing::read_bytes(out) : "";
    const auto result = run_command(train(command + out.string() + " --force"));
    EXPECT_EQ(result.exit_code, 2) << command << out;
    EXPECT_NE(result.err.find(out.string() + " " + words), std::string::npos)
        << command << out << "\n"
        << result.err;
    if (regular) {
      EXPECT_EQ(testing::read_bytes(out), before) << out;
    } else {
      EXPECT_FALSE(fs::is_regular_file(fs::symlink_status(out))) << out;
    }
  }
  EXPECT_FALSE(fs::exists(path("nowhere")));
}

}  // namespace
}  // namespace rose

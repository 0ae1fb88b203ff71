// The TorchScript translator on modules the test defines, scripts and saves itself: exact
// normalisation, padding on odd sizes and cropping back (y = -x), downscaling to max_side, batches,
// stereo fusion against a network with per-call randomness, broken modules (also through
// rose-synth run, which records them as failed and exits 3), and two networks for one weather
// side by side in the catalog and in rose-bench.

#include "rose/translate/torchscript_translator.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/core/process_exit.h"
#include "rose/data/street_scene.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/stereo_consistency.h"
#include "rose/translate/translator_registry.h"
#include "scripted_module.h"
#include "test_support.h"

namespace rose::translate {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

using testing::save_scripted_module;

// -x, after checking that the batch is padded to a multiple of 8.
const char* const kNegation = R"(
def forward(self, x):
    assert x.size(2) % 8 == 0 and x.size(3) % 8 == 0
    return -x
)";

// -x, after checking that the forward holds `images` images.
std::string negation_of(int images) {
  return "\ndef forward(self, x):\n    assert x.size(0) == " + std::to_string(images) +
         "\n    return -x\n";
}

// Its own random brightness per image: a network with randomness.
const char* const kRandomBrightness = R"(
def forward(self, x):
    return torch.clamp(x * 0.8 + 0.25 * torch.randn([x.size(0), 1, 1, 1]), -1.0, 1.0)
)";

StereoScene scene_of(const cv::Mat& left, const cv::Mat& right) {
  StereoScene scene;
  scene.left = left;
  scene.right = right;
  return scene;
}

TEST(TorchScriptTranslator, ItsFactoryLoadsOnceAndMakesTranslatorsAsOftenAsAsked) {
  TemporaryFolder folder;
  const fs::path file =
      save_scripted_module(folder / "negate.pt", kNegation,
                           R"({"name": "negate", "weather": "inverted", "multiple_of": 8})");
  const TranslatorFactory factory = make_translator_factory("torchscript:" + file.string(), {});
  EXPECT_EQ(factory.weathers, std::vector<std::string>{"inverted"});
  EXPECT_EQ(factory.network_name, "negate");
  const cv::Mat image = testing::make_rgb_image(16, 8, 3);
  const auto first = factory.make("inverted"), second = factory.make("inverted");
  EXPECT_EQ(first->version(), second->version());
  const TranslatedPair a = first->translate(scene_of(image, image), {}, 1);
  const TranslatedPair b = second->translate(scene_of(image, image), {}, 1);
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.left, image, cv::NORM_INF), 0.0);  // it ran the network

  TranslatorRequest relabelled;
  relabelled.weathers = {"night"};
  EXPECT_EQ(make_translator_factory("torchscript:" + file.string(), relabelled).weathers,
            relabelled.weathers);
}

TEST(TorchScriptTranslator, NormalisesPadsAndCropsBackExactly) {
  TemporaryFolder folder;
  const fs::path file =
      save_scripted_module(folder / "negate.pt", kNegation,
                           R"({"name": "negate", "weather": "inverted", "multiple_of": 8})");
  const LoadedTranslator loaded = load_torchscript_translator(file, {}, nullptr);
  EXPECT_EQ(loaded.name, "negate");
  EXPECT_EQ(loaded.weather, "inverted");
  EXPECT_NE(loaded.translator->version().find("xxh3:"), std::string::npos);
  const cv::Mat left = testing::make_rgb_image(37, 21, 1),
                right = testing::make_rgb_image(37, 21, 2);
  const TranslatedPair pair = loaded.translator->translate(scene_of(left, right), {}, 7);
  ASSERT_EQ(pair.left.size(), left.size());
  ASSERT_EQ(pair.right.size(), right.size());
  ASSERT_EQ(pair.left.type(), CV_8UC3);
  cv::Mat expected_left, expected_right;
  cv::subtract(cv::Scalar::all(255), left, expected_left);
  cv::subtract(cv::Scalar::all(255), right, expected_right);
  EXPECT_EQ(cv::norm(pair.left, expected_left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(pair.right, expected_right, cv::NORM_INF), 0.0);
}

TEST(TorchScriptTranslator, DownscalesToMaxSideAndScalesBack) {
  TemporaryFolder folder;
  const fs::path file = save_scripted_module(folder / "small.pt", R"(
def forward(self, x):
    assert x.size(3) <= 64
    return -x
)",
                                             R"({"multiple_of": 4, "max_side": 64})");
  const cv::Mat grey(120, 200, CV_8UC3, cv::Scalar(40, 80, 120));
  const TranslatedPair pair = load_torchscript_translator(file, {}, nullptr)
                                  .translator->translate(scene_of(grey, grey), {}, 1);
  ASSERT_EQ(pair.left.size(), grey.size());
  EXPECT_LE(
      cv::norm(pair.left, cv::Mat(120, 200, CV_8UC3, cv::Scalar(215, 175, 135)), cv::NORM_INF),
      1.0);
}

TEST(TorchScriptTranslator, TranslatesABatchOfPairsInOneForward) {
  TemporaryFolder folder;
  // A deterministic network may share a forward between pairs: here all three (--batch 3).
  const fs::path file = save_scripted_module(folder / "batch.pt", negation_of(6),
                                             R"({"multiple_of": 8, "deterministic": true})");
  TorchScriptTranslatorOptions options;
  options.images_per_forward = 6;
  const auto loaded = load_torchscript_translator(file, options, nullptr);
  std::vector<StereoScene> scenes;
  for (unsigned i = 0; i < 3; ++i)
    scenes.push_back(
        scene_of(testing::make_rgb_image(24, 16, i), testing::make_rgb_image(24, 16, i + 9)));
  const auto pairs =
      loaded.translator->translate_batch({&scenes[0], &scenes[1], &scenes[2]}, {}, {1, 2, 3});
  ASSERT_EQ(pairs.size(), 3u);
  cv::Mat expected;
  cv::subtract(cv::Scalar::all(255), scenes[2].right, expected);
  EXPECT_EQ(cv::norm(pairs[2].right, expected, cv::NORM_INF), 0.0);
}

TEST(TorchScriptTranslator, OnTheCpuEachViewHasItsOwnForward) {
  TemporaryFolder folder;
  const fs::path file =
      save_scripted_module(folder / "one.pt", negation_of(1), R"({"multiple_of": 8})");
  const auto loaded = load_torchscript_translator(file, {}, nullptr);
  EXPECT_EQ(loaded.preferred_batch, 1u);
  const cv::Mat image = testing::make_rgb_image(24, 16, 1);
  EXPECT_NO_THROW(loaded.translator->translate(scene_of(image, image), {}, 1));
}

TEST(TorchScriptTranslator, APairsBytesDoNotDependOnTheBatchItWasIn) {
  // A network with randomness, batched however the run formed its batches (a resumed run forms
  // others): each pair gets the bytes it gets alone.
  TemporaryFolder folder;
  const fs::path file =
      save_scripted_module(folder / "random.pt", kRandomBrightness, R"({"multiple_of": 8})");
  std::vector<StereoScene> scenes;
  for (unsigned i = 0; i < 3; ++i)
    scenes.push_back(
        scene_of(testing::make_rgb_image(24, 16, i), testing::make_rgb_image(24, 16, i + 9)));
  for (const int per_forward : {0, 2, 6}) {
    TorchScriptTranslatorOptions options;
    options.images_per_forward = per_forward;
    const auto loaded = load_torchscript_translator(file, options, nullptr);
    const auto batched =
        loaded.translator->translate_batch({&scenes[0], &scenes[1], &scenes[2]}, {}, {11, 12, 13});
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const TranslatedPair alone = loaded.translator->translate(scenes[i], {}, 11 + i);
      EXPECT_EQ(cv::norm(batched[i].left, alone.left, cv::NORM_INF), 0.0) << per_forward;
      EXPECT_EQ(cv::norm(batched[i].right, alone.right, cv::NORM_INF), 0.0) << per_forward;
    }
    // The draws are the pair's own: another seed, other bytes; the views differ.
    const TranslatedPair other = loaded.translator->translate(scenes[0], {}, 99);
    EXPECT_GT(cv::norm(other.left, batched[0].left, cv::NORM_INF), 0.0);
  }
}

TEST(TorchScriptTranslator, StereoFuseRestoresConsistencyOfAPerViewNetwork) {
  TemporaryFolder folder;
  // Each view gets its own random brightness shift and noise, as a per-view GAN invents its own
  // details: the pair no longer agrees.
  const fs::path file =
      save_scripted_module(folder / "random.pt", R"(
def forward(self, x):
    shift = 0.25 * torch.randn([x.size(0), 1, 1, 1])
    return torch.clamp(x * 0.8 + shift + 0.05 * torch.randn_like(x), -1.0, 1.0)
)",
                           R"({"name": "random", "weather": "night", "multiple_of": 8})");
  data::StreetSceneOptions options;
  options.width = 320;
  options.height = 128;
  const data::StreetSceneFrame frame = data::render_street_scene(options, 0);
  data::StereoFrame loaded_frame;
  loaded_frame.left = frame.left;
  loaded_frame.right = frame.right;
  loaded_frame.disparity = frame.disparity;
  loaded_frame.disparity_right = frame.disparity_right;
  loaded_frame.calibration = frame.calibration;
  const StereoScene scene = make_stereo_scene(loaded_frame);

  const auto plain = load_torchscript_translator(file, {}, nullptr);
  TorchScriptTranslatorOptions fuse;
  fuse.stereo_fuse = true;
  const auto fused = load_torchscript_translator(file, fuse, nullptr);
  EXPECT_TRUE(fused.translator->needs_depth());
  EXPECT_NE(plain.translator->version(), fused.translator->version());
  // The median over five draws: one unlucky draw of the two views' brightness can put a large step
  // at the edge of the fused region.
  const auto median_score = [&](const LoadedTranslator& loaded) {
    std::vector<double> scores;
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
      scores.push_back(
          score_consistency(scene, frame.disparity, loaded.translator->translate(scene, {}, seed))
              .score);
    std::nth_element(scores.begin(), scores.begin() + 2, scores.end());
    return scores[2];
  };
  const double plain_score = median_score(plain), fused_score = median_score(fused);
  std::cout << "median consistency score: per-view " << plain_score << ", stereo-fused "
            << fused_score << '\n';
  EXPECT_GT(plain_score, 3.0);
  EXPECT_LT(fused_score, 0.5 * plain_score);
  // The seed makes the randomness reproducible.
  const TranslatedPair again = plain.translator->translate(scene, {}, 3);
  EXPECT_EQ(cv::norm(again.left, plain.translator->translate(scene, {}, 3).left, cv::NORM_INF),
            0.0);
}

// A program that never returns: its forward runs in a thread that is still running once the
// work is done.
const char* const kForever = R"(
def forward(self, x):
    while bool(x.abs().sum() >= 0.0):
        x = x * 1.0
    return x
)";

// A program that never returns fails its pair after the time limit, and is not run again. The
// process then ends through finish_process, as every tool's does: a normal exit runs LibTorch's
// static destructors under the thread still in the program, and can crash after the work is done.
// In a child process of its own (the thread outlives the test).
TEST(TorchScriptTranslatorDeathTest, AForwardThatNeverReturnsFailsAfterTheLimit) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  TemporaryFolder folder;
  const fs::path file = save_scripted_module(folder / "forever.pt", kForever, "{}");
  const auto translate_twice_and_finish = [&] {
    TorchScriptTranslatorOptions options;
    options.forward_limit_s = 1.0;
    const LoadedTranslator loaded = load_torchscript_translator(file, options, nullptr);
    const cv::Mat image = testing::make_rgb_image(16, 8, 1);
    for (const char* words : {"forward did not return within 1 s (--timeout sets the limit)",
                              "an earlier forward did not return within 1 s"}) {
      try {
        loaded.translator->translate(scene_of(image, image), {}, 1);
        std::cerr << "a forward that never returns returned\n";
        std::_Exit(1);
      } catch (const core::FileError& error) {
        const std::string what = error.what();
        if (error.path() != file || what.find(words) == std::string::npos) {
          std::cerr << "unexpected error: " << what << '\n';
          std::_Exit(1);
        }
        std::cerr << "refused as expected: " << what << '\n';
      }
    }
    fs::remove_all(folder.path());  // the child's own folder: nothing after this cleans it
    core::finish_process(0);
    std::cerr << "finish_process returned after an abandoned forward\n";
    std::_Exit(1);
  };
  EXPECT_EXIT(translate_twice_and_finish(), ::testing::ExitedWithCode(0),
              "refused as expected: .*forward did not return within 1 s");
}

// Through the tool: every pair fails and is recorded (the first after the limit, the rest at once)
// and rose-synth exits 3, not with a crash on its way out.
TEST(TorchScriptTranslator, RoseSynthRecordsAForwardPastItsTimeoutAndExitsThree) {
  TemporaryFolder folder;
  const std::string synth = ROSE_SYNTH_EXECUTABLE;
  ASSERT_EQ(testing::run_command(synth + " sample --out " + (folder / "sample").string() +
                                 " --frames 2 --size 64x32")
                .exit_code,
            0);
  ASSERT_EQ(testing::run_command(synth + " index --quiet --db " + (folder / "c.db").string() +
                                 " --dataset kitti2015 --root " + (folder / "sample").string())
                .exit_code,
            0);
  const fs::path forever = save_scripted_module(folder / "forever.pt", kForever,
                                                R"({"name": "forever", "weather": "night"})");
  const auto result = testing::run_command(
      synth + " run --depth gt --timeout 1 --db " + (folder / "c.db").string() + " --out " +
      (folder / "out").string() + " --translator torchscript:" + forever.string());
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("forward did not return within 1 s"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("an earlier forward did not return"), std::string::npos) << result.err;
}

TEST(TorchScriptTranslator, BrokenModulesGiveErrorsNamingTheFile) {
  TemporaryFolder folder;
  const cv::Mat image = testing::make_rgb_image(16, 8, 1);
  const auto expect_error = [&](const fs::path& file, const std::string& words) {
    try {
      load_torchscript_translator(file, {}, nullptr)
          .translator->translate(scene_of(image, image), {}, 1);
      FAIL() << "expected an error for " << file;
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), file);
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  expect_error(save_scripted_module(folder / "throws.pt", R"(
def forward(self, x):
    return torch.matmul(x, x)
)",
                                    "{}"),
               "forward failed");
  if (testing::python_torch_available()) {
    // What the program raises is the message, after the toolkit's words, without the traceback.
    const fs::path raises = folder / "raises.pt";
    ASSERT_TRUE(
        testing::script_with_python(raises, R"(def forward(self, x: torch.Tensor) -> torch.Tensor:
    if x.shape[1] == 3:
        raise RuntimeError("trained on four-channel input")
    return x)"));
    expect_error(raises, "forward failed: builtins.RuntimeError: trained on four-channel input");
  }
  expect_error(save_scripted_module(folder / "shape.pt", R"(
def forward(self, x):
    return x[:, 0:1]
)",
                                    "{}"),
               "shape");
  expect_error(save_scripted_module(folder / "range.pt", R"(
def forward(self, x):
    return x * 5.0 + 3.0
)",
                                    "{}"),
               "outside its input range");
  // Sizes are whole numbers of pixels: 8.5 and 1e12 are refused, not cut to another size.
  for (const char* metadata : {R"({"multiple_of": 8.5})", R"({"multiple_of": 1000000000000})",
                               R"({"multiple_of": 0})", R"({"max_side": "big"})"}) {
    const fs::path file = save_scripted_module(folder / "sizes.pt", kNegation, metadata);
    try {
      load_torchscript_translator(file, {}, nullptr);
      ADD_FAILURE() << metadata << " was accepted";
    } catch (const core::FileError& error) {
      EXPECT_NE(std::string(error.what()).find("must be a whole number"), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
    }
  }
  // Sizes no network uses: a 1-pixel rendition, padding to 4096.
  for (const auto& [metadata, words] : std::vector<std::pair<std::string, std::string>>{
           {R"({"max_side": 1, "multiple_of": 1})", "max_side must be at least 64"},
           {R"({"multiple_of": 4096})", "multiple_of must be 1 to 512"}}) {
    const fs::path file = save_scripted_module(folder / "bounds.pt", kNegation, metadata);
    try {
      load_torchscript_translator(file, {}, nullptr);
      ADD_FAILURE() << metadata << " was accepted";
    } catch (const core::FileError& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  }
  testing::write_text(folder / "junk.pt", "not a TorchScript file");
  EXPECT_THROW(load_torchscript_translator(folder / "junk.pt", {}, nullptr), core::FileError);
  EXPECT_THROW(load_torchscript_translator(folder / "missing.pt", {}, nullptr), core::FileError);
}

TEST(TorchScriptTranslator, RoseSynthRecordsFailuresAndExitsThree) {
  TemporaryFolder folder;
  const std::string synth = ROSE_SYNTH_EXECUTABLE;
  ASSERT_EQ(testing::run_command(synth + " sample --out " + (folder / "sample").string() +
                                 " --frames 2 --size 160x64")
                .exit_code,
            0);
  ASSERT_EQ(testing::run_command(synth + " index --quiet --db " + (folder / "c.db").string() +
                                 " --dataset kitti2015 --root " + (folder / "sample").string())
                .exit_code,
            0);
  // Declared deterministic, as the exporter declares its networks: --batch changes no bytes.
  const fs::path good = save_scripted_module(
      folder / "negate.pt", kNegation,
      R"({"name": "negate", "weather": "inverted", "multiple_of": 8, "deterministic": true})");
  auto result = testing::run_command(
      synth + " run --quiet --depth gt --db " + (folder / "c.db").string() + " --out " +
      (folder / "out").string() + " --translator torchscript:" + good.string() + " --batch 2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // A weather name from the command line or from rose.json becomes a folder: no escaping --out.
  const auto escaping =
      testing::run_command(synth + " run --quiet --depth gt --db " + (folder / "c.db").string() +
                           " --out " + (folder / "out").string() + " --weather ../../x" +
                           " --translator torchscript:" + good.string());
  EXPECT_EQ(escaping.exit_code, 2) << escaping.err;
  // A bad name in the file is the file's problem: exit 1, naming it.
  for (const char* metadata :
       {R"({"name": "../up", "weather": "inverted"})", R"({"name": 5, "weather": "inverted"})",
        R"({"name": "up", "weather": "night_up"})"}) {
    const fs::path bad_name = save_scripted_module(folder / "bad.pt", kNegation, metadata);
    const auto refused = testing::run_command(
        synth + " run --quiet --depth gt --db " + (folder / "c.db").string() + " --out " +
        (folder / "out").string() + " --translator torchscript:" + bad_name.string());
    EXPECT_EQ(refused.exit_code, 1) << metadata << "\n" << refused.err;
    EXPECT_NE(refused.err.find(bad_name.string() + ": rose.json"), std::string::npos)
        << refused.err;
  }
  EXPECT_FALSE(fs::exists(folder / "x"));
  EXPECT_TRUE(fs::exists(folder / "out/inverted_negate" /
                         catalog::dataset_folder("kitti2015", folder / "sample") /
                         "training/image_2/000000_10.png"));
  const std::string run_good = synth + " run --quiet --depth gt --db " +
                               (folder / "c.db").string() + " --out " + (folder / "out").string() +
                               " --translator torchscript:" + good.string();
  result = testing::run_command(run_good);
  EXPECT_NE(result.out.find("synthesised 0 renditions, 0 rejected, 0 failed, 2 already done"),
            std::string::npos)
      << result.out;
  // Another network in the same file: its hash changes the translator's version, so it is redone.
  save_scripted_module(
      good, R"(
def forward(self, x):
    return -0.5 * x
)",
      R"({"name": "negate", "weather": "inverted", "multiple_of": 8, "deterministic": true})");
  result = testing::run_command(run_good);
  EXPECT_NE(result.out.find("synthesised 2 renditions"), std::string::npos) << result.out;

  const fs::path broken = save_scripted_module(folder / "broken.pt", R"(
def forward(self, x):
    return x[:, :, 0:1]
)",
                                               R"({"name": "broken", "weather": "night"})");
  result = testing::run_command(synth + " run --quiet --depth gt --db " +
                                (folder / "c.db").string() + " --out " + (folder / "out").string() +
                                " --translator torchscript:" + broken.string());
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find(broken.string()), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("2 failed"), std::string::npos) << result.out;
}

TEST(TorchScriptTranslator, TwoNetworksForOneWeatherKeepTheirOwnRenditionsAndLabels) {
  TemporaryFolder folder;
  const std::string synth = ROSE_SYNTH_EXECUTABLE;
  const std::string db = (folder / "c.db").string();
  ASSERT_EQ(testing::run_command(synth + " sample --out " + (folder / "sample").string() +
                                 " --frames 2 --size 160x64")
                .exit_code,
            0);
  ASSERT_EQ(testing::run_command(synth + " index --quiet --db " + db + " --dataset kitti2015 " +
                                 "--root " + (folder / "sample").string())
                .exit_code,
            0);
  const fs::path negate = save_scripted_module(
      folder / "negate.pt", kNegation,
      R"({"name": "negate", "weather": "night", "multiple_of": 8, "deterministic": true})");
  const fs::path halve = save_scripted_module(
      folder / "halve.pt", R"(
def forward(self, x):
    return 0.5 * x - 0.5
)",
      R"({"name": "halve", "weather": "night", "multiple_of": 8, "deterministic": true})");
  const auto run_network = [&](const fs::path& network) {
    return testing::run_command(synth + " run --quiet --depth gt --db " + db + " --out " +
                                (folder / "out").string() +
                                " --translator torchscript:" + network.string());
  };
  auto result = run_network(negate);
  EXPECT_NE(result.out.find("synthesised 2 renditions"), std::string::npos) << result.out;
  result = run_network(halve);
  EXPECT_NE(result.out.find("synthesised 2 renditions"), std::string::npos) << result.out;
  // The second network did not take the first one's rows: nothing of the first is redone.
  result = run_network(negate);
  EXPECT_NE(result.out.find("synthesised 0 renditions, 0 rejected, 0 failed, 2 already done"),
            std::string::npos)
      << result.out;

  result = testing::run_command(synth + " status --json --db " + db);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json status = nlohmann::json::parse(result.out)["renditions"];
  for (const char* name : {"night_negate", "night_halve"}) {
    ASSERT_TRUE(status.contains(name)) << status.dump();
    EXPECT_EQ(status[name]["done"], 2) << name;
    EXPECT_EQ(status[name]["translator"], "torchscript") << name;
  }

  // rose-bench scores each under its own label (requiring both fails if one is missing).
  result = testing::run_command(std::string(ROSE_BENCH_EXECUTABLE) + " run --quiet --db " + db +
                                " --predictor sgbm --name both --weather "
                                "syn-night-negate,syn-night-halve");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("scored 4 pairs, 0 failed"), std::string::npos) << result.out;

  // A network whose name reads as a severity would share the physics weather's folder.
  const fs::path severity_like = save_scripted_module(
      folder / "s5.pt", kNegation, R"({"name": "s5", "weather": "night", "multiple_of": 8})");
  result = run_network(severity_like);
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(severity_like.string()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("reads as a severity"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(folder / "out/night_s5"));
  // A network has no severities.
  result = testing::run_command(synth + " run --quiet --depth gt --db " + db + " --out " +
                                (folder / "out").string() +
                                " --translator torchscript:" + negate.string() + " --severity 5");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("--severity is for physics translators"), std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace rose::translate

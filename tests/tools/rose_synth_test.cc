// End-to-end runs of the rose-synth executable: what a user types, what they get back.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

TEST(RoseSynth, SampleIndexListJson) {
  TemporaryFolder folder;
  const std::string sample = (folder / "sample").string();
  const std::string db = (folder / "catalog.db").string();
  auto result = run_command(synth("sample --out " + sample + " --frames 3 --size 160x64 --seed 3"));
  ASSERT_EQ(result.exit_code, 0) << result.err;

  result = run_command(synth("index --db " + db + " --dataset kitti2015 --root " + sample));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("3 added"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("[3/3]"), std::string::npos) << result.err;  // progress, not a tty

  result = run_command(synth("index --db " + db + " --dataset kitti2015 --root " + sample));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("3 unchanged"), std::string::npos) << result.out;

  result = run_command(synth("list --db " + db + " --json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto samples = nlohmann::json::parse(result.out);
  ASSERT_TRUE(samples.is_array());
  ASSERT_EQ(samples.size(), 3u);
  for (const char* key : {"id", "dataset", "split", "sequence", "frame", "weather", "left", "right",
                          "disparity", "width", "height", "calib"})
    EXPECT_TRUE(samples[0].contains(key)) << key;
  for (const char* key : {"fx", "fy", "cx", "cy", "baseline_m", "doffs"})
    EXPECT_TRUE(samples[0]["calib"].contains(key)) << key;
  EXPECT_EQ(samples[0]["dataset"], "kitti2015");
  EXPECT_EQ(samples[0]["split"], "training");
  EXPECT_EQ(samples[0]["weather"], "clear");
  EXPECT_EQ(samples[0]["width"], 160);
  EXPECT_EQ(samples[0]["height"], 64);
  EXPECT_EQ(samples[0]["left"], "training/image_2/000000_10.png");
  EXPECT_EQ(samples[0]["disparity"], "training/disp_occ_0/000000_10.png");
  EXPECT_DOUBLE_EQ(samples[0]["calib"]["baseline_m"].get<double>(), 0.54);

  result = run_command(synth("list --db " + db + " --json --weather night"));
  EXPECT_EQ(nlohmann::json::parse(result.out).size(), 0u);
  result = run_command(synth("list --db " + db));
  EXPECT_NE(result.out.find("000002_10"), std::string::npos);
}

TEST(RoseSynth, SampleIsReproducible) {
  TemporaryFolder folder;
  for (const char* name : {"a", "b"})
    ASSERT_EQ(run_command(synth("sample --out " + (folder / name).string() +
                                " --frames 1 --size 96x32 --seed 11"))
                  .exit_code,
              0);
  for (const char* file : {"training/image_2/000000_10.png", "training/image_3/000000_10.png",
                           "training/disp_occ_0/000000_10.png", "training/obj_map/000000_10.png"})
    EXPECT_EQ(testing::read_bytes(folder / "a" / file), testing::read_bytes(folder / "b" / file))
        << file;
}

TEST(RoseSynth, SkippedSamplesExitWithThree) {
  TemporaryFolder folder;
  testing::write_kitti2015_frame(folder / "kitti", "training", 0);
  testing::write_kitti2015_frame(folder / "kitti", "training", 1);
  std::filesystem::remove(folder / "kitti/training/image_3/000001_10.png");
  const auto result =
      run_command(synth("index --quiet --db " + (folder / "c.db").string() +
                        " --dataset kitti2015 --root " + (folder / "kitti").string()));
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.out.find("1 added"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("image_3/000001_10.png: missing right image (file does not exist)"),
            std::string::npos)
      << result.err;
}

TEST(RoseSynth, ErrorsAndExitCodes) {
  TemporaryFolder folder;
  const std::string db = (folder / "c.db").string();
  auto result = run_command(synth("index --db " + db + " --dataset kitti2016 --root /tmp"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("unknown dataset 'kitti2016'"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(db));  // nothing created for a usage error

  result = run_command(
      synth("index --db " + db + " --dataset kitti2015 --root " + folder.path().string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("not a kitti2015 layout"), std::string::npos) << result.err;

  result = run_command(synth("list --db " + (folder / "absent.db").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("absent.db: no catalog here"), std::string::npos) << result.err;

  result = run_command(synth("sample --out x --size 12by4"));
  EXPECT_EQ(result.exit_code, 2);
  result = run_command(synth("index --db " + db));  // missing required options
  EXPECT_EQ(result.exit_code, 2);
  result = run_command(synth("frobnicate"));
  EXPECT_EQ(result.exit_code, 2);
  // Seeds are whole decimal numbers in range, never clamped or read as hexadecimal.
  for (const char* seed : {"18446744073709551616", "1e23", "0x10", "-1"}) {
    result = run_command(synth("sample --out " + (folder / "s").string() + " --seed " + seed));
    EXPECT_EQ(result.exit_code, 2) << seed;
    EXPECT_NE(result.err.find("--seed: '" + std::string(seed) + "' is "), std::string::npos)
        << seed << ": " << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "s"));
}

TEST(RoseSynth, HelpAndVersion) {
  auto result = run_command(synth("--help"));
  EXPECT_EQ(result.exit_code, 0);
  for (const char* command : {"sample", "index", "list"})
    EXPECT_NE(result.out.find(command), std::string::npos) << command;
  result = run_command(synth("index --help"));
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("kitti2015"), std::string::npos);
  result = run_command(synth("--version"));
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("rose-synth 0.1.0 (git "), std::string::npos) << result.out;
}

TEST(RoseSynth, HelpIsWrappedToAHundredColumns) {
  for (const std::string command : {"", "run ", "index ", "export "}) {
    const auto result = run_command(synth(command + "--help"));
    ASSERT_EQ(result.exit_code, 0) << command;
    std::istringstream lines(result.out);
    std::string line;
    std::size_t count = 0;
    while (std::getline(lines, line)) {
      ++count;
      EXPECT_LE(line.size(), 100u) << command << "--help: " << line;
    }
    EXPECT_GT(count, 5u) << command;
  }
  // The descriptions are all still there, only wrapped.
  const auto run = run_command(synth("run --help"));
  for (const char* word : {"snow,", "identity", "rose.json)", "Worker threads (0: all cores)"})
    EXPECT_NE(run.out.find(word), std::string::npos) << word << " in " << run.out;
}

}  // namespace
}  // namespace rose

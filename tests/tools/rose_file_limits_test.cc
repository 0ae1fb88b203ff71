// Files crafted to exhaust memory or to hang a reader are refused by name before the memory is
// taken: every command here runs under a 1 GB address-space limit (ulimit -v), which each of these
// files would blow through tens of times over if it were read as it asks.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "rose/data/image_io.h"
#include "rose/data/pfm.h"
#include "rose_train_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::TemporaryFolder;

constexpr const char* kOneGigabyte = "ulimit -v 1048576; timeout 120 ";

std::string bench_within_a_gigabyte(const std::string& arguments) {
  return std::string(kOneGigabyte) + ROSE_BENCH_EXECUTABLE + " " + arguments;
}
std::string train_within_a_gigabyte(const std::string& arguments) {
  return std::string(kOneGigabyte) + ROSE_TRAIN_EXECUTABLE + " " + arguments;
}

// A refusal: a non-zero exit that is not the limit's kill (a signal, or bad_alloc's abort), with
// the file named and `says` in the message.
void expect_refused_within_limits(const testing::CommandResult& result, const fs::path& file,
                                  const std::string& says) {
  EXPECT_NE(result.exit_code, 0) << result.err;
  EXPECT_LT(result.exit_code, 124) << "killed or timed out: " << result.err;
  EXPECT_NE(result.err.find(file.string()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(says), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("bad_alloc"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("DefaultCPUAllocator"), std::string::npos) << result.err;
}

class RoseFileLimitsTest : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return folder_.path() / name; }
  // rose-bench predict with `predictor` on a pair of small images of the folder.
  std::string predict(const std::string& predictor) const {
    return bench_within_a_gigabyte("predict --predictor " + predictor + " --left " +
                                   pair_[0].string() + " --right " + pair_[1].string() + " --out " +
                                   path("out.pfm").string());
  }
  void SetUp() override {
    for (int i = 0; i < 2; ++i) {
      pair_[i] = path(i == 0 ? "left.png" : "right.png");
      data::write_image(pair_[i], testing::make_rgb_image(128, 64, i + 1));
    }
  }
  // Runs `script` (Python with torch as `torch`, the folder as `folder`) to craft files.
  void craft(const std::string& script) const {
    testing::write_text(path("craft.py"),
                        "import os, sys, torch, zipfile\nfolder = sys.argv[1]\n" + script);
    const auto result = run_command("/usr/bin/python3 " + path("craft.py").string() + " " +
                                    folder_.path().string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }

  TemporaryFolder folder_;
  fs::path pair_[2];
};

// One 1 MB string shared through a 12-level graph of dicts (within the nesting limit): 8,192
// copies (8 GB) if the names and strings are copied out as the graph is walked.
TEST_F(RoseFileLimitsTest, AStringSharedThroughThePicklesMemoIsRefusedBeforeItIsCopied) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  craft(
      "s = 'x' * (1 << 20)\n"
      "d = {'a': s, 'b': s}\n"
      "for level in range(12): d = {'a': d, 'b': d}\n"
      "torch.save({'model': {'w': torch.zeros(2)}, 'meta': d}, os.path.join(folder, "
      "'shared.pth'))\n");
  ASSERT_LT(fs::file_size(path("shared.pth")), 4u << 20);
  expect_refused_within_limits(run_command(predict("rose:" + path("shared.pth").string())),
                               path("shared.pth"), "expand to far more than the pickle holds");
}

// 1,024 names of one 8 MB storage: 8 GB of copies if each view reads the storage again.
TEST_F(RoseFileLimitsTest, ManyTensorsOfOneStorageAreRefusedBeforeTheyAreCopied) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  craft(
      "base = torch.zeros(1 << 21)\n"
      "torch.save({'t%d' % i: base for i in range(1024)}, os.path.join(folder, 'views.pth'))\n"
      "torch.save({'t%d' % i: base[i * 2048:(i + 1) * 2048] for i in range(1024)},\n"
      "           os.path.join(folder, 'slices.pth'))\n");
  expect_refused_within_limits(run_command(predict("rose:" + path("views.pth").string())),
                               path("views.pth"), "times the bytes the file holds");
  // Views that share out their storage are read (and then found not to be a RoSe network).
  const auto slices = run_command(predict("rose:" + path("slices.pth").string()));
  EXPECT_EQ(slices.err.find("times the bytes the file holds"), std::string::npos) << slices.err;
}

// A toolkit checkpoint's tensor table of 200,000 empty tensors, and one tensor of shape
// [2^63 - 1, 2] whose size overflows: each refused from the header, before a tensor is made.
TEST_F(RoseFileLimitsTest, AHugeTensorTableOrAnOverflowingShapeIsRefusedFromTheHeader) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  craft(
      "import json, struct\n"
      "def container(name, tensors):\n"
      "    header = json.dumps({'content': {'format': 'rose-checkpoint', 'version': 3},\n"
      "                         'tensors': tensors}).encode()\n"
      "    header += b' ' * (-(24 + len(header)) % 64)\n"
      "    data = b'ROSECKPT' + struct.pack('<IIQ', 1, 0, len(header)) + header\n"
      "    open(os.path.join(folder, name), 'wb').write(data + b'\\0' * 8 + b'ROSE-END')\n"
      "empty = {'group': 'weights', 'dtype': 'float32', 'shape': [0]}\n"
      "container('many.ckpt', [dict(empty, name='t%d' % i) for i in range(200000)])\n"
      "container('wide.ckpt', [dict(empty, name='w', shape=[2**63 - 1, 2])])\n");
  expect_refused_within_limits(run_command(predict("rose:" + path("many.ckpt").string())),
                               path("many.ckpt"), "its header lists more than 100000 tensors");
  expect_refused_within_limits(run_command(predict("rose:" + path("wide.ckpt").string())),
                               path("wide.ckpt"), "declares more bytes than a file can hold");
}

// The stream reader opens `.data/version` by itself where there is one: compressed, 256 MB of
// digits from a file of a few hundred kilobytes.
TEST_F(RoseFileLimitsTest, ACompressedVersionRecordIsRefusedBeforeItIsInflated) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  craft(
      "plain = os.path.join(folder, 'plain.pth')\n"
      "torch.save({'w': torch.zeros(4)}, plain)\n"
      "with zipfile.ZipFile(plain) as source, zipfile.ZipFile(os.path.join(folder, 'bomb.pth'), "
      "'w') as out:\n"
      "    for info in source.infolist(): out.writestr(info, source.read(info.filename))\n"
      "    info = zipfile.ZipInfo(source.infolist()[0].filename.split('/')[0] + '/.data/version')\n"
      "    info.compress_type = zipfile.ZIP_DEFLATED\n"
      "    with out.open(info, 'w') as w:\n"
      "        for chunk in range(256): w.write(b'3' * (1 << 20))\n");
  ASSERT_LT(fs::file_size(path("bomb.pth")), 2u << 20);
  const fs::path bomb = path("bomb.pth");
  expect_refused_within_limits(run_command(predict("rose:" + bomb.string())), bomb,
                               "is compressed");
  expect_refused_within_limits(run_command(predict("raft-stereo:" + bomb.string())), bomb,
                               "is compressed");
}

// A recipe naming one 1 MB string 10,000 times through YAML aliases: 10 GB of JSON.
TEST_F(RoseFileLimitsTest, AYamlAliasOfALongStringRepeatedIsRefusedBeforeItIsExpanded) {
  std::ofstream yaml(path("bomb.yaml"));
  yaml << "name: bomb\nstep: pretrain\nnote: &s \"" << std::string(1 << 20, 'x') << "\"\nnotes: [";
  for (int i = 0; i < 10000; ++i) yaml << (i ? ", *s" : "*s");
  yaml << "]\n";
  yaml.close();
  for (const std::string& command :
       {train_within_a_gigabyte("describe --manifest " + path("bomb.yaml").string()),
        train_within_a_gigabyte("run --manifest " + path("bomb.yaml").string() + " --out " +
                                path("run").string())})
    expect_refused_within_limits(run_command(command), path("bomb.yaml"),
                                 "MiB of text (through YAML aliases)");
}

// /dev/zero never ends and a FIFO never answers: both are refused before they are opened.
TEST_F(RoseFileLimitsTest, ADeviceOrAPipeAsAPredictionOrGroundTruthIsRefusedAtOnce) {
  fs::create_symlink("/dev/zero", path("zero.pfm"));
  ASSERT_EQ(mkfifo(path("pipe.pfm").c_str(), 0600), 0);
  data::write_pfm(path("truth.pfm"), cv::Mat1f(8, 8, 4.0f));
  for (const auto& [pred, gt, named] : std::vector<std::tuple<fs::path, fs::path, fs::path>>{
           {path("zero.pfm"), path("truth.pfm"), path("zero.pfm")},
           {path("pipe.pfm"), path("truth.pfm"), path("pipe.pfm")},
           {path("truth.pfm"), path("pipe.pfm"), path("pipe.pfm")}}) {
    const auto result = run_command(
        bench_within_a_gigabyte("metrics --pred " + pred.string() + " --gt " + gt.string()));
    expect_refused_within_limits(result, named, "not a regular file");
  }
}

TEST_F(RoseFileLimitsTest, ThreadsAndIterationsHaveOneUpperBound) {
  for (const std::string setting :
       {"threads=100000", "train_iterations=5000", "validation_iterations=5000"}) {
    const auto result = run_command(train_within_a_gigabyte(
        "describe --manifest " + testing::recipe("sample-pretrain") + " --set " + setting));
    EXPECT_NE(result.exit_code, 0) << setting << ": " << result.err;
    EXPECT_NE(result.err.find(setting.substr(0, setting.find('='))), std::string::npos)
        << result.err;
  }
  const auto jobs = run_command(bench_within_a_gigabyte("run --db " + path("c.db").string() +
                                                        " --name x --predictor sgbm --jobs 5000"));
  EXPECT_NE(jobs.exit_code, 0);
  EXPECT_NE(jobs.err.find("--jobs: must be in [0, 1024], not 5000"), std::string::npos) << jobs.err;
}

}  // namespace
}  // namespace rose

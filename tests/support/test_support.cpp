#include "test_support.h"

#include <linux/capability.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "rose/catalog/dataset_indexer.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/data/pfm.h"
#include "rose/data/street_scene.h"

namespace rose::testing {
namespace fs = std::filesystem;

TemporaryFolder::TemporaryFolder() {
  std::string pattern = (fs::temp_directory_path() / "rose-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

bool enforce_file_permissions() {
  if (::geteuid() == 0) {
    for (const int capability : {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH})
      ::prctl(PR_CAPBSET_DROP, capability, 0, 0, 0);  // for the programs this process starts
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2] = {};
    if (::syscall(SYS_capget, &header, data) == 0) {
      const unsigned mask = ~((1u << CAP_DAC_OVERRIDE) | (1u << CAP_DAC_READ_SEARCH));
      data[0].effective &= mask;
      data[0].permitted &= mask;
      data[0].inheritable &= mask;
      ::syscall(SYS_capset, &header, data);
    }
  }
  TemporaryFolder probe;
  const fs::path locked = probe / "locked";
  write_text(locked, "x");
  fs::permissions(locked, fs::perms::none);
  const bool enforced = !std::ifstream(locked).is_open();
  fs::permissions(locked, fs::perms::owner_all);
  return enforced;
}

void write_text(const fs::path& path, const std::string& text) { write_bytes(path, text); }

void write_bytes(const fs::path& path, const std::string& bytes) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

cv::Mat make_rgb_image(int width, int height, unsigned seed) {
  cv::Mat image(height, width, CV_8UC3);
  std::mt19937 random(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at<cv::Vec3b>(y, x) = {static_cast<std::uint8_t>(random() & 0xFF),
                                   static_cast<std::uint8_t>((x * 7 + y * 3) & 0xFF),
                                   static_cast<std::uint8_t>((x * y + seed) & 0xFF)};
  return image;
}

void write_rgb_png(const fs::path& path, int width, int height, unsigned seed) {
  data::write_image(path, make_rgb_image(width, height, seed));
}

cv::Mat1f make_disparity(int width, int height, unsigned seed) {
  cv::Mat1f disparity(height, width);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(0.01f, 64.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      disparity(y, x) = (random() % 7 == 0) ? std::nanf("") : value(random);
  return disparity;
}

void write_pair(const fs::path& root, const std::string& left, const std::string& right, int width,
                int height) {
  write_rgb_png(root / left, width, height, 1);
  write_rgb_png(root / right, width, height, 2);
}

void write_disparity_file(const fs::path& path, int width, int height, double png_scale) {
  data::write_disparity(path, make_disparity(width, height), {png_scale});
}

void write_kitti2015_frame(const fs::path& root, const std::string& split, int index,
                           bool ground_truth, int width, int height) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  const std::string prefix = split + "/";
  const std::string image = std::string(name) + "_10.png";
  write_pair(root, prefix + "image_2/" + image, prefix + "image_3/" + image, width, height);
  write_rgb_png(root / (prefix + "image_2/" + name + "_11.png"), width, height);
  if (ground_truth) {
    write_disparity_file(root / (prefix + "disp_occ_0/" + image), width, height);
    write_disparity_file(root / (prefix + "disp_noc_0/" + image), width, height);
    write_rgb_png(root / (prefix + "obj_map/" + image), width, height);
  }
  write_text(root / (prefix + "calib_cam_to_cam/" + name + ".txt"), kitti2015_calibration_text());
}

void write_eth3d_scene(const fs::path& root, const std::string& scene, int width, int height) {
  write_pair(root, scene + "/im0.png", scene + "/im1.png", width, height);
  const std::string camera = "[541.764 0 553.869; 0 541.764 232.396; 0 0 1]";
  write_text(root / scene / "calib.txt",
             "cam0=" + camera + "\ncam1=" + camera +
                 "\ndoffs=0\nbaseline=59.8896\nwidth=" + std::to_string(width) +
                 "\nheight=" + std::to_string(height) + "\nndisp=" + std::to_string(width) + "\n");
}

void write_eth3d_ground_truth(const fs::path& folder, const cv::Mat1f& disparity,
                              const cv::Mat1b& noc_mask) {
  data::write_pfm(folder / "disp0GT.pfm", disparity);
  data::write_image(folder / "mask0nocc.png", noc_mask);
}

CommandResult run_command(const std::string& command_line) {
  TemporaryFolder folder;
  const fs::path out = folder / "out";
  const fs::path err = folder / "err";
  const std::string shell = command_line + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(shell.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_bytes(out);
  result.err = read_bytes(err);
  return result;
}

FileSizeLimit::FileSizeLimit(std::uint64_t bytes) {
  rlimit before{};
  ::getrlimit(RLIMIT_FSIZE, &before);
  soft_ = before.rlim_cur;
  hard_ = before.rlim_max;
  ::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{static_cast<rlim_t>(bytes), before.rlim_max};
  ::setrlimit(RLIMIT_FSIZE, &limit);
}

FileSizeLimit::~FileSizeLimit() {
  const rlimit before{static_cast<rlim_t>(soft_), static_cast<rlim_t>(hard_)};
  ::setrlimit(RLIMIT_FSIZE, &before);
  ::signal(SIGXFSZ, SIG_DFL);
}

bool python_torch_available() {
  return run_command("/usr/bin/python3 -c 'import torch'").exit_code == 0;
}

namespace {

// Runs `script` (saved beside `output` for the run) with `arguments`; its error goes to stderr.
bool run_python_script(const std::filesystem::path& output, const std::string& script,
                       const std::string& arguments) {
  const std::filesystem::path script_path = output.string() + ".py";
  write_text(script_path, script);
  const CommandResult result =
      run_command("/usr/bin/python3 " + script_path.string() + " " + arguments);
  std::filesystem::remove(script_path);
  if (result.exit_code != 0) std::fprintf(stderr, "%s", result.err.c_str());
  return result.exit_code == 0;
}

}  // namespace

bool write_code_running_archive(const std::filesystem::path& path,
                                const std::filesystem::path& marker) {
  const std::string script = R"(
import sys
from typing import Tuple
import torch

class Module(torch.nn.Module):
    def __init__(self, marker: str):
        super().__init__()
        self.header = '{"format": "rose-checkpoint", "version": 1, "network": "rose"}'
        self.t0 = torch.zeros(3)
        self.marker = marker

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x

    @torch.jit.export
    def __getstate__(self) -> Tuple[str, torch.Tensor, bool, str]:
        return (self.header, self.t0, self.training, self.marker)

    @torch.jit.export
    def __setstate__(self, state: Tuple[str, torch.Tensor, bool, str]) -> None:
        self.header = state[0]
        self.t0 = state[1]
        self.training = state[2]
        self.marker = state[3]
        self.t0 = torch.from_file(self.marker, shared=True, size=16, dtype=torch.uint8).float()

torch.jit.save(torch.jit.script(Module(sys.argv[2])), sys.argv[1])
)";
  return run_python_script(path, script, path.string() + " " + marker.string());
}

data::StereoSample kitti2015_sample(const std::string& frame) {
  data::StereoSample sample;
  sample.dataset = "kitti2015";
  sample.split = "training";
  sample.frame = frame;
  sample.files.left = "training/image_2/" + frame + ".png";
  sample.files.right = "training/image_3/" + frame + ".png";
  sample.files.disparity = "training/disp_occ_0/" + frame + ".png";
  sample.width = 1242;
  sample.height = 375;
  sample.calibration = {721.5, 721.5, 609.5, 172.8, 0.54, 0.0};
  return sample;
}

std::string kitti2015_calibration_text() {
  return "calib_time: 09-Jan-2012 13:57:47\n"
         "corner_dist: 9.950000e-02\n"
         "S_02: 1.392000e+03 5.120000e+02\n"
         "P_rect_02: 7.215377e+02 0.000000e+00 6.095593e+02 4.485728e+01 0.000000e+00 "
         "7.215377e+02 1.728540e+02 2.163791e-01 0.000000e+00 0.000000e+00 1.000000e+00 "
         "2.745884e-03\n"
         "P_rect_03: 7.215377e+02 0.000000e+00 6.095593e+02 -3.395242e+02 0.000000e+00 "
         "7.215377e+02 1.728540e+02 2.199936e+00 0.000000e+00 0.000000e+00 1.000000e+00 "
         "2.729905e-03\n";
}

bool script_with_python(const std::filesystem::path& path, const std::string& forward) {
  std::string script = "import sys\nimport torch\n\nclass Module(torch.nn.Module):\n";
  std::istringstream lines(forward);
  for (std::string line; std::getline(lines, line);) script += "    " + line + "\n";
  script += "\ntorch.jit.save(torch.jit.script(Module()), sys.argv[1])\n";
  return run_python_script(path, script, path.string());
}

std::unique_ptr<catalog::Catalog> index_street_scene(const std::filesystem::path& folder,
                                                     int frames, int width, int height,
                                                     const std::string& catalog_name) {
  data::StreetSceneOptions scene;
  scene.width = width;
  scene.height = height;
  scene.frames = frames;
  data::write_street_scene_dataset(folder / "sample", scene);
  auto catalog = std::make_unique<catalog::Catalog>(folder / catalog_name);
  catalog::index_dataset(*catalog, *data::make_dataset_adapter("kitti2015"), folder / "sample");
  return catalog;
}

}  // namespace rose::testing

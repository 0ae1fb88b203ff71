// How fast `rose-synth index` catalogues a large dataset, measured side by side with the floor
// that any indexer pays: walking the tree and stat'ing every file.
//
//   index_throughput [--samples N] [--tree DIR] [--jobs J]
//
// Builds (once, reused on later runs) a KITTI 2015 tree of N samples with tiny images, then times
//   floor    : recursive directory walk + stat of every file
//   index    : a fresh catalog (scan, fingerprint, header reads, calibration parse, inserts)
//   re-index : the same catalog again (nothing changed: fingerprints only)
// and prints samples per second and each one's ratio to the floor.

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "bench_support.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"

namespace fs = std::filesystem;

namespace {

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_raw(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void build_tree(const fs::path& tree, int samples) {
  const fs::path marker = tree / ("complete-" + std::to_string(samples));
  if (fs::exists(marker)) return;
  std::cout << "building a " << samples << "-sample KITTI 2015 tree in " << tree << " ..."
            << std::endl;
  fs::remove_all(tree);
  const fs::path training = tree / "training";
  for (const char* folder : {"image_2", "image_3", "disp_occ_0", "calib_cam_to_cam"})
    fs::create_directories(training / folder);
  rose::data::write_image(tree / "image.png", cv::Mat(6, 8, CV_8UC3, cv::Scalar(90, 120, 30)));
  rose::data::write_disparity(tree / "disparity.png", cv::Mat1f(6, 8, 12.5f));
  const std::string image = file_bytes(tree / "image.png");
  const std::string disparity = file_bytes(tree / "disparity.png");
  const std::string calibration =
      "P_rect_02: 7.215377e+02 0 6.095593e+02 4.485728e+01 0 7.215377e+02 1.728540e+02 0 0 0 1 0\n"
      "P_rect_03: 7.215377e+02 0 6.095593e+02 -3.395242e+02 0 7.215377e+02 1.728540e+02 0 0 0 1 "
      "0\n";
  for (int i = 0; i < samples; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", i);
    const std::string png = std::string(name) + "_10.png";
    write_raw(training / "image_2" / png, image);
    write_raw(training / "image_3" / png, image);
    write_raw(training / "disp_occ_0" / png, disparity);
    write_raw(training / "calib_cam_to_cam" / (std::string(name) + ".txt"), calibration);
  }
  write_raw(marker, "");
}

std::size_t walk_and_stat(const fs::path& root) {
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    struct stat info {};
    if (::stat(entry.path().c_str(), &info) == 0 && S_ISREG(info.st_mode)) ++files;
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  const rose::bench::Flags flags(argc, argv);
  const int samples = flags.integer("--samples", 100000), jobs = flags.integer("--jobs", 0);
  const fs::path tree = flags.path("--tree", fs::temp_directory_path() / "rose-bench-index-tree");
  build_tree(tree, samples);
  const fs::path catalog_path = tree.parent_path() / (tree.filename().string() + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(catalog_path.string() + suffix);

  auto start = std::chrono::steady_clock::now();
  const std::size_t files = walk_and_stat(tree / "training");
  const double floor = rose::bench::seconds_since(start);

  const auto adapter = rose::data::make_dataset_adapter("kitti2015");
  rose::catalog::Catalog catalog(catalog_path);
  rose::catalog::IndexOptions options;
  options.jobs = jobs;
  start = std::chrono::steady_clock::now();
  const auto first = rose::catalog::index_dataset(catalog, *adapter, tree, options);
  const double index = rose::bench::seconds_since(start);
  start = std::chrono::steady_clock::now();
  const auto second = rose::catalog::index_dataset(catalog, *adapter, tree, options);
  const double reindex = rose::bench::seconds_since(start);

  if (first.added != static_cast<std::size_t>(samples) ||
      second.unchanged != static_cast<std::size_t>(samples)) {
    std::cerr << "unexpected counts: added " << first.added << ", unchanged " << second.unchanged
              << '\n';
    return 1;
  }
  std::printf("samples: %d (%zu files)\n", samples, files);
  std::printf("%-10s %9s %14s %14s\n", "step", "seconds", "samples/s", "x floor");
  auto row = [&](const char* step, double seconds) {
    std::printf("%-10s %9.2f %14.0f %14.2f\n", step, seconds, samples / seconds, seconds / floor);
  };
  row("floor", floor);
  row("index", index);
  row("re-index", reindex);
  return 0;
}

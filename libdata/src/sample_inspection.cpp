#include "rose/data/sample_inspection.h"

#include <sys/stat.h>

#include <fstream>
#include <string>

#define XXH_STATIC_LINKING_ONLY  // for a stack-allocated XXH3_state_t
#include <xxhash.h>

#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

std::string describe_role(const std::string& role) {
  if (role == "left") return "left image";
  if (role == "right") return "right image";
  if (role == "disparity") return "disparity map";
  if (role == "disparity_noc") return "non-occluded disparity map";
  if (role == "disparity_right") return "right disparity map";
  if (role == "noc_mask") return "non-occlusion mask";
  if (role == "object_map") return "object map";
  if (role == "depth") return "depth map";
  if (role == "calibration") return "calibration file";
  return role;
}

bool is_disparity_role(const std::string& role) {
  return role == "disparity" || role == "disparity_noc" || role == "disparity_right";
}

}  // namespace

std::uint64_t frame_identity(const fs::path& root, const StereoSample& sample) {
  const fs::path path = root / sample.files.left;
  cv::Mat pixels;
  try {
    pixels = as_rgb8(read_image(path));
  } catch (const core::FileError& error) {
    throw core::FileError(path, error.problem() + " (the left image of a frame)");
  }
  if (!pixels.isContinuous()) pixels = pixels.clone();
  XXH3_state_t state;
  XXH3_64bits_reset(&state);
  static constexpr char kScheme[] = "rose frame pixels v1";
  XXH3_64bits_update(&state, kScheme, sizeof kScheme);
  const std::int64_t size[2] = {pixels.cols, pixels.rows};
  XXH3_64bits_update(&state, size, sizeof size);
  XXH3_64bits_update(&state, pixels.data, pixels.total() * pixels.elemSize());
  return XXH3_64bits_digest(&state);
}

std::uint64_t file_head_identity(const fs::path& root, const StereoSample& sample) {
  const fs::path path = root / sample.files.left;
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!in || ec) throw core::FileError(path, "cannot be read (the left image of a frame)");
  std::string head(16 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  XXH3_state_t state;
  XXH3_64bits_reset(&state);
  XXH3_64bits_update(&state, sample.dataset.data(), sample.dataset.size() + 1);
  const unsigned long long bytes = size;
  XXH3_64bits_update(&state, &bytes, sizeof bytes);
  XXH3_64bits_update(&state, head.data(), head.size());
  return XXH3_64bits_digest(&state);
}

std::uint64_t sample_files_fingerprint(const fs::path& root, const SampleFiles& files) {
  XXH3_state_t state;
  XXH3_64bits_reset(&state);
  for (const SampleFileRef& ref : list_files(files)) {
    const fs::path path = root / ref.path;
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
      throw core::FileError(path, "missing " + describe_role(ref.role) + " (file does not exist)");
    const long long size = info.st_size;
    const long long mtime_ns =
        static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec;
    XXH3_64bits_update(&state, ref.role.data(), ref.role.size() + 1);
    XXH3_64bits_update(&state, ref.path.data(), ref.path.size() + 1);
    XXH3_64bits_update(&state, &size, sizeof size);
    XXH3_64bits_update(&state, &mtime_ns, sizeof mtime_ns);
  }
  return XXH3_64bits_digest(&state);
}

void inspect_sample(const fs::path& root, StereoSample& sample) {
  const ImageInfo left = read_image_info(root / sample.files.left);
  sample.width = left.width;
  sample.height = left.height;
  for (const SampleFileRef& ref : list_files(sample.files)) {
    if (ref.role == "left" || ref.role == "calibration") continue;
    const fs::path path = root / ref.path;
    cv::Size size;
    if (is_disparity_role(ref.role)) {
      size = read_disparity_size(path);
    } else {
      const ImageInfo info = read_image_info(path);
      size = {info.width, info.height};
    }
    if (size.width != left.width || size.height != left.height)
      throw core::FileError(path, describe_role(ref.role) + " is " + std::to_string(size.width) +
                                      "x" + std::to_string(size.height) + " but the left image " +
                                      sample.files.left + " is " + std::to_string(left.width) +
                                      "x" + std::to_string(left.height));
  }
}

}  // namespace rose::data

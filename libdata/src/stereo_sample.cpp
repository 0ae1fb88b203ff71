#include "rose/data/stereo_sample.h"

#include <cstdio>
#include <stdexcept>

#include "rose/core/hashing.h"

namespace rose::data {

std::uint64_t sample_identity(const StereoSample& sample) {
  return core::hash_bytes(sample.dataset + '\0' + sample.files.left);
}

std::string identity_hex(std::uint64_t identity) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(identity));
  return hex;
}

std::uint64_t parse_identity_hex(const std::string& text) {
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw std::invalid_argument("'" + text + "' is not a sample identity (16 hex digits)");
  return std::stoull(text, nullptr, 16);
}

std::vector<SampleFileRef> list_files(const SampleFiles& files) {
  std::vector<SampleFileRef> refs{{"left", files.left}, {"right", files.right}};
  auto add = [&refs](const char* role, const std::optional<std::string>& path) {
    if (path) refs.push_back({role, *path});
  };
  add("disparity", files.disparity);
  add("disparity_noc", files.disparity_noc);
  add("disparity_right", files.disparity_right);
  add("noc_mask", files.noc_mask);
  add("object_map", files.object_map);
  add("depth", files.depth);
  add("calibration", files.calibration);
  return refs;
}

bool has_ground_truth(const SampleFiles& files) { return files.disparity || files.depth; }

}  // namespace rose::data

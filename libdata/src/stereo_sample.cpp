#include "rose/data/stereo_sample.h"

#include "rose/data/hashing.h"

namespace rose::data {

std::uint64_t sample_identity(const StereoSample& sample) {
  return hash_bytes(sample.dataset + '\0' + sample.files.left);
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

}  // namespace rose::data

#pragma once

// What a trained network has seen: the identities (frame_identity, sample_inspection.h: by what
// the left image shows) of every frame its training drew from, as a clear pair or as a rendition,
// with those of the weights it started from and of its teacher, and the runs that drew them. A
// checkpoint carries it, so that a benchmark on any catalog can tell the network's own training
// frames (eval/benchmark_run.h refuses to score them unless asked to).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "rose/data/stereo_sample.h"

namespace rose::data {

struct TrainingExposure {
  std::set<std::uint64_t> frames;  // frame_identity()
  // file_head_identity() of the same frames ("samples"): byte-identical copies match by it
  // whatever their decoder (two JPEG decoders may give other pixels), and it is all that older
  // toolkits recorded.
  std::set<std::uint64_t> file_heads;
  std::vector<std::string> runs;  // each run that drew some of them: "NAME (STEP, N samples)"

  bool empty() const { return frames.empty() && file_heads.empty(); }
  // Adds another's frames and runs (a run it already names is not repeated).
  void add(const TrainingExposure& other);
};

// Whether `exposure` holds the frame of this sample: by `identity` (its frame_identity, from the
// catalog or computed), or by its file_head_identity (read from the file only when the pixels did
// not match). Throws FileError naming the left image when that is needed and
// cannot be read.
bool saw_frame(const TrainingExposure& exposure, std::uint64_t identity,
               const std::filesystem::path& root, const StereoSample& sample);

// {"runs": [...], "frames": ["<16 hex digits>", ...], "samples": [file-head identities]} (an
// older record has no "frames"); null reads as empty (weights from before exposures were
// recorded, or files of other code, whose training is not known).
nlohmann::json to_json(const TrainingExposure& exposure);
TrainingExposure training_exposure_from_json(const nlohmann::json& json);

}  // namespace rose::data

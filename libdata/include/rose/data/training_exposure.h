#pragma once

// What a trained network has seen: the identities (frame_identity, sample_inspection.h) of every
// frame its training drew from, as a clear pair or as a rendition, with that of the weights it started from and of
// its teacher, and the runs that drew them. A checkpoint carries it, so that a benchmark on any
// catalog can tell the network's own training frames (eval/benchmark_run.h refuses to score them
// unless asked to).

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rose::data {

struct TrainingExposure {
  std::set<std::uint64_t> samples;  // frame_identity()
  std::vector<std::string> runs;    // each run that drew some of them: "NAME (STEP, N samples)"

  bool empty() const { return samples.empty(); }
  bool saw(std::uint64_t identity) const { return samples.count(identity) > 0; }
  // Adds another's samples and runs (a run it already names is not repeated).
  void add(const TrainingExposure& other);
};

// {"runs": [...], "samples": ["<16 hex digits>", ...]}; null reads as empty (weights from before
// exposures were recorded, or files of other code, whose training is not known).
nlohmann::json to_json(const TrainingExposure& exposure);
TrainingExposure training_exposure_from_json(const nlohmann::json& json);

}  // namespace rose::data

#pragma once

// Where a training run stands: what Trainer::run() returns, what OUT/status.json and every
// checkpoint record, what `rose-train status` shows. JSON only at the file.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rose::train {

struct SplitScore {
  int pairs = 0;
  std::optional<double> epe, bad_3;  // none: no pair had ground truth to score
};

// The last validation: rose-bench scoring of the recipe's validation splits.
struct ValidationRecord {
  int step = 0;
  std::map<std::string, SplitScore> splits;  // by split label
  std::vector<std::string> modules_run;      // the network's modules that ran (AFEM or not)
};

struct TrainingStatus {
  std::string name;       // the recipe's
  std::string step_kind;  // pretrain, photometric, self, distill
  std::string state;      // running, stopped, finished
  std::string reason;     // why a stopped run stopped (when it was stopped by an error)
  int step = 0, steps = 0;
  double loss = 0.0, lr = 0.0, samples_per_s = 0.0, eta_s = 0.0;
  std::optional<ValidationRecord> validation;
  std::size_t skipped_examples = 0;  // samples that could not be read, recorded in the catalog
  // Per module, where its weights came from (module_provenance.h): a document of its own.
  nlohmann::json modules = nlohmann::json::object();
  std::size_t ground_truth_depth_renditions = 0;  // inputs made with the ground truth as depth
  std::string last_checkpoint;            // OUT/last.ckpt once there is one
};

nlohmann::json to_json(const TrainingStatus& status);
nlohmann::json to_json(const ValidationRecord& validation);

// Throws FileError naming `source` for a document that is not a status (or a validation record)
// of the types above; keys it lacks keep their defaults.
TrainingStatus training_status_from_json(const nlohmann::json& document,
                                         const std::filesystem::path& source);
ValidationRecord validation_record_from_json(const nlohmann::json& document,
                                             const std::filesystem::path& source);

// OUT/status.json. Throws FileError naming the folder (no run there) or the file (damaged).
TrainingStatus read_training_status(const std::filesystem::path& out_dir);

}  // namespace rose::train

#pragma once

// Where a training run stands: what Trainer::run() returns, what OUT/status.json and every
// checkpoint record, what `rose-train status` shows. JSON only at the file.

#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/model/module_provenance.h"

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
  std::string state;      // running, stopped, finished; read_training_status: also interrupted
  std::string reason;     // why a stopped run stopped (when it was stopped by an error)
  int step = 0, steps = 0;
  double loss = 0.0, lr = 0.0, samples_per_s = 0.0, eta_s = 0.0;
  std::optional<ValidationRecord> validation;
  std::size_t skipped_examples = 0;  // samples that could not be read, recorded in the catalog
  model::ModuleProvenance modules;   // where each module's weights came from
  std::size_t ground_truth_depth_renditions = 0;  // inputs made with the ground truth as depth
  std::string last_checkpoint;                    // OUT/last.ckpt once there is one
};

nlohmann::json to_json(const TrainingStatus& status);
nlohmann::json to_json(const ValidationRecord& validation);

// Throws FileError naming `source` for a document that is not a status (or a validation record)
// of the types above: a status lacking a key every status has (name, step_kind, state, step,
// steps) or of another state is refused; the other keys keep their defaults when absent.
TrainingStatus training_status_from_json(const nlohmann::json& document,
                                         const std::filesystem::path& source);
ValidationRecord validation_record_from_json(const nlohmann::json& document,
                                             const std::filesystem::path& source);

// OUT/status.json. Throws FileError naming the folder (no run there) or the file (damaged). A
// status that says running while no process holds the run's lock is the status of a run that was
// killed or crashed: it reads as interrupted, with the reason.
TrainingStatus read_training_status(const std::filesystem::path& out_dir);

// What `rose-train status` is asked, as an option table (rose/core/option_table.h).
struct TrainingStatusRequest {
  std::string out;
  bool json = false;  // the status as status.json holds it, instead of lines for people
};
const core::OptionTable<TrainingStatusRequest>& training_status_request_options();

// OUT/.lock, which a run holds (flock) while it trains into OUT. The kernel drops the lock when
// the process ends, however it ends (kill -9 included), so whether anyone holds it tells a live
// run from a dead one without the pid reuse a recorded process id is open to.
std::filesystem::path run_lock_path(const std::filesystem::path& out_dir);
bool run_lock_held(const std::filesystem::path& out_dir);

// The run folder `file` belongs to (OUT for OUT/last.ckpt and OUT/checkpoints/step-N.ckpt: a
// folder with a status.json or a run's lock), empty when none: what a tool that writes a
// checkpoint where the user says never replaces.
std::filesystem::path run_folder_of(const std::filesystem::path& file);

}  // namespace rose::train

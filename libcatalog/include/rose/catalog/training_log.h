#pragma once

// The catalog's record of training runs (schema 6): a run per output folder, the loss of each
// logged step, the validation scores per weather split, and (schema 10) the identities of the
// samples it drew from, (schema 12) the weights hash of each checkpoint it wrote. A resumed run
// keeps its row; steps logged again after a resume replace the rows they had.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"

namespace rose::catalog {

struct LoggedStep {
  int step = 0;  // updates done
  double loss = 0, lr = 0, samples_per_s = 0;
  bool skipped = false;
  std::map<std::string, double> terms;
};

struct ValidationScore {
  std::string label;  // rose-bench split label: clear, syn-fog, ...
  std::size_t pairs = 0;
  std::optional<double> epe, bad_3;
};

// A checkpoint written at `step`, with the hash of its weights (model::weights_hash).
struct LoggedCheckpoint {
  int step = 0;
  std::string weights_hash;
};

// A checkpoint a training run wrote, found by the hash of its weights.
struct TrainingCheckpoint {
  std::int64_t training_run = 0;
  int step = 0;
};

struct TrainingRunRecord {
  std::int64_t id = 0;
  std::string out_dir, name, step_kind;
  nlohmann::json recipe;
};

class TrainingLog {
 public:
  explicit TrainingLog(Catalog& catalog);

  // The run of `out_dir` (absolute), created on first use; a resumed run gets its old id.
  std::int64_t open_run(const std::filesystem::path& out_dir, const std::string& name,
                        const std::string& step_kind, const nlohmann::json& recipe,
                        std::int64_t run_id);
  // Steps and the checkpoints written since the last call, in one transaction.
  void record_steps(std::int64_t training_run, const std::vector<LoggedStep>& steps,
                    const std::vector<LoggedCheckpoint>& checkpoints = {});
  void record_validation(std::int64_t training_run, int step,
                         const std::vector<ValidationScore>& scores);

  // Replaces the run's samples with these (a resumed run draws from the same selection).
  void record_samples(std::int64_t training_run, const std::set<std::uint64_t>& identities);

  std::vector<TrainingRunRecord> runs() const;
  std::set<std::uint64_t> samples(std::int64_t training_run) const;
  std::vector<LoggedStep> steps(std::int64_t training_run) const;
  // step -> scores of that validation.
  std::map<int, std::vector<ValidationScore>> validations(std::int64_t training_run) const;
  // The checkpoint with these weights (the newest step when several runs wrote the same).
  std::optional<TrainingCheckpoint> checkpoint_with(const std::string& weights_hash) const;

 private:
  Catalog& catalog_;
};

}  // namespace rose::catalog

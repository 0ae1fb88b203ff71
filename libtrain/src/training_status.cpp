#include "rose/train/training_status.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <type_traits>

#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "rose/model/training_record.h"

namespace rose::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json number_or_null(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

// Reads keys of one document, each of the type its reader takes; a key of another type is a
// FileError naming the source and the key.
class StatusFields {
 public:
  StatusFields(const json& document, const fs::path& source, std::string what)
      : document_(document), source_(source), what_(std::move(what)) {
    if (!document_.is_object()) fail("", "not " + what_ + " (not an object)");
  }

  void text(const char* key, std::string& value) const {
    if (!present(key)) return;
    if (!document_[key].is_string()) fail(key, "is not a string");
    value = document_[key].get<std::string>();
  }
  template <typename Integer>
  void whole(const char* key, Integer& value) const {
    if (!present(key)) return;
    if (!document_[key].is_number_integer() || (std::is_unsigned_v<Integer> && document_[key] < 0))
      fail(key, "is not a whole number");
    value = document_[key].get<Integer>();
  }
  void number(const char* key, double& value) const {
    if (!present(key)) return;
    if (!document_[key].is_number()) fail(key, "is not a number");
    value = document_[key].get<double>();
  }
  void optional_number(const char* key, std::optional<double>& value) const {
    if (!present(key)) return;
    if (!document_[key].is_number()) fail(key, "is not a number");
    value = document_[key].get<double>();
  }
  // An object, or nothing (null or absent).
  const json* object(const char* key) const {
    if (!present(key)) return nullptr;
    if (!document_[key].is_object()) fail(key, "is not an object");
    return &document_[key];
  }
  void names(const char* key, std::vector<std::string>& value) const {
    if (!present(key)) return;
    if (!document_[key].is_array()) fail(key, "is not a list");
    for (const json& item : document_[key]) {
      if (!item.is_string()) fail(key, "is not a list of names");
      value.push_back(item.get<std::string>());
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw core::FileError(source_, key.empty() ? problem : "its " + key + " " + problem);
  }

 private:
  bool present(const char* key) const {
    return document_.contains(key) && !document_[key].is_null();
  }

  const json& document_;
  const fs::path& source_;
  std::string what_;
};

}  // namespace

json to_json(const ValidationRecord& validation) {
  json splits = json::object();
  for (const auto& [label, score] : validation.splits)
    splits[label] = {{"pairs", score.pairs},
                     {"epe", number_or_null(score.epe)},
                     {"bad_3", number_or_null(score.bad_3)}};
  return {{"step", validation.step}, {"splits", splits}, {"modules_run", validation.modules_run}};
}

json to_json(const TrainingStatus& status) {
  json document = {{"name", status.name},
                   {"step_kind", status.step_kind},
                   {"state", status.state},
                   {"step", status.step},
                   {"steps", status.steps},
                   {"loss", status.loss},
                   {"lr", status.lr},
                   {"samples_per_s", status.samples_per_s},
                   {"eta_s", status.eta_s},
                   {"validation", status.validation ? to_json(*status.validation) : json::object()},
                   {"skipped_examples", status.skipped_examples},
                   {"modules", model::to_json(status.modules)},
                   {"ground_truth_depth_renditions", status.ground_truth_depth_renditions},
                   {"last_checkpoint", status.last_checkpoint}};
  if (!status.reason.empty()) document["reason"] = status.reason;
  return document;
}

ValidationRecord validation_record_from_json(const json& document, const fs::path& source) {
  const StatusFields fields(document, source, "a validation record");
  ValidationRecord validation;
  fields.whole("step", validation.step);
  fields.names("modules_run", validation.modules_run);
  if (const json* splits = fields.object("splits"))
    for (const auto& [label, entry] : splits->items()) {
      const StatusFields score(entry, source, "a split's score");
      SplitScore& split = validation.splits[label];
      score.whole("pairs", split.pairs);
      score.optional_number("epe", split.epe);
      score.optional_number("bad_3", split.bad_3);
    }
  return validation;
}

TrainingStatus training_status_from_json(const json& document, const fs::path& source) {
  const StatusFields fields(document, source, "a training status");
  TrainingStatus status;
  fields.text("name", status.name);
  fields.text("step_kind", status.step_kind);
  fields.text("state", status.state);
  if (!status.state.empty() && status.state != "running" && status.state != "stopped" &&
      status.state != "finished")
    fields.fail("state", "'" + status.state + "' is not running, stopped or finished");
  fields.text("reason", status.reason);
  fields.whole("step", status.step);
  fields.whole("steps", status.steps);
  fields.number("loss", status.loss);
  fields.number("lr", status.lr);
  fields.number("samples_per_s", status.samples_per_s);
  fields.number("eta_s", status.eta_s);
  // An empty object: no validation has run.
  if (const json* validation = fields.object("validation"); validation && !validation->empty())
    status.validation = validation_record_from_json(*validation, source);
  fields.whole("skipped_examples", status.skipped_examples);
  if (const json* modules = fields.object("modules")) {
    try {
      status.modules = model::module_provenance_from_json(*modules);
    } catch (const std::invalid_argument& error) {
      fields.fail("modules", error.what());
    }
  }
  fields.whole("ground_truth_depth_renditions", status.ground_truth_depth_renditions);
  fields.text("last_checkpoint", status.last_checkpoint);
  // Every status the trainer writes has these: a document without one is no status (an empty
  // object would read as a blank one).
  for (const char* key : {"name", "step_kind", "state", "step", "steps"})
    if (!document.contains(key))
      fields.fail("", std::string("not a training status: it has no '") + key + "'");
  return status;
}

TrainingStatus read_training_status(const fs::path& out_dir) {
  const fs::path path = out_dir / "status.json";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw core::FileError(out_dir, "no training run here (no status.json)");
  std::ifstream stream(path);
  TrainingStatus status = training_status_from_json(core::parse_json(stream, path), path);
  if (status.state == "running" && !run_lock_held(out_dir)) {
    status.state = "interrupted";
    status.reason =
        "the process ended without finishing the run (killed or crashed); rerun "
        "the command to resume from the last checkpoint";
  }
  return status;
}

fs::path run_lock_path(const fs::path& out_dir) { return out_dir / ".lock"; }

fs::path run_folder_of(const fs::path& file) {
  std::error_code ec;
  const fs::path folder = fs::absolute(file, ec).parent_path();
  for (const fs::path& candidate : {folder, folder.parent_path()}) {
    if (candidate != folder && folder.filename() != "checkpoints") break;
    if (fs::exists(candidate / "status.json", ec) || fs::exists(run_lock_path(candidate), ec))
      return candidate;
  }
  return {};
}

bool run_lock_held(const fs::path& out_dir) {
  const int fd = ::open(run_lock_path(out_dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // no lock file: no run has trained here since locks were taken
  // A shared lock is granted unless a run holds its exclusive one; taken, it is let go at once.
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

const core::OptionTable<TrainingStatusRequest>& training_status_request_options() {
  using Request = TrainingStatusRequest;
  static const core::OptionTable<Request> table(
      "rose-train status",
      {
          core::text_option("out", &Request::out, "The run's output folder")
              .required_option()
              .value_shown_as("DIR"),
          core::json_output_option(&Request::json,
                                   "One JSON object: the status as OUT/status.json holds it "
                                   "(docs/training.md lists its keys)"),
      });
  return table;
}

}  // namespace rose::train

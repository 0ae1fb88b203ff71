#include "rose/model/training_record.h"

#include <stdexcept>

#include "rose/model/checkpoint.h"

namespace rose::model {

using nlohmann::json;

namespace {

constexpr const char* kVersion = "version";
constexpr const char* kStep = "step";
constexpr const char* kModules = "modules";
constexpr const char* kSeen = "seen";

std::string text_of(const json& entry, const char* key, const std::string& module) {
  if (!entry.contains(key)) return {};
  if (!entry[key].is_string())
    throw std::invalid_argument("'" + module + "': '" + key + "' must be text");
  return entry[key].get<std::string>();
}

// What a checkpoint written before provenance was recorded implies.
std::optional<ModuleProvenance> implied_provenance(const json& training, const json& config) {
  const json recipe = training.value("recipe", json::object());
  const bool pretrain = recipe.is_object() && recipe.value("step", json()) == "pretrain";
  const bool paper = config.is_object() && config.value("variant", json("paper")) == "paper";
  if (pretrain && paper) return ModuleProvenance{{"enhance_block", ModuleSource{}}};
  return std::nullopt;
}

}  // namespace

json to_json(const ModuleProvenance& provenance) {
  json document = json::object();
  for (const auto& [module, source] : provenance) {
    json entry = {{"source", module_source_kind_name(source.kind)}};
    if (!source.step.empty()) entry["step"] = source.step;
    if (!source.run.empty()) entry["run"] = source.run;
    if (!source.file.empty()) entry["file"] = source.file;
    if (!source.sha256.empty()) entry["sha256"] = source.sha256;
    document[module] = std::move(entry);
  }
  return document;
}

ModuleProvenance module_provenance_from_json(const json& document) {
  if (!document.is_object()) throw std::invalid_argument("must be a map of modules");
  ModuleProvenance provenance;
  for (const auto& [module, entry] : document.items()) {
    if (!entry.is_object() || !entry.value("source", json()).is_string())
      throw std::invalid_argument("'" + module + "' must be a map with a 'source'");
    ModuleSource& source = provenance[module];
    try {
      source.kind = module_source_kind_from_name(entry["source"].get<std::string>());
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("'" + module + "': " + error.what());
    }
    source.step = text_of(entry, "step", module);
    source.run = text_of(entry, "run", module);
    source.file = text_of(entry, "file", module);
    source.sha256 = text_of(entry, "sha256", module);
  }
  return provenance;
}

TrainingRecord training_record_version_and_step(const json& training) {
  if (!training.is_object()) throw std::invalid_argument("the training record must be a map");
  TrainingRecord record;
  record.version = 0;
  if (training.contains(kVersion)) {
    const json& version = training[kVersion];
    if (!version.is_number_integer() || version.get<std::int64_t>() < 0)
      throw std::invalid_argument("'version' must be a whole number, 0 or more");
    if (version.get<std::int64_t>() > kTrainingRecordVersion)
      throw NewerVersionError("it is of version " + version.dump() + ", newer than the " +
                              std::to_string(kTrainingRecordVersion) +
                              " this toolkit reads; update the toolkit");
    record.version = version.get<int>();
  }
  if (training.contains(kStep)) {
    const json& step = training[kStep];
    if (!step.is_number_integer() || step.get<std::int64_t>() < 0)
      throw std::invalid_argument("'step' must be a whole number, 0 or more");
    record.step = step.get<std::int64_t>();
  }
  return record;
}

TrainingRecord training_record_from_json(const json& training, const json& config) {
  TrainingRecord record = training_record_version_and_step(training);
  try {
    record.modules = training.contains(kModules) ? module_provenance_from_json(training[kModules])
                                                 : implied_provenance(training, config);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("modules: ") + error.what());
  }
  if (training.contains(kSeen)) {
    try {
      record.seen = data::training_exposure_from_json(training[kSeen]);
    } catch (const std::exception& error) {
      throw std::invalid_argument(std::string("'seen' (the frames it trained on): ") +
                                  error.what());
    }
  }
  return record;
}

TrainingRecord modules_and_frames_from_json(const json& holder) {
  if (!holder.is_object()) throw std::invalid_argument("the record must be a map");
  json part = json::object();
  for (const char* key : {kModules, kSeen})
    if (holder.contains(key)) part[key] = holder[key];
  TrainingRecord record = training_record_from_json(part, json::object());
  record.version = kTrainingRecordVersion;
  return record;
}

void write_modules_and_frames(const TrainingRecord& record, json& holder) {
  if (record.modules) holder[kModules] = to_json(*record.modules);
  if (record.seen) holder[kSeen] = data::to_json(*record.seen);
}

TrainingRecord training_record_of(const Checkpoint& checkpoint) {
  return training_record_from_json(checkpoint.training, checkpoint.config);
}

void write_training_record(const TrainingRecord& record, json& training) {
  training[kVersion] = kTrainingRecordVersion;
  training[kStep] = record.step;
  write_modules_and_frames(record, training);
}

}  // namespace rose::model

#include "rose/model/module_provenance.h"

#include <filesystem>

namespace rose::model {

using nlohmann::json;

json initial_provenance(torch::nn::Module& network) {
  json provenance = json::object();
  for (const auto& child : network.named_children())
    provenance[child.key()] = {{"source", "initial"}};
  return provenance;
}

json loaded_provenance(torch::nn::Module& network, const json& recorded, const std::string& file) {
  json provenance = json::object();
  for (const auto& child : network.named_children()) {
    const std::string& name = child.key();
    if (recorded.is_object() && recorded.contains(name) && recorded[name].is_object())
      provenance[name] = recorded[name];
    else
      provenance[name] = {{"source", "loaded"}, {"file", file}};
  }
  return provenance;
}

void mark_trained(json& provenance, const std::string& module, const std::string& step,
                  const std::string& run) {
  provenance[module] = {{"source", "trained"}, {"step", step}, {"run", run}};
}

std::optional<json> recorded_provenance(const json& training, const json& config) {
  if (!training.is_object()) return std::nullopt;
  if (training.contains("modules") && training["modules"].is_object()) return training["modules"];
  const json recipe = training.value("recipe", json::object());
  const bool pretrain = recipe.is_object() && recipe.value("step", "") == "pretrain";
  const bool paper = config.is_object() && config.value("variant", "paper") == "paper";
  if (pretrain && paper) return json{{"enhance_block", {{"source", "initial"}}}};
  return std::nullopt;
}

bool has_initial_weights(const json& provenance, const std::string& module) {
  if (!provenance.is_object() || !provenance.contains(module)) return false;
  const json& entry = provenance[module];
  return entry.is_object() && entry.value("source", "") == "initial";
}

std::vector<std::string> modules_run(torch::nn::Module& network, bool enhance) {
  std::vector<std::string> names;
  for (const auto& child : network.named_children())
    if (enhance || child.key() != "enhance_block") names.push_back(child.key());
  return names;
}

std::string describe_provenance(const json& provenance) {
  std::string text;
  if (!provenance.is_object()) return text;
  for (const auto& [name, entry] : provenance.items()) {
    if (!entry.is_object()) continue;
    const std::string source = entry.value("source", "?");
    text += (text.empty() ? "" : ", ") + name + " " + source;
    if (source == "trained")
      text += " (" + entry.value("step", std::string("?")) + ", " +
              entry.value("run", std::string("?")) + ")";
    if (source == "loaded" && entry.contains("file")) {
      text += " (" + std::filesystem::path(entry.value("file", std::string())).filename().string();
      if (entry.contains("sha256")) text += ", sha256 " + entry.value("sha256", std::string());
      text += ")";
    }
  }
  return text;
}

}  // namespace rose::model

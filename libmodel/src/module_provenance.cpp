#include "rose/model/module_provenance.h"

#include <torch/torch.h>

#include <filesystem>
#include <stdexcept>

namespace rose::model {

namespace {

constexpr std::pair<ModuleSource::Kind, const char*> kKindNames[] = {
    {ModuleSource::Kind::kInitial, "initial"},
    {ModuleSource::Kind::kTrained, "trained"},
    {ModuleSource::Kind::kLoaded, "loaded"}};

}  // namespace

bool ModuleSource::operator==(const ModuleSource& other) const {
  return kind == other.kind && step == other.step && run == other.run && file == other.file &&
         sha256 == other.sha256;
}

const char* module_source_kind_name(ModuleSource::Kind kind) {
  for (const auto& [known, name] : kKindNames)
    if (known == kind) return name;
  return "?";
}

ModuleSource::Kind module_source_kind_from_name(const std::string& name) {
  for (const auto& [kind, known] : kKindNames)
    if (name == known) return kind;
  throw std::invalid_argument("'" + name + "' is no source of weights (initial, trained, loaded)");
}

ModuleSource loaded_source(const std::string& file, const std::string& sha256) {
  ModuleSource source;
  source.kind = ModuleSource::Kind::kLoaded;
  source.file = file;
  source.sha256 = sha256;
  return source;
}

ModuleProvenance initial_provenance(torch::nn::Module& network) {
  ModuleProvenance provenance;
  for (const auto& child : network.named_children()) provenance[child.key()] = ModuleSource{};
  return provenance;
}

ModuleProvenance loaded_provenance(torch::nn::Module& network, const ModuleProvenance* recorded,
                                   const std::string& file) {
  ModuleProvenance provenance;
  for (const auto& child : network.named_children()) {
    const std::string& name = child.key();
    provenance[name] = recorded && recorded->count(name) ? recorded->at(name) : loaded_source(file);
  }
  return provenance;
}

void mark_trained(ModuleProvenance& provenance, const std::string& module, const std::string& step,
                  const std::string& run) {
  ModuleSource trained;
  trained.kind = ModuleSource::Kind::kTrained;
  trained.step = step;
  trained.run = run;
  provenance[module] = trained;
}

bool has_initial_weights(const ModuleProvenance& provenance, const std::string& module) {
  const auto found = provenance.find(module);
  return found != provenance.end() && found->second.kind == ModuleSource::Kind::kInitial;
}

std::vector<std::string> modules_run(torch::nn::Module& network, bool enhance) {
  std::vector<std::string> names;
  for (const auto& child : network.named_children())
    if (enhance || child.key() != "enhance_block") names.push_back(child.key());
  return names;
}

std::string describe_provenance(const ModuleProvenance& provenance) {
  std::string text;
  for (const auto& [name, source] : provenance) {
    text += (text.empty() ? "" : ", ") + name + " " + module_source_kind_name(source.kind);
    if (source.kind == ModuleSource::Kind::kTrained)
      text += " (" + source.step + ", " + source.run + ")";
    if (source.kind == ModuleSource::Kind::kLoaded && !source.file.empty()) {
      text += " (" + std::filesystem::path(source.file).filename().string();
      if (!source.sha256.empty()) text += ", sha256 " + source.sha256;
      text += ")";
    }
  }
  return text;
}

}  // namespace rose::model

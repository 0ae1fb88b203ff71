#include "rose/train/training_network.h"

#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/model/checkpoint.h"
#include "rose/model/foundation_model.h"
#include "rose/model/state_dict.h"
#include "rose/train/training_objective.h"

namespace rose::train {

namespace fs = std::filesystem;

namespace {

bool is_foundation_preset(const std::string& encoder) {
  return encoder == "vits" || encoder == "vitb" || encoder == "vitl";
}

// A ViT-S/B/L with nothing to give it weights would train on random features for good.
void require_foundation_weights(const TrainingRecipe& recipe, const model::RoseConfig& config) {
  const std::string& encoder = config.vfm.encoder;
  if (recipe.foundation || !config.has_foundation_model() || !is_foundation_preset(encoder)) return;
  throw core::FileError(
      recipe.manifest,
      "foundation: the " + encoder +
          " foundation model needs Depth Anything "
          "V2's weights and nothing gives them; download depth_anything_v2_" +
          encoder +
          ".pth (docs/training.md, \"Foundation weights\") and give "
          "--set foundation=PATH, start from a checkpoint with --set init=CKPT, or "
          "set foundation: random to train on a random foundation model on purpose");
}

// Loads the foundation weights file into `network`'s backbone and records it by name and SHA-256.
void load_foundation(model::RoseNetworkImpl& network, const fs::path& file,
                     model::ModuleProvenance& provenance) {
  if (!network.backbone())
    throw core::FileError(file,
                          "foundation: the network has no foundation model "
                          "(feature_extractor: fpn); leave foundation out");
  std::error_code ec;
  if (fs::is_regular_file(file, ec) && model::is_toolkit_checkpoint(file))
    throw core::FileError(file,
                          "foundation: a toolkit checkpoint, not Depth Anything V2 weights; "
                          "give it as init (it carries its foundation model's weights)");
  model::load_depth_anything_weights(network.backbone()->model(), file);
  provenance["backbone"] = model::loaded_source(file.string(), core::sha256_of_file(file));
}

void require_same_network(const model::RoseConfig& wanted, const model::RoseConfig& recorded,
                          const fs::path& file, const std::string& what,
                          const std::string& advice = "") {
  const nlohmann::json a = model::to_json(wanted), b = model::to_json(recorded);
  if (a != b) throw core::MismatchError(file, what + " (" + differing_key(a, b) + ")" + advice);
}

}  // namespace

model::RoseConfig training_network_config(const TrainingRecipe& recipe,
                                          const StartingWeights* start,
                                          const StartingWeights* teacher) {
  model::RoseConfig config;
  if (recipe.network) {
    config = *recipe.network;
    if (start && start->kind == StartKind::kToolkitCheckpoint && start->network &&
        !adds_enhancement(config, *start->network))
      require_same_network(config, *start->network, start->path,
                           "the checkpoint's network differs from the recipe's",
                           "; leave network out of the manifest to take the checkpoint's");
  } else if (start && start->whole_network() && start->network) {
    config = *start->network;
  }
  if (teacher && teacher->kind == StartKind::kToolkitCheckpoint && teacher->network)
    require_same_network(config, *teacher->network, teacher->path,
                         "the teacher's network differs from the student's");
  return config;
}

TrainingNetwork build_training_network(const TrainingRecipe& recipe,
                                       const model::RoseConfig& config, const ResumePlan& plan,
                                       const StartingWeights* start) {
  // The run goes on with the network it trained: a checkpoint that records another one is not the
  // run of this recipe.
  require_resumed_network(plan, config);
  const bool resumed = plan.checkpoint.has_value();
  const bool foundation_from_file = !resumed && !(start && start->has_foundation());
  if (foundation_from_file) require_foundation_weights(recipe, config);

  TrainingNetwork built;
  torch::manual_seed(recipe.seed);
  built.network = model::RoseNetwork(config);
  try {
    check_module_names(*built.network, recipe.schedule.batch_statistics, "batch_statistics");
  } catch (const std::invalid_argument& error) {
    throw core::FileError(recipe.manifest, error.what());
  }
  if (recipe.schedule.afem_warmup_steps > 0 && !config.enhancement)
    throw core::FileError(recipe.manifest,
                          "afem_warmup_steps: the network has no AFEM (enhancement: false)");
  if (resumed) {
    const std::string file = plan.from->string();
    model::load_state_dict(*built.network, plan.checkpoint->weights, file);
    const std::optional<model::ModuleProvenance>& recorded = plan.state->record.modules;
    built.modules = model::loaded_provenance(*built.network, recorded ? &*recorded : nullptr, file);
  } else if (start) {
    built.modules = load_starting_weights(*built.network, *start);
  } else {
    built.modules = model::initial_provenance(*built.network);
  }
  const bool named_foundation = recipe.foundation && *recipe.foundation != "random";
  if (foundation_from_file && named_foundation)
    load_foundation(*built.network, *recipe.foundation, built.modules);
  else if (start && !resumed && named_foundation)
    built.notes.push_back("foundation: " + *recipe.foundation + " not loaded: " +
                          start->path.string() + " gives the foundation model its weights");
  return built;
}

}  // namespace rose::train

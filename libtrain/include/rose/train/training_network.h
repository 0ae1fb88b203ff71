#pragma once

// The network a training run trains, and where each of its modules' weights come from, decided
// before any batch is drawn: its configuration (the recipe's, else the starting file's), then its
// weights: the checkpoint it resumes from, else its starting file, else initial, and Depth
// Anything's from the recipe's foundation file where neither gives the foundation model weights.

#include <string>
#include <vector>

#include "rose/model/module_provenance.h"
#include "rose/model/rose_network.h"
#include "rose/train/resume_plan.h"
#include "rose/train/starting_weights.h"
#include "rose/train/training_recipe.h"

namespace rose::train {

// The recipe's network, else the one `start` holds (what a .ckpt records, what a released file's
// shapes tell), else the default. Throws core::MismatchError naming the file when a toolkit
// checkpoint's network differs from the recipe's (but for AFEM, which a recipe may add:
// adds_enhancement), or the teacher's from the student's.
model::RoseConfig training_network_config(const TrainingRecipe& recipe,
                                          const StartingWeights* start,
                                          const StartingWeights* teacher);

struct TrainingNetwork {
  model::RoseNetwork network{nullptr};
  model::ModuleProvenance modules;  // where each module's weights came from
  std::vector<std::string> notes;   // what the log should say
};

// Builds `config`'s network from the recipe's seed, on the CPU, and gives it its weights. Throws
// core::MismatchError naming the checkpoint when the run to resume trained another network, or
// naming a file whose weights do not fit; core::FileError naming the manifest when the recipe
// names modules the network lacks (batch_statistics, an AFEM warm-up without AFEM), and when a
// ViT-S/B/L foundation model would have nothing to give it weights.
TrainingNetwork build_training_network(const TrainingRecipe& recipe,
                                       const model::RoseConfig& config, const ResumePlan& plan,
                                       const StartingWeights* start);

}  // namespace rose::train

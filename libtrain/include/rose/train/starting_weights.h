#pragma once

// The weights a training run starts from (`init`, `teacher`), in the forms users have them: the
// toolkit's own checkpoint (.ckpt), a released RoSe training checkpoint as its scripts save it
// (torch.save of {"model": state_dict, ...}, possibly with DataParallel's "module."), or official
// RAFT-Stereo weights (raftstereo-*.pth), of which RoSe shares the update block and the context
// gates. The kind is told by content, not by name.

#include <filesystem>
#include <optional>
#include <string>

#include "rose/data/training_exposure.h"
#include "rose/model/module_provenance.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/rose_network.h"
#include "rose/model/state_dict.h"
#include "rose/train/training_objective.h"

namespace rose::train {

enum class StartKind {
  kToolkitCheckpoint,  // a RoSe .ckpt of rose-train
  kReleasedRose,       // a whole RoSe network as the authors' scripts save it
  kRaftStereo,         // RAFT-Stereo weights (official .pth or a raft-stereo .ckpt): a part of
                       // RoSe as init, a whole RAFT-Stereo as teacher
};
std::string start_kind_name(StartKind kind);  // "toolkit checkpoint", ...

struct StartingWeights {
  std::filesystem::path path;
  StartKind kind = StartKind::kToolkitCheckpoint;
  model::StateDict weights;  // by the RoSe network's names (RAFT-Stereo: its own)
  // The RoSe network the file holds: recorded (.ckpt), or told by its shapes (released RoSe: the
  // foundation model's size, the context norm, the GRU levels, AFEM).
  std::optional<model::RoseConfig> network;
  // The RAFT-Stereo network a raft-stereo .ckpt records; none for official weights (the default
  // configuration, the released SceneFlow model's).
  std::optional<model::RaftStereoConfig> raft_network;
  // Where each module's weights came from, as a .ckpt records it; none for the authors' files.
  std::optional<model::ModuleProvenance> modules;
  // What its training drew from, as a .ckpt records it (training_exposure.h); empty otherwise.
  data::TrainingExposure exposure;

  bool whole_network() const { return kind != StartKind::kRaftStereo; }
  // Whether the file gives the foundation model its weights.
  bool has_foundation() const;
};

// Reads `path` for the run's `role` ("init", "teacher"). Throws core::FileError naming the file
// when it is neither of the three kinds.
StartingWeights read_starting_weights(const std::filesystem::path& path, const std::string& role);

// The teacher of the distill step from `teacher`, frozen: a whole RoSe network of the student's
// configuration `config` (AFEM on the clear pair as its variant does), or a RAFT-Stereo network of
// the configuration a .ckpt records (official .pth: the default, the released SceneFlow model's),
// each with `iterations` GRU iterations, on `device`. Throws core::MismatchError naming the file
// when its weights do not fit.
DisparityLabeller load_teacher(const StartingWeights& teacher, const model::RoseConfig& config,
                               int iterations, const torch::Device& device);

// Whether a recipe's network is the start's with AFEM added (enhancement true where the start's is
// false, nothing else different): the released pre-training builds no AFEM and its step 1 adds
// it, and the ablation's row with AFEM starts from the pre-training of the row without.
bool adds_enhancement(const model::RoseConfig& recipe_network,
                      const model::RoseConfig& start_network);

// Loads `start` into `network` and returns where each module's weights now come from
// (module_provenance.h): a whole network strictly (every mismatch named, nothing copied; AFEM
// initial where the network adds it to the start's, adds_enhancement), a part
// module by module, every module whose names and shapes all match (the others stay initial).
// Throws core::MismatchError naming the file when nothing fits.
model::ModuleProvenance load_starting_weights(model::RoseNetworkImpl& network,
                                              const StartingWeights& start);

}  // namespace rose::train

#pragma once

// A training recipe: what manifests/train/*.yaml say, after `--set key=value` overrides. One
// struct per concern; every key of a manifest is known here, and an unknown key, a bad value or a
// missing catalog is a FileError naming the manifest before anything is computed.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rose/core/limits.h"
#include "rose/core/option_table.h"
#include "rose/model/rose_config.h"
#include "rose/torchscript/compute_device.h"
#include "rose/train/augmentation.h"
#include "rose/train/learning_rate.h"
#include "rose/train/loss_options.h"

namespace rose::train {

// The paper's steps, and the naive baseline the ablation compares them with.
enum class TrainingStep {
  kPretrain,     // supervised, sequence L1 on ground truth
  kPhotometric,  // self-supervised on the adverse views with photometric + smoothness only
  kSelf,         // step 1: scene correspondence learning (clear and adverse branches)
  kDistill,      // step 2: a frozen step-1 teacher on clear pairs, the student on mixed pairs
};
TrainingStep training_step_from_name(const std::string& name);  // "pretrain", "photometric", ...
std::string training_step_name(TrainingStep step);

struct DataRecipe {
  std::vector<std::filesystem::path> catalogs;  // "catalog": one path or a list
  std::optional<std::string> dataset, split;
  std::vector<std::string> weathers;  // adverse weathers to draw from
  // Sequence selection, resolved: an entry that names a list of the dataset manifest's
  // sequence_lists stands for its sequences.
  std::vector<std::string> sequences;  // only these; empty: every sequence
  std::vector<std::string> exclude_sequences;
  int crop_width = 832, crop_height = 384;
  double clear_as_adverse_probability = 0.0;
  // The self-supervised steps learn without labels, so their adverse inputs may not be shaped by
  // them: renditions whose depth was the ground truth (rose-synth run --depth gt) are refused
  // unless this is set (the recipe's `rendition_depth: any`; default `estimated`).
  bool ground_truth_depth_renditions_allowed = false;
  AugmentationOptions augmentation;
  // Validation: rose-bench scoring of these splits (all their weather labels) every
  // validate_every; none given: the training split.
  std::vector<std::string> validation_splits;
  int validation_pairs = 0;  // at most this many samples per label; 0: all
  // The share of the selected samples kept out of training and validated on instead
  // (validation_holdout.h): for a dataset whose labelled split is the one trained on. 0: none.
  double validation_holdout = 0.0;
  // Datasets of the same catalog added to every epoch, each of its samples `repeat` times (any
  // split, weather or variation), its own pair as the adverse input: the released steps 1 and 2
  // add Virtual KITTI 2 twice (datasets.py, `2 * VKITTI2`, its pairs read as they are). The
  // recipe's `mix: {vkitti2: 2}`; a repeat of 0 leaves a dataset out.
  std::map<std::string, int> mixed_datasets;
};

struct ScheduleRecipe {
  int steps = 20000;
  int batch_size = 16;
  double lr = 2e-4;
  double weight_decay = 1e-5;
  double warmup_fraction = 0.05;    // cosine warm-up, then cosine decay (PyTorch's OneCycleLR)
  Anneal anneal = Anneal::kCosine;  // the recipe's `anneal: cosine | linear`
  // The schedule runs this many steps past the last one (the released scripts' num_steps + 100
  // in pre-training, + 10 in steps 1 and 2): the run stops before the rate reaches its floor.
  int schedule_extra_steps = 0;
  // The learning rate's schedule over `steps`.
  OneCycle one_cycle() const { return {lr, warmup_fraction, steps + schedule_extra_steps, anneal}; }
  double clip = 1.0;          // gradient norm; 0: no clipping
  int train_iterations = 16;  // GRU iterations in training
  int validation_iterations = core::kDefaultIterations;
  // Top-level modules whose BatchNorm layers train with batch statistics ("all": every one, as
  // the released code's model.train()); the others keep their running statistics, as
  // RAFT-Stereo's training does. The paper's AFEM selects between BN and IN over a batch of
  // degraded images (§III-B), so its BN trains.
  std::vector<std::string> batch_statistics{"enhance_block"};
  // Step 1: the first steps train AFEM alone, on L_fc (the adverse views' matching features onto
  // the clear views'), before every term and module trains. 0 (the paper's): none. A paper-variant
  // pre-training never ran AFEM, so without it L_dc starts from an adverse branch whose initial
  // AFEM disagrees with the clear branch by pixels, and its gradient reaches the update block
  // both branches share (docs/training.md, "Adaptation").
  int afem_warmup_steps = 0;
};

struct LossRecipe {
  double gamma = 0.9;          // sequence weights gamma^(N - 1 - i)
  bool adjust_gamma = false;   // RAFT-Stereo: gamma^(15 / (N - 1))
  double max_disparity = 192;  // supervised: ground truth at or above is ignored
  PhotometricOptions photometric;
  // L_s sees D * smoothness_scale; 0 (the recipe's `width`, the toolkit's choice): D divided by
  // the image width; `raw` 1 (the paper's formula as written); `released` 0.05 (the released
  // code's D/20). The paper gives lambda_2 = 10 and writes D as it is. A road's disparity rises by
  // B/H (0.33 px per row for KITTI's rig) at any resolution, and first-order smoothness charges
  // that slope: on raw pixels lambda_2 = 10 outweighs L_photo about 20 times, and with the released
  // code's D/20 still about 4 times at a network's own good predictions, so a photometric fine-tune
  // flattens them (docs/training.md, "The drift"). In units of the width, as Monodepth's
  // disparities, lambda_2 = 10 regularises where the photometric term is silent and nowhere else.
  double smoothness_scale = 0.0;
  double photometric_weight = 1.0, smoothness_weight = 10.0;  // lambda_1, lambda_2
  double feature_weight = 1.0, disparity_weight = 1.0;        // lambda_3, lambda_4
  FeatureDistance feature_distance = FeatureDistance::kCosine;
  Penalty consistency_penalty = Penalty::kAbsolute;  // L_dc and L_kd
  // What L_dc and L_kd divide by (loss_options.h). The mask's mean, the toolkit's default and
  // the released code's, keeps the terms' weight as the mask's share of the frame changes from
  // batch to batch; `all` is the paper's formula (rose.tex:350).
  MaskedMean consistency_mean = MaskedMean::kOverMask;
  double tau = 1.0;                     // left-right consistency threshold (px)
  bool photometric_on_adverse = false;  // released: warp the adverse images
  double min_valid_fraction = 0.0;      // skip a batch whose mask keeps less (released 0.15 / 0.10)
  bool student_sees_both = false;       // distill: the student gets the clear and the adverse pair
  // Distill: L_kd over the teacher's range (0 < D_t < max_disparity) instead of M_v, the
  // left-right check deciding only whether the batch is skipped (the released step 2).
  bool distillation_range_mask = false;
  // L_photo and L_s on every iteration's disparity with the sequence weights (the released code),
  // or on the last one alone (the paper writes both of the final D_L).
  bool self_supervise_every_iteration = true;
  // The released code's balance, each off by default (the paper's reading):
  bool imagenet_loss_images = false;           // L_photo and L_s see ImageNet-normalised images
  bool smoothness_by_weight_sum = false;       // L_s divided by the sum of its edge weights
  bool bidirectional = false;                  // the right view's L_photo and L_s too
  bool upsampling_temperature = false;         // training forwards soften the upsampling mask
  bool separate_consistency_update = false;    // step 1: an update on L_photo + L_s, then a second
                                               // forward and update on L_dc + L_fc
  bool consistency_ground_truth_mask = false;  // L_dc only where the ground truth is valid
                                               // (released; it reads the labels)
};

struct TrainingRecipe {
  std::filesystem::path manifest;
  std::string name;
  TrainingStep step = TrainingStep::kPretrain;
  DataRecipe data;
  // The manifest's RoSe configuration (rose_config.h), parsed when the recipe is read; none
  // given: the starting checkpoint's, else the defaults.
  std::optional<model::RoseConfig> network;
  ScheduleRecipe schedule;
  LossRecipe loss;
  int checkpoint_every = 1000;
  int validate_every = 0;  // 0: no validation
  int log_every = 1;
  int threads = 1;         // LibTorch intra-op threads; 0: every core
  int loader_threads = 2;  // threads that load and augment the next batch
  // Where the network trains: cpu, cuda (this process's GPU) or auto (a GPU when the build and
  // the machine have one); and autocast's precision for the forwards (fp16 on CUDA only).
  std::string device = "auto";
  torchscript::Precision precision = torchscript::Precision::kFp32;
  std::uint64_t seed = 1;
  // Starting weights: a toolkit checkpoint, a released RoSe training checkpoint, or official
  // RAFT-Stereo weights (the modules the two networks share) (starting_weights.h).
  std::optional<std::filesystem::path> init;
  std::optional<std::filesystem::path> teacher;  // distill: a whole RoSe network, as init
  // Depth Anything V2's weights as downloaded (depth_anything_v2_vit{s,b,l}.pth), loaded into
  // the frozen foundation model when nothing else gives it weights; "random" keeps the initial
  // ones on purpose. A ViT-S/B/L run with neither is refused.
  std::optional<std::string> foundation;

  // The resolved recipe, for the run record and the checkpoint.
  nlohmann::json to_json() const;
};

// The keys a recipe may hold, one option table per map: the top level, `augment:` (the
// augmentation) and `loss:`. Each row is the key's reader, check, written form, help and whether a
// resumed run may change it; docs/training.md lists them from these.
const core::OptionTable<TrainingRecipe>& training_recipe_options();
const core::OptionTable<AugmentationOptions>& training_augment_options();
const core::OptionTable<LossRecipe>& training_loss_options();

// Reads a manifest and applies `overrides` ("key=value": a top-level key, or a dotted path such
// as loss.tau or augment.occlusion_probability). Throws FileError naming the manifest and the key
// for an unknown key or a bad value, and for a step without what it needs (a catalog; a teacher
// for distill).
// `for_running` false reads and checks every key but not what a run needs besides them (a
// catalog, a teacher): for describing a recipe.
TrainingRecipe load_training_recipe(const std::filesystem::path& manifest,
                                    const std::vector<std::string>& overrides = {},
                                    bool for_running = true);

// What --set may override: every key of training_recipe_options(), and the dotted keys of its
// maps.
std::string recipe_overrides_help();

// The rows of the commands that read a recipe (rose-train run, describe): --manifest FILE and
// --set key=value, repeated, into the members given.
template <typename T>
core::Option<T> recipe_manifest_option(std::string T::*member) {
  return core::text_option("manifest", member, "The recipe (manifests/train/*.yaml)")
      .required_option()
      .value_shown_as("FILE");
}
template <typename T>
core::Option<T> recipe_overrides_option(std::vector<std::string> T::*member) {
  return core::repeated_option("set", member, recipe_overrides_help());
}

// What a resumed run must keep of a resolved recipe (to_json, or one recorded by an earlier
// version: keys it lacks meant their defaults): every key but those that may change on resume
// (steps, how often to checkpoint, validate and log, threads, the catalogs, the manifest's path,
// the starting files, validation's splits, pairs and iterations). A run and its resumption must
// have equal identities.
nlohmann::json training_identity(const nlohmann::json& resolved);

}  // namespace rose::train

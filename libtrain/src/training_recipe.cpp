#include "rose/train/training_recipe.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/core/limits.h"
#include "rose/core/setting_text.h"
#include "rose/core/settings_reader.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/yaml_file.h"
#include "rose/model/rose_config.h"

namespace rose::train {

namespace fs = std::filesystem;
using nlohmann::json;

TrainingStep training_step_from_name(const std::string& name) {
  if (name == "pretrain") return TrainingStep::kPretrain;
  if (name == "photometric") return TrainingStep::kPhotometric;
  if (name == "self") return TrainingStep::kSelf;
  if (name == "distill") return TrainingStep::kDistill;
  throw std::invalid_argument("unknown step '" + name + "' (pretrain, photometric, self, distill)");
}

std::string training_step_name(TrainingStep step) {
  switch (step) {
    case TrainingStep::kPretrain:
      return "pretrain";
    case TrainingStep::kPhotometric:
      return "photometric";
    case TrainingStep::kSelf:
      return "self";
    case TrainingStep::kDistill:
      return "distill";
  }
  return "?";
}

namespace {

// One map of the recipe (the top level, augment, loss), read by the toolkit's settings reader;
// every problem names the manifest and the key (core::file_settings_reader).
using Section = core::SettingsReader;

// [low, high] within [least, most].
Range read_range(Section& from, const std::string& key, Range fallback, double least, double most) {
  const std::vector<std::string> bounds = from.list(key);
  if (bounds.empty()) return fallback;
  if (bounds.size() != 2) from.fail(key, "must be [low, high]");
  const Range range{from.parse_number<double>(key, bounds[0]),
                    from.parse_number<double>(key, bounds[1])};
  if (range.high < range.low) from.fail(key, "low is above high");
  if (range.low < least || range.high > most) {
    std::ostringstream limits;
    limits << "must lie within [" << least << ", " << most << "]";
    from.fail(key, limits.str());
  }
  return range;
}

void apply_override(const fs::path& manifest, json& tree, const std::string& assignment) {
  const auto split = core::split_assignment(assignment);
  if (!split) throw core::UsageError("--set expects key=value, not '" + assignment + "'");
  const auto& [path, value] = *split;
  json* node = &tree;
  std::stringstream parts(path);
  std::vector<std::string> keys;
  for (std::string key; std::getline(parts, key, '.');) keys.push_back(key);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    json& child = (*node)[keys[i]];
    if (child.is_null()) child = json::object();
    if (!child.is_object())
      throw core::FileError(manifest, "--set " + path + ": " + keys[i] + " is not a section");
    node = &child;
  }
  (*node)[keys.back()] = value;
}

// `network: small` names manifests/train/networks/small.yaml (or a file by path); a network file
// may extend another as a recipe does.
fs::path network_file(const fs::path& manifest, const std::string& name) {
  fs::path file = name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    file = data::default_manifest_folder() / "train" / "networks" / (name + ".yaml");
  if (!fs::is_regular_file(file, ec))
    throw core::FileError(
        manifest, "network: no network file '" + name + "' (looked for " + file.string() + ")");
  return file;
}

// `extends: NAME` names manifests/train/NAME.yaml (or a file beside the manifest, or a path).
fs::path base_recipe_file(const fs::path& manifest, const std::string& name) {
  std::error_code ec;
  for (const fs::path& candidate : {fs::path(name), manifest.parent_path() / (name + ".yaml"),
                                    data::default_manifest_folder() / "train" / (name + ".yaml")})
    if (fs::is_regular_file(candidate, ec)) return candidate;
  throw core::FileError(manifest, "extends: no recipe '" + name + "'");
}

// `overlay` over `base`: maps merge key by key, anything else replaces.
void overlay_onto(json& base, const json& overlay) {
  for (const auto& [key, value] : overlay.items()) {
    if (value.is_object() && base.contains(key) && base[key].is_object())
      overlay_onto(base[key], value);
    else
      base[key] = value;
  }
}

// The file's keys over those of the file it extends (and so on up), `find_base(file, name)`
// locating a base: a variant names only what it changes, so it cannot drift from its base in
// anything else. A base's name is not inherited.
json extended_tree(const fs::path& manifest,
                   const std::function<fs::path(const fs::path&, const std::string&)>& find_base,
                   std::vector<fs::path> chain = {}) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(manifest, ec);
  for (const fs::path& seen : chain)
    if (seen == canonical)
      throw core::FileError(manifest, "extends: the recipes extend one another in a circle");
  if (chain.size() >= 8) throw core::FileError(manifest, "extends: more than 8 recipes deep");
  chain.push_back(canonical);
  json tree = data::yaml_as_text_tree(manifest, data::load_yaml_file(manifest), "");
  if (!tree.is_object() || !tree.contains("extends")) return tree;
  if (!tree["extends"].is_string())
    throw core::FileError(manifest, "extends: the name of one recipe");
  json base =
      extended_tree(find_base(manifest, tree["extends"].get<std::string>()), find_base, chain);
  base.erase("name");
  tree.erase("extends");
  overlay_onto(base, tree);
  return base;
}

// The recipe's keys, each a row of its section's option table (rose/core/option_table.h): how it
// is read and checked, how the resolved recipe writes it (recorded with every run and
// checkpoint), its help, and whether a resumed run may change it (how long and how often, not
// what is trained; where the starting weights come from is recorded per module in the checkpoint
// instead).
using core::Option;
using core::within;
using Recipe = TrainingRecipe;

Option<Recipe> data_row(Option<DataRecipe> row) { return within(&Recipe::data, std::move(row)); }
Option<Recipe> schedule_row(Option<ScheduleRecipe> row) {
  return within(&Recipe::schedule, std::move(row));
}

// [low, high] within [least, most].
template <typename T>
Option<T> range_option(std::string key, Range T::*member, double least, double most,
                       std::string help) {
  const std::string name = key;
  Option<T> option = core::make_option<T>(
      std::move(key), std::move(help), core::OptionForm::kList,
      [name, member, least, most](Section& from, T& into) {
        into.*member = read_range(from, name, into.*member, least, most);
      },
      [member](const T& value) {
        return json::array({(value.*member).low, (value.*member).high});
      });
  option.value_name = "[LOW, HIGH]";
  return option;
}

// A file that may come from elsewhere on resume (init, teacher, foundation); absent: none.
template <typename File>
Option<Recipe> optional_file(std::string key, std::optional<File> Recipe::*member,
                             std::string help) {
  const std::string name = key;
  return core::make_option<Recipe>(
             std::move(key), std::move(help), core::OptionForm::kValue,
             [name, member](Section& from, Recipe& recipe) {
               recipe.*member = File(from.file(name));
             },
             [member](const Recipe& recipe) -> json {
               if (!(recipe.*member)) return nullptr;
               return fs::path(*(recipe.*member)).string();
             })
      .may_change_on_resume();
}

Option<Recipe> recipe_name() {
  Option<Recipe> option = core::make_option<Recipe>(
      "name", "The run's name (runs/<name> by default); the manifest's file name when absent",
      core::OptionForm::kValue,
      [](Section& from, Recipe& recipe) {
        recipe.name = from.text("name", recipe.manifest.stem().string());
        try {
          catalog::require_path_component(recipe.name, "name");
        } catch (const core::UsageError& error) {
          throw core::FileError(recipe.manifest, error.what());
        }
      },
      [](const Recipe& recipe) { return json(recipe.name); });
  option.derived_default = true;  // the manifest's name, checked as a given one is
  return option;
}

Option<Recipe> recipe_step() {
  Option<Recipe> option = core::make_option<Recipe>(
      "step", "What trains on what: pretrain, photometric, self (step 1) or distill (step 2)",
      core::OptionForm::kValue,
      [](Section& from, Recipe& recipe) {
        recipe.step = from.named("step", "", training_step_from_name);  // no default
      },
      [](const Recipe& recipe) { return json(training_step_name(recipe.step)); });
  option.required = true;
  return option;
}

Option<Recipe> catalogs() {
  return core::make_option<Recipe>(
             "catalog", "The catalogs to train on: one path or a list", core::OptionForm::kList,
             [](Section& from, Recipe& recipe) {
               for (const std::string& catalog : from.list("catalog"))
                 recipe.data.catalogs.emplace_back(catalog);
             },
             [](const Recipe& recipe) {
               json catalogs = json::array();
               for (const fs::path& catalog : recipe.data.catalogs)
                 catalogs.push_back(catalog.string());
               return catalogs;
             })
      .may_change_on_resume();
}

// Names of the dataset manifest's sequence_lists stand for their sequences: read after `dataset`.
Option<Recipe> sequences(std::string key, std::vector<std::string> DataRecipe::*member,
                         std::string help) {
  const std::string name = key;
  return core::make_option<Recipe>(
      std::move(key), std::move(help), core::OptionForm::kList,
      [name, member](Section& from, Recipe& recipe) {
        recipe.data.*member = data::resolve_sequence_names(recipe.data.dataset, from.list(name));
      },
      [member](const Recipe& recipe) { return json(recipe.data.*member); });
}

Option<Recipe> crop() {
  return core::make_option<Recipe>(
      "crop", "[width, height] of the training crops, multiples of 32", core::OptionForm::kList,
      [](Section& from, Recipe& recipe) {
        const std::vector<std::string> crop = from.list("crop");
        if (crop.empty()) return;
        if (crop.size() != 2) from.fail("crop", "must be [width, height]");
        DataRecipe& data = recipe.data;
        data.crop_width = from.parse_number<int>("crop", crop[0]);
        data.crop_height = from.parse_number<int>("crop", crop[1]);
        if (data.crop_width <= 0 || data.crop_height <= 0 || data.crop_width % 32 != 0 ||
            data.crop_height % 32 != 0)
          from.fail("crop",
                    "width and height must be positive multiples of 32 (the "
                    "network's stride)");
      },
      [](const Recipe& recipe) {
        return json::array({recipe.data.crop_width, recipe.data.crop_height});
      });
}

// `mix: {DATASET: REPEAT, ...}`: whole repeats, at most 1000 (a dataset taken more often is a
// weighting the epoch cannot hold); 0 leaves the dataset out, so `--set mix.vkitti2=0` drops it.
Option<Recipe> mixed_datasets() {
  return core::make_option<Recipe>(
      "mix",
      "Datasets of the catalog added to every epoch, {DATASET: REPEAT}, each pair its own adverse "
      "input (the released steps add vkitti2 twice); a repeat of 0 leaves one out",
      core::OptionForm::kValue,
      [](Section& from, Recipe& recipe) {
        const json mix = from.raw("mix");
        if (mix.is_null()) return;
        if (!mix.is_object())
          from.fail("mix", "must be a map of dataset names to repeats ({vkitti2: 2})");
        Section repeats = core::file_settings_reader(recipe.manifest, mix, "mix");
        for (const auto& [dataset, value] : mix.items()) {
          const int repeat = repeats.number_in<int>(dataset, 0, 0, 1000);
          try {
            data::make_dataset_adapter(dataset);
          } catch (const std::exception&) {
            from.fail("mix", "no dataset adapter '" + dataset + "'");
          }
          if (recipe.data.dataset == dataset && repeat > 0)
            from.fail("mix", dataset + " is the recipe's dataset; a mixed dataset is another");
          if (repeat > 0)
            recipe.data.mixed_datasets[dataset] = repeat;
          else
            recipe.data.mixed_datasets.erase(dataset);
        }
      },
      [](const Recipe& recipe) { return json(recipe.data.mixed_datasets); });
}

// A map of RoSe options, or the name of a file of them; parsed here, once.
Option<Recipe> network() {
  return core::make_option<Recipe>(
      "network",
      "The RoSe configuration (docs/formats.md): a map of its keys, or the name of a file in "
      "manifests/train/networks; none: the starting checkpoint's, else the defaults",
      core::OptionForm::kValue,
      [](Section& from, Recipe& recipe) {
        json network = from.raw("network");
        fs::path source = recipe.manifest;
        if (network.is_string()) {
          source = network_file(recipe.manifest, network.get<std::string>());
          network = extended_tree(source, network_file);
          if (!network.is_object()) throw core::FileError(source, "must be a map of RoSe options");
        }
        if (network.is_null() || (network.is_object() && network.empty())) return;
        if (!network.is_object())
          from.fail("network",
                    "must be a map of RoSe options or the name of a file in "
                    "manifests/train/networks");
        try {
          recipe.network = model::rose_config_from_json(network);
        } catch (const std::invalid_argument& error) {
          throw core::FileError(source, std::string("network: ") + error.what());
        }
      },
      [](const Recipe& recipe) {
        return recipe.network ? model::to_json(*recipe.network) : json::object();
      });
}

Option<AugmentationOptions> occlusion_sides() {
  return core::make_option<AugmentationOptions>(
      "occlusion_sides", "[least, most] side in pixels of the occluding box (most exclusive)",
      core::OptionForm::kList,
      [](Section& from, AugmentationOptions& a) {
        const Range sides =
            read_range(from, "occlusion_sides",
                       Range{double(a.occlusion_min_side), double(a.occlusion_max_side)}, 1, 4096);
        a.occlusion_min_side = static_cast<int>(sides.low);
        a.occlusion_max_side = static_cast<int>(sides.high);
      },
      [](const AugmentationOptions& a) {
        return json::array({a.occlusion_min_side, a.occlusion_max_side});
      });
}

// What depth the renditions of a self-supervised step may have been made with: `estimated` (a
// predictor's, the default) or `any` (the ground truth's too, on purpose).
bool rendition_depth_from_name(const std::string& name) {
  if (name == "estimated") return false;
  if (name == "any") return true;
  throw std::invalid_argument("must be estimated or any, not '" + name + "'");
}
std::string rendition_depth_name(bool ground_truth_allowed) {
  return ground_truth_allowed ? "any" : "estimated";
}

// `width` (the toolkit's choice: D divided by the image width), `raw` (D in pixels, the paper's
// formula as written), `released` (the released code's D/20), or a positive factor. Written as
// the factor (`width` as its name), so runs recorded with 0.05 resume under `released`.
Option<LossRecipe> smoothness_scale() {
  return core::make_option<LossRecipe>(
      "smoothness_scale",
      "What L_s sees of the disparity: width (D divided by the image width), raw (D in pixels, "
      "the paper's formula), released (D/20), or a positive factor",
      core::OptionForm::kValue,
      [](Section& from, LossRecipe& loss) {
        const std::string scale = from.text("smoothness_scale", "width");
        if (scale == "width")
          loss.smoothness_scale = 0.0;
        else if (scale == "raw")
          loss.smoothness_scale = 1.0;
        else if (scale == "released")
          loss.smoothness_scale = 0.05;
        else
          loss.smoothness_scale = from.positive("smoothness_scale", 1.0);
      },
      [](const LossRecipe& loss) {
        return loss.smoothness_scale > 0 ? json(loss.smoothness_scale) : json("width");
      });
}

}  // namespace

// Every top-level key, in the order they are read (a row may use one read before it).
const core::OptionTable<TrainingRecipe>& training_recipe_options() {
  using D = DataRecipe;
  using S = ScheduleRecipe;
  static const core::OptionTable<Recipe> table(
      "training recipe",
      {
          recipe_name(),
          recipe_step(),
          core::resolved_value<Recipe>(
              "manifest", [](const Recipe& recipe) { return json(recipe.manifest.string()); })
              .may_change_on_resume(),
          catalogs(),
          data_row(core::optional_text_option("dataset", &D::dataset,
                                              "Only samples of this dataset (adapter name)")),
          data_row(core::optional_text_option("split", &D::split, "Only samples of this split")),
          data_row(core::list_option("weathers", &D::weathers,
                                     "The adverse renditions to draw from: weathers (night: all "
                                     "its renditions) or split labels (syn-fog-s5)")),
          sequences("sequences", &D::sequences,
                    "Only samples of these sequences; a name of the dataset manifest's "
                    "sequence_lists stands for its sequences"),
          sequences("exclude_sequences", &D::exclude_sequences,
                    "Never samples of these sequences (named lists as for sequences)"),
          crop(),
          data_row(core::named_option("rendition_depth", &D::ground_truth_depth_renditions_allowed,
                                      rendition_depth_from_name, rendition_depth_name,
                                      "estimated: renditions made from ground-truth depth are "
                                      "refused (self-supervised steps learn without labels); "
                                      "any: they are taken")
                       .may_change_on_resume()),
          data_row(core::probability_option("clear_as_adverse_probability",
                                            &D::clear_as_adverse_probability,
                                            "Probability that an example's adverse input is its "
                                            "clear pair")),
          data_row(core::list_option("validation_split", &D::validation_splits,
                                     "The splits validation scores (every weather label); none: "
                                     "the training split")
                       .may_change_on_resume()),
          data_row(core::non_negative_option("validation_pairs", &D::validation_pairs,
                                             "At most this many samples per label are validated; "
                                             "0: all")
                       .may_change_on_resume()),
          data_row(core::probability_option("validation_holdout", &D::validation_holdout,
                                            "The share of the selected samples kept out of "
                                            "training and validated on instead")),
          mixed_datasets(),

          schedule_row(
              core::positive_option("steps", &S::steps, "Optimizer steps").may_change_on_resume()),
          schedule_row(core::positive_option("batch_size", &S::batch_size, "Examples per step")),
          schedule_row(core::positive_option("lr", &S::lr, "The peak learning rate")),
          schedule_row(core::non_negative_option("weight_decay", &S::weight_decay, "AdamW's")),
          schedule_row(core::probability_option("warmup_fraction", &S::warmup_fraction,
                                                "The share of the schedule that warms up")),
          schedule_row(core::named_option("anneal", &S::anneal, anneal_from_name, anneal_name,
                                          "How the rate decays after the warm-up: cosine or "
                                          "linear")),
          schedule_row(core::non_negative_option("schedule_extra_steps", &S::schedule_extra_steps,
                                                 "The schedule runs this many steps past the last "
                                                 "(the released scripts' + 100, + 10)")),
          schedule_row(
              core::non_negative_option("clip", &S::clip, "Gradient norm clipping; 0: none")),
          schedule_row(core::number_option("train_iterations", &S::train_iterations, 1,
                                           core::kMaxIterations, "GRU iterations in training")),
          schedule_row(core::number_option("validation_iterations", &S::validation_iterations, 1,
                                           core::kMaxIterations, "GRU iterations in validation")
                           .may_change_on_resume()),
          schedule_row(core::list_option("batch_statistics", &S::batch_statistics,
                                         "Top-level modules whose BatchNorm trains with batch "
                                         "statistics (all: every one)")),
          schedule_row(core::non_negative_option("afem_warmup_steps", &S::afem_warmup_steps,
                                                 "Step 1: the first steps train AFEM alone, on "
                                                 "L_fc")),

          core::positive_option("checkpoint_every", &Recipe::checkpoint_every,
                                "Steps between checkpoints")
              .may_change_on_resume(),
          core::non_negative_option("validate_every", &Recipe::validate_every,
                                    "Steps between validations; 0: none")
              .may_change_on_resume(),
          core::positive_option("log_every", &Recipe::log_every, "Steps between log lines")
              .may_change_on_resume(),
          core::number_option("threads", &Recipe::threads, 0, core::kMaxThreads,
                              "LibTorch's intra-op threads; 0: every core")
              .may_change_on_resume(),
          core::positive_option("loader_threads", &Recipe::loader_threads,
                                "Threads that load and augment the next batch")
              .may_change_on_resume(),
          core::named_option(
              "device", &Recipe::device, torchscript::device_request_from_name,
              [](const std::string& request) { return request; },
              "Where the network trains: cpu, cuda or auto")
              .may_change_on_resume(),
          core::named_option("precision", &Recipe::precision, torchscript::precision_from_name,
                             torchscript::precision_name,
                             "Autocast's precision for the forwards: fp32, or fp16 on CUDA")
              .may_change_on_resume(),
          core::number_option("seed", &Recipe::seed,
                              "Seeds the network's initial weights and every draw"),
          optional_file("init", &Recipe::init,
                        "Starting weights: a toolkit checkpoint, a released RoSe checkpoint or "
                        "official RAFT-Stereo weights"),
          optional_file("teacher", &Recipe::teacher, "Distill: the step-1 checkpoint"),
          optional_file("foundation", &Recipe::foundation,
                        "Depth Anything V2's weights as downloaded, or random"),
          network(),
      });
  return table;
}

const core::OptionTable<AugmentationOptions>& training_augment_options() {
  using A = AugmentationOptions;
  const auto color = [](Option<ColorJitter> row) { return within(&A::color, std::move(row)); };
  static const core::OptionTable<A> table(
      "training recipe, augment",
      {
          color(core::switch_option("color", &ColorJitter::enabled, "Colour jitter")),
          core::named_option("color_target", &A::color_target, jitter_target_from_name,
                             jitter_target_name,
                             "Which copy the colour jitter changes: adverse, clear or both"),
          // Factors of 0 to 10 (0: black, grey, ...), hue a fraction of the colour wheel either
          // way.
          color(range_option("brightness", &ColorJitter::brightness, 0, 10, "Brightness factors")),
          color(range_option("contrast", &ColorJitter::contrast, 0, 10,
                             "Contrast factors about the mean grey")),
          color(range_option("saturation", &ColorJitter::saturation, 0, 10,
                             "Saturation factors about each pixel's grey")),
          color(range_option("hue", &ColorJitter::hue, -0.5, 0.5,
                             "Hue shifts, a fraction of a full turn")),
          color(range_option("gamma", &ColorJitter::gamma, 0.01, 10, "Gamma exponents")),
          color(core::probability_option("color_probability", &ColorJitter::operation_probability,
                                         "Each colour operation applies with this probability")),
          core::probability_option("vertical_flip", &A::vertical_flip_probability,
                                   "Probability of flipping every image of the example upside "
                                   "down"),
          core::probability_option("grid_mask", &A::grid_mask_probability,
                                   "Probability of masking grid cells of the left image"),
          core::positive_option("grid_cell_size", &A::grid_cell_size, "Grid cells' side in pixels"),
          core::probability_option("grid_cell_fraction", &A::grid_cell_fraction,
                                   "The share of the cells masked"),
          core::probability_option("occlusion", &A::occlusion_probability,
                                   "Probability of an occluding box on the right view"),
          occlusion_sides(),
      });
  return table;
}

const core::OptionTable<LossRecipe>& training_loss_options() {
  using L = LossRecipe;
  const auto photometric = [](Option<PhotometricOptions> row) {
    return within(&L::photometric, std::move(row));
  };
  static const core::OptionTable<L> table(
      "training recipe, loss",
      {
          core::positive_option("gamma", &L::gamma, "Sequence weights gamma^(N - 1 - i)"),
          core::switch_option("adjust_gamma", &L::adjust_gamma,
                              "RAFT-Stereo's gamma^(15 / (N - 1))"),
          core::positive_option("max_disparity", &L::max_disparity,
                                "Supervised: ground truth at or above it is ignored"),
          photometric(core::probability_option("alpha", &PhotometricOptions::alpha,
                                               "Weight of the SSIM term in L_photo")),
          photometric(core::named_option("ssim_window", &PhotometricOptions::window,
                                         ssim_window_from_name, ssim_window_name,
                                         "SSIM's window: box3 or gaussian11")),
          photometric(core::named_option("photometric_penalty", &PhotometricOptions::penalty,
                                         penalty_from_name, penalty_name,
                                         "L_photo's penalty: l1, sqrt or smooth_l1")),
          smoothness_scale(),
          core::non_negative_option("photometric_weight", &L::photometric_weight, "lambda_1"),
          core::non_negative_option("smoothness_weight", &L::smoothness_weight, "lambda_2"),
          core::non_negative_option("feature_weight", &L::feature_weight, "lambda_3 (L_fc)"),
          core::non_negative_option("disparity_weight", &L::disparity_weight, "lambda_4 (L_dc)"),
          core::named_option("feature_distance", &L::feature_distance, feature_distance_from_name,
                             feature_distance_name, "L_fc's distance: cosine or smooth_l1"),
          core::named_option("consistency_penalty", &L::consistency_penalty, penalty_from_name,
                             penalty_name, "L_dc's and L_kd's penalty: l1, sqrt or smooth_l1"),
          core::named_option("consistency_mean", &L::consistency_mean, masked_mean_from_name,
                             masked_mean_name,
                             "What L_dc and L_kd divide by: mask (its pixels) or all"),
          core::positive_option("tau", &L::tau, "Left-right consistency threshold in pixels"),
          core::switch_option("photometric_on_adverse", &L::photometric_on_adverse,
                              "L_photo warps the augmented adverse pair (released)"),
          core::probability_option("min_valid_fraction", &L::min_valid_fraction,
                                   "A batch whose mask keeps less is skipped"),
          core::switch_option("student_sees_both", &L::student_sees_both,
                              "Distill: the student gets the clear and the adverse pair"),
          core::switch_option("distillation_range_mask", &L::distillation_range_mask,
                              "Distill: L_kd over the teacher's range instead of M_v"),
          core::switch_option("every_iteration", &L::self_supervise_every_iteration,
                              "L_photo and L_s on every iteration with the sequence weights "
                              "(released), else on the last"),
          core::switch_option("imagenet_loss_images", &L::imagenet_loss_images,
                              "L_photo and L_s see ImageNet-normalised images (released)"),
          core::switch_option("smoothness_by_weight_sum", &L::smoothness_by_weight_sum,
                              "L_s divided by the sum of its edge weights (released)"),
          core::switch_option("bidirectional", &L::bidirectional,
                              "The right view's L_photo and L_s too (released)"),
          core::switch_option("upsampling_temperature", &L::upsampling_temperature,
                              "Training forwards soften the upsampling mask (released)"),
          core::switch_option("separate_consistency_update", &L::separate_consistency_update,
                              "Step 1: an update on L_photo + L_s, then a second forward and "
                              "update on L_dc + L_fc (released)"),
          core::switch_option("consistency_ground_truth_mask", &L::consistency_ground_truth_mask,
                              "L_dc only where the ground truth is valid (released; reads the "
                              "labels)"),
      });
  return table;
}

namespace {

// The keys of `section` (augment, loss) read into `into` by `table`; any other key is refused.
template <typename T>
void read_section(const fs::path& manifest, Section& top, const char* section,
                  const core::OptionTable<T>& table, T& into) {
  Section keys = core::file_settings_reader(manifest, top.raw(section), section);
  table.read(keys, into);
  keys.refuse_unread_keys();
}

// `identity` without the keys of `table`'s rows that a resumed run may change.
template <typename T>
void forget_what_may_change(const core::OptionTable<T>& table, json& identity) {
  if (!identity.is_object()) return;
  for (const Option<T>& option : table.options())
    if (!option.identity) identity.erase(option.key);
}

// What a step needs besides well-formed keys.
void require_what_the_step_needs(const TrainingRecipe& recipe) {
  const fs::path& manifest = recipe.manifest;
  if (recipe.data.catalogs.empty())
    throw core::FileError(manifest, "catalog: no catalog to train on (give --set catalog=PATH)");
  const bool adverse = recipe.step != TrainingStep::kPretrain;
  if (adverse && recipe.data.weathers.empty())
    throw core::FileError(manifest, "weathers: the " + training_step_name(recipe.step) +
                                        " step needs adverse weathers to draw from");
  if (!adverse && !recipe.data.weathers.empty())
    throw core::FileError(manifest, "weathers: the pretrain step trains on clear pairs only");
  if (recipe.step == TrainingStep::kDistill && !recipe.teacher)
    throw core::FileError(manifest,
                          "teacher: the distill step needs the step-1 checkpoint "
                          "(give --set teacher=CKPT)");
  if (recipe.step != TrainingStep::kSelf && recipe.schedule.afem_warmup_steps > 0)
    throw core::FileError(manifest, "afem_warmup_steps: only step 1 (step: self) warms AFEM up");
  if (recipe.step != TrainingStep::kDistill && recipe.teacher)
    throw core::FileError(manifest, "teacher: only the distill step has a teacher");
}

// `recorded` with every key it lacks taken from `defaults`, at every level: a key added since a
// run was written meant its default then.
json with_defaults(const json& recorded, const json& defaults) {
  if (!recorded.is_object() || !defaults.is_object()) return recorded;
  json filled = recorded;
  for (const auto& [key, value] : defaults.items())
    filled[key] = recorded.contains(key) ? with_defaults(recorded[key], value) : value;
  return filled;
}

}  // namespace

TrainingRecipe load_training_recipe(const fs::path& manifest,
                                    const std::vector<std::string>& overrides, bool for_running) {
  json tree = extended_tree(manifest, base_recipe_file);
  for (const std::string& assignment : overrides) apply_override(manifest, tree, assignment);

  TrainingRecipe recipe;
  recipe.manifest = manifest;
  Section top = core::file_settings_reader(manifest, tree, "");
  training_recipe_options().read(top, recipe);
  read_section(manifest, top, "augment", training_augment_options(), recipe.data.augmentation);
  read_section(manifest, top, "loss", training_loss_options(), recipe.loss);
  top.refuse_unread_keys();
  if (for_running) require_what_the_step_needs(recipe);
  return recipe;
}

std::string recipe_overrides_help() {
  return "Override a recipe key: key=value, one of " + training_recipe_options().keys() +
         ", or a dotted key of augment or loss such as loss.tau (docs/training.md, \"Recipe "
         "keys\"); repeatable";
}

json TrainingRecipe::to_json() const {
  json resolved = training_recipe_options().record(*this);
  resolved["augment"] = training_augment_options().record(data.augmentation);
  resolved["loss"] = training_loss_options().record(loss);
  return resolved;
}

json training_identity(const json& resolved) {
  json identity = with_defaults(resolved, TrainingRecipe{}.to_json());
  forget_what_may_change(training_recipe_options(), identity);
  if (identity.contains("augment"))
    forget_what_may_change(training_augment_options(), identity["augment"]);
  if (identity.contains("loss")) forget_what_may_change(training_loss_options(), identity["loss"]);
  // Runs recorded before the network was resolved at load hold the keys as the manifest gave them.
  json& network = identity["network"];
  if (network.is_object() && !network.empty()) {
    try {
      network = model::to_json(model::rose_config_from_json(network));
    } catch (const std::invalid_argument&) {
      // Kept as recorded: it then differs from any recipe's, and the resume is refused.
    }
  }
  return identity;
}

}  // namespace rose::train

#include "rose/train/training_recipe.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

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

// One recipe key, described once: where it lives, how it is read and checked, how the resolved
// recipe writes it (recorded with every run and checkpoint), and whether a resumed run may change
// it (how long and how often, not what is trained; where the starting weights come from is
// recorded per module in the checkpoint instead).
struct RecipeField {
  const char* section;  // "" (the top level), "augment" or "loss"
  const char* key;
  bool may_change_on_resume;
  std::function<void(Section&, TrainingRecipe&)> read;  // empty: written, never read
  std::function<json(const TrainingRecipe&)> write;
};

enum class Resume { kKeeps, kMayChange };

// The recipe's member at `path`, const or not (a field's reader and writer share it).
#define ROSE_RECIPE_MEMBER(path) \
  [](auto& recipe) -> auto& { return recipe.path; }

template <typename Member>
using MemberType = std::decay_t<decltype(std::declval<Member>()(std::declval<TrainingRecipe&>()))>;

// A field whose reader is `read(section, key, current value)`, the current value being the
// default, and whose written form is the value itself.
template <typename Member, typename Read>
RecipeField checked(const char* section, const char* key, Member member, Read read,
                    Resume resume = Resume::kKeeps) {
  return {section, key, resume == Resume::kMayChange,
          [key, member, read](Section& from, TrainingRecipe& recipe) {
            auto& value = member(recipe);
            value = read(from, key, value);
          },
          [member](const TrainingRecipe& recipe) { return json(member(recipe)); }};
}

template <typename Member>
RecipeField positive(const char* section, const char* key, Member member,
                     Resume resume = Resume::kKeeps) {
  using T = MemberType<Member>;
  return checked(
      section, key, member,
      [](Section& from, const char* name, T value) { return from.positive<T>(name, value); },
      resume);
}

template <typename Member>
RecipeField non_negative(const char* section, const char* key, Member member,
                         Resume resume = Resume::kKeeps) {
  using T = MemberType<Member>;
  return checked(
      section, key, member,
      [](Section& from, const char* name, T value) { return from.non_negative<T>(name, value); },
      resume);
}

// A whole number in [least, most].
template <typename Member>
RecipeField bounded(const char* section, const char* key, Member member, int least, int most,
                    Resume resume = Resume::kKeeps) {
  return checked(
      section, key, member,
      [least, most](Section& from, const char* name, int value) {
        return from.number_in<int>(name, value, least, most);
      },
      resume);
}

template <typename Member>
RecipeField probability(const char* section, const char* key, Member member) {
  return checked(section, key, member, [](Section& from, const char* name, double value) {
    return from.probability(name, value);
  });
}

template <typename Member>
RecipeField flag(const char* section, const char* key, Member member) {
  return checked(section, key, member, [](Section& from, const char* name, bool value) {
    return from.flag(name, value);
  });
}

// A list, or one comma-separated value; absent keeps the default.
template <typename Member>
RecipeField names(const char* section, const char* key, Member member,
                  Resume resume = Resume::kKeeps) {
  return checked(
      section, key, member,
      [](Section& from, const char* name, const std::vector<std::string>& value) {
        return from.has(name) ? from.list(name) : value;
      },
      resume);
}

// [low, high] within [least, most].
template <typename Member>
RecipeField range(const char* section, const char* key, Member member, double least, double most) {
  return {section, key, false,
          [key, member, least, most](Section& from, TrainingRecipe& recipe) {
            member(recipe) = read_range(from, key, member(recipe), least, most);
          },
          [member](const TrainingRecipe& recipe) {
            return json::array({member(recipe).low, member(recipe).high});
          }};
}

// One of a set of names (`parse` throws std::invalid_argument for any other), written by `name`.
template <typename Member, typename Parse, typename Name>
RecipeField choice(const char* section, const char* key, Member member, Parse parse, Name name,
                   Resume resume = Resume::kKeeps) {
  return {section, key, resume == Resume::kMayChange,
          [key, member, parse, name](Section& from, TrainingRecipe& recipe) {
            member(recipe) = from.named(key, name(member(recipe)), parse);
          },
          [member, name](const TrainingRecipe& recipe) { return json(name(member(recipe))); }};
}

// Absent: none (null).
template <typename Member>
RecipeField optional_text(const char* section, const char* key, Member member) {
  return {section, key, false,
          [key, member](Section& from, TrainingRecipe& recipe) {
            if (from.has(key)) member(recipe) = from.text(key, "");
          },
          [member](const TrainingRecipe& recipe) {
            return member(recipe) ? json(*member(recipe)) : json(nullptr);
          }};
}

// A file that may come from elsewhere on resume (init, teacher, foundation); absent: none.
template <typename Member>
RecipeField optional_file(const char* key, Member member) {
  return {"", key, true,
          [key, member](Section& from, TrainingRecipe& recipe) {
            using File = typename MemberType<Member>::value_type;
            if (from.has(key)) member(recipe) = File(from.file(key));
          },
          [member](const TrainingRecipe& recipe) -> json {
            if (!member(recipe)) return nullptr;
            return fs::path(*member(recipe)).string();
          }};
}

RecipeField recipe_name() {
  return {"", "name", false,
          [](Section& from, TrainingRecipe& recipe) {
            recipe.name = from.text("name", recipe.manifest.stem().string());
            try {
              catalog::require_path_component(recipe.name, "name");  // runs/<name> by default
            } catch (const core::UsageError& error) {
              throw core::FileError(recipe.manifest, error.what());
            }
          },
          [](const TrainingRecipe& recipe) { return json(recipe.name); }};
}

RecipeField recipe_step() {
  return {"", "step", false,
          [](Section& from, TrainingRecipe& recipe) {
            recipe.step = from.named("step", "", training_step_from_name);  // no default
          },
          [](const TrainingRecipe& recipe) { return json(training_step_name(recipe.step)); }};
}

RecipeField catalogs() {
  return {"", "catalog", true,
          [](Section& from, TrainingRecipe& recipe) {
            for (const std::string& catalog : from.list("catalog"))
              recipe.data.catalogs.emplace_back(catalog);
          },
          [](const TrainingRecipe& recipe) {
            json catalogs = json::array();
            for (const fs::path& catalog : recipe.data.catalogs)
              catalogs.push_back(catalog.string());
            return catalogs;
          }};
}

// Names of the dataset manifest's sequence_lists stand for their sequences: read after `dataset`.
template <typename Member>
RecipeField sequences(const char* key, Member member) {
  return {"", key, false,
          [key, member](Section& from, TrainingRecipe& recipe) {
            member(recipe) = data::resolve_sequence_names(recipe.data.dataset, from.list(key));
          },
          [member](const TrainingRecipe& recipe) { return json(member(recipe)); }};
}

RecipeField crop() {
  return {"", "crop", false,
          [](Section& from, TrainingRecipe& recipe) {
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
          [](const TrainingRecipe& recipe) {
            return json::array({recipe.data.crop_width, recipe.data.crop_height});
          }};
}

// `mix: {DATASET: REPEAT, ...}`: whole repeats, at most 1000 (a dataset taken more often is a
// weighting the epoch cannot hold); 0 leaves the dataset out, so `--set mix.vkitti2=0` drops it.
RecipeField mixed_datasets() {
  return {"", "mix", false,
          [](Section& from, TrainingRecipe& recipe) {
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
          [](const TrainingRecipe& recipe) { return json(recipe.data.mixed_datasets); }};
}

// A map of RoSe options, or the name of a file of them; parsed here, once.
RecipeField network() {
  return {"", "network", false,
          [](Section& from, TrainingRecipe& recipe) {
            json network = from.raw("network");
            fs::path source = recipe.manifest;
            if (network.is_string()) {
              source = network_file(recipe.manifest, network.get<std::string>());
              network = extended_tree(source, network_file);
              if (!network.is_object())
                throw core::FileError(source, "must be a map of RoSe options");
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
          [](const TrainingRecipe& recipe) {
            return recipe.network ? model::to_json(*recipe.network) : json::object();
          }};
}

RecipeField occlusion_sides() {
  return {"augment", "occlusion_sides", false,
          [](Section& from, TrainingRecipe& recipe) {
            AugmentationOptions& a = recipe.data.augmentation;
            const Range sides = read_range(
                from, "occlusion_sides",
                Range{double(a.occlusion_min_side), double(a.occlusion_max_side)}, 1, 4096);
            a.occlusion_min_side = static_cast<int>(sides.low);
            a.occlusion_max_side = static_cast<int>(sides.high);
          },
          [](const TrainingRecipe& recipe) {
            const AugmentationOptions& a = recipe.data.augmentation;
            return json::array({a.occlusion_min_side, a.occlusion_max_side});
          }};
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
RecipeField smoothness_scale() {
  return {"loss", "smoothness_scale", false,
          [](Section& from, TrainingRecipe& recipe) {
            const std::string scale = from.text("smoothness_scale", "width");
            if (scale == "width")
              recipe.loss.smoothness_scale = 0.0;
            else if (scale == "raw")
              recipe.loss.smoothness_scale = 1.0;
            else if (scale == "released")
              recipe.loss.smoothness_scale = 0.05;
            else
              recipe.loss.smoothness_scale = from.positive("smoothness_scale", 1.0);
          },
          [](const TrainingRecipe& recipe) {
            return recipe.loss.smoothness_scale > 0 ? json(recipe.loss.smoothness_scale)
                                                    : json("width");
          }};
}

// Every key a recipe may hold, in the order they are read (a field may use one read before it).
const std::vector<RecipeField>& recipe_fields() {
  constexpr Resume kMayChange = Resume::kMayChange;
  static const std::vector<RecipeField> fields = {
      recipe_name(),
      recipe_step(),
      {"", "manifest", true, nullptr,
       [](const TrainingRecipe& recipe) { return json(recipe.manifest.string()); }},
      catalogs(),
      optional_text("", "dataset", ROSE_RECIPE_MEMBER(data.dataset)),
      optional_text("", "split", ROSE_RECIPE_MEMBER(data.split)),
      names("", "weathers", ROSE_RECIPE_MEMBER(data.weathers)),
      sequences("sequences", ROSE_RECIPE_MEMBER(data.sequences)),
      sequences("exclude_sequences", ROSE_RECIPE_MEMBER(data.exclude_sequences)),
      crop(),
      choice("", "rendition_depth", ROSE_RECIPE_MEMBER(data.ground_truth_depth_renditions_allowed),
             rendition_depth_from_name, rendition_depth_name, kMayChange),
      probability("", "clear_as_adverse_probability",
                  ROSE_RECIPE_MEMBER(data.clear_as_adverse_probability)),
      names("", "validation_split", ROSE_RECIPE_MEMBER(data.validation_splits), kMayChange),
      non_negative("", "validation_pairs", ROSE_RECIPE_MEMBER(data.validation_pairs), kMayChange),
      probability("", "validation_holdout", ROSE_RECIPE_MEMBER(data.validation_holdout)),
      mixed_datasets(),

      positive("", "steps", ROSE_RECIPE_MEMBER(schedule.steps), kMayChange),
      positive("", "batch_size", ROSE_RECIPE_MEMBER(schedule.batch_size)),
      positive("", "lr", ROSE_RECIPE_MEMBER(schedule.lr)),
      non_negative("", "weight_decay", ROSE_RECIPE_MEMBER(schedule.weight_decay)),
      probability("", "warmup_fraction", ROSE_RECIPE_MEMBER(schedule.warmup_fraction)),
      choice("", "anneal", ROSE_RECIPE_MEMBER(schedule.anneal), anneal_from_name, anneal_name),
      non_negative("", "schedule_extra_steps", ROSE_RECIPE_MEMBER(schedule.schedule_extra_steps)),
      non_negative("", "clip", ROSE_RECIPE_MEMBER(schedule.clip)),
      bounded("", "train_iterations", ROSE_RECIPE_MEMBER(schedule.train_iterations), 1,
              core::kMaxIterations),
      bounded("", "validation_iterations", ROSE_RECIPE_MEMBER(schedule.validation_iterations), 1,
              core::kMaxIterations, kMayChange),
      names("", "batch_statistics", ROSE_RECIPE_MEMBER(schedule.batch_statistics)),
      non_negative("", "afem_warmup_steps", ROSE_RECIPE_MEMBER(schedule.afem_warmup_steps)),

      positive("", "checkpoint_every", ROSE_RECIPE_MEMBER(checkpoint_every), kMayChange),
      non_negative("", "validate_every", ROSE_RECIPE_MEMBER(validate_every), kMayChange),
      positive("", "log_every", ROSE_RECIPE_MEMBER(log_every), kMayChange),
      bounded("", "threads", ROSE_RECIPE_MEMBER(threads), 0, core::kMaxThreads, kMayChange),
      positive("", "loader_threads", ROSE_RECIPE_MEMBER(loader_threads), kMayChange),
      choice(
          "", "device", ROSE_RECIPE_MEMBER(device), torchscript::device_request_from_name,
          [](const std::string& request) { return request; }, kMayChange),
      choice("", "precision", ROSE_RECIPE_MEMBER(precision), torchscript::precision_from_name,
             torchscript::precision_name, kMayChange),
      checked("", "seed", ROSE_RECIPE_MEMBER(seed),
              [](Section& from, const char* name, std::uint64_t value) {
                return from.number<std::uint64_t>(name, value);
              }),
      optional_file("init", ROSE_RECIPE_MEMBER(init)),
      optional_file("teacher", ROSE_RECIPE_MEMBER(teacher)),
      optional_file("foundation", ROSE_RECIPE_MEMBER(foundation)),
      network(),

      flag("augment", "color", ROSE_RECIPE_MEMBER(data.augmentation.color.enabled)),
      choice("augment", "color_target", ROSE_RECIPE_MEMBER(data.augmentation.color_target),
             jitter_target_from_name, jitter_target_name),
      // Factors of 0 to 10 (0: black, grey, ...), hue a fraction of the colour wheel either way.
      range("augment", "brightness", ROSE_RECIPE_MEMBER(data.augmentation.color.brightness), 0, 10),
      range("augment", "contrast", ROSE_RECIPE_MEMBER(data.augmentation.color.contrast), 0, 10),
      range("augment", "saturation", ROSE_RECIPE_MEMBER(data.augmentation.color.saturation), 0, 10),
      range("augment", "hue", ROSE_RECIPE_MEMBER(data.augmentation.color.hue), -0.5, 0.5),
      range("augment", "gamma", ROSE_RECIPE_MEMBER(data.augmentation.color.gamma), 0.01, 10),
      probability("augment", "color_probability",
                  ROSE_RECIPE_MEMBER(data.augmentation.color.operation_probability)),
      probability("augment", "vertical_flip",
                  ROSE_RECIPE_MEMBER(data.augmentation.vertical_flip_probability)),
      probability("augment", "grid_mask",
                  ROSE_RECIPE_MEMBER(data.augmentation.grid_mask_probability)),
      positive("augment", "grid_cell_size", ROSE_RECIPE_MEMBER(data.augmentation.grid_cell_size)),
      probability("augment", "grid_cell_fraction",
                  ROSE_RECIPE_MEMBER(data.augmentation.grid_cell_fraction)),
      probability("augment", "occlusion",
                  ROSE_RECIPE_MEMBER(data.augmentation.occlusion_probability)),
      occlusion_sides(),

      positive("loss", "gamma", ROSE_RECIPE_MEMBER(loss.gamma)),
      flag("loss", "adjust_gamma", ROSE_RECIPE_MEMBER(loss.adjust_gamma)),
      positive("loss", "max_disparity", ROSE_RECIPE_MEMBER(loss.max_disparity)),
      probability("loss", "alpha", ROSE_RECIPE_MEMBER(loss.photometric.alpha)),
      choice("loss", "ssim_window", ROSE_RECIPE_MEMBER(loss.photometric.window),
             ssim_window_from_name, ssim_window_name),
      choice("loss", "photometric_penalty", ROSE_RECIPE_MEMBER(loss.photometric.penalty),
             penalty_from_name, penalty_name),
      smoothness_scale(),
      non_negative("loss", "photometric_weight", ROSE_RECIPE_MEMBER(loss.photometric_weight)),
      non_negative("loss", "smoothness_weight", ROSE_RECIPE_MEMBER(loss.smoothness_weight)),
      non_negative("loss", "feature_weight", ROSE_RECIPE_MEMBER(loss.feature_weight)),
      non_negative("loss", "disparity_weight", ROSE_RECIPE_MEMBER(loss.disparity_weight)),
      choice("loss", "feature_distance", ROSE_RECIPE_MEMBER(loss.feature_distance),
             feature_distance_from_name, feature_distance_name),
      choice("loss", "consistency_penalty", ROSE_RECIPE_MEMBER(loss.consistency_penalty),
             penalty_from_name, penalty_name),
      choice("loss", "consistency_mean", ROSE_RECIPE_MEMBER(loss.consistency_mean),
             masked_mean_from_name, masked_mean_name),
      positive("loss", "tau", ROSE_RECIPE_MEMBER(loss.tau)),
      flag("loss", "photometric_on_adverse", ROSE_RECIPE_MEMBER(loss.photometric_on_adverse)),
      probability("loss", "min_valid_fraction", ROSE_RECIPE_MEMBER(loss.min_valid_fraction)),
      flag("loss", "student_sees_both", ROSE_RECIPE_MEMBER(loss.student_sees_both)),
      flag("loss", "distillation_range_mask", ROSE_RECIPE_MEMBER(loss.distillation_range_mask)),
      flag("loss", "every_iteration", ROSE_RECIPE_MEMBER(loss.self_supervise_every_iteration)),
      flag("loss", "imagenet_loss_images", ROSE_RECIPE_MEMBER(loss.imagenet_loss_images)),
      flag("loss", "smoothness_by_weight_sum", ROSE_RECIPE_MEMBER(loss.smoothness_by_weight_sum)),
      flag("loss", "bidirectional", ROSE_RECIPE_MEMBER(loss.bidirectional)),
      flag("loss", "upsampling_temperature", ROSE_RECIPE_MEMBER(loss.upsampling_temperature)),
      flag("loss", "separate_consistency_update",
           ROSE_RECIPE_MEMBER(loss.separate_consistency_update)),
      flag("loss", "consistency_ground_truth_mask",
           ROSE_RECIPE_MEMBER(loss.consistency_ground_truth_mask)),
  };
  return fields;
}

#undef ROSE_RECIPE_MEMBER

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
  for (const RecipeField& field : recipe_fields())
    if (!*field.section && field.read) field.read(top, recipe);
  for (const char* name : {"augment", "loss"}) {
    Section section = core::file_settings_reader(manifest, top.raw(name), name);
    for (const RecipeField& field : recipe_fields())
      if (std::string(field.section) == name && field.read) field.read(section, recipe);
    section.refuse_unread_keys();
  }
  top.refuse_unread_keys();
  if (for_running) require_what_the_step_needs(recipe);
  return recipe;
}

json TrainingRecipe::to_json() const {
  json resolved = json::object();
  for (const RecipeField& field : recipe_fields())
    (*field.section ? resolved[field.section] : resolved)[field.key] = field.write(*this);
  return resolved;
}

json training_identity(const json& resolved) {
  json identity = with_defaults(resolved, TrainingRecipe{}.to_json());
  for (const RecipeField& field : recipe_fields()) {
    if (!field.may_change_on_resume) continue;
    if (!*field.section)
      identity.erase(field.key);
    else if (identity.contains(field.section))
      identity[field.section].erase(field.key);
  }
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

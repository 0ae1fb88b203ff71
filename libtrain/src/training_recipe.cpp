#include "rose/train/training_recipe.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "rose/data/dataset_manifest.h"
#include "rose/data/error.h"
#include "rose/data/path_safety.h"
#include "rose/data/yaml_file.h"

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
    case TrainingStep::kPretrain: return "pretrain";
    case TrainingStep::kPhotometric: return "photometric";
    case TrainingStep::kSelf: return "self";
    case TrainingStep::kDistill: return "distill";
  }
  return "?";
}

namespace {

// The manifest as JSON whose scalars are the YAML text, so that a value from the file and one
// from --set are read by the same typed getters below.
json as_text_tree(const fs::path& path, const YAML::Node& node, const std::string& where) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return nullptr;
    case YAML::NodeType::Scalar: return node.Scalar();
    case YAML::NodeType::Sequence: {
      json list = json::array();
      for (const YAML::Node& item : node) list.push_back(as_text_tree(path, item, where));
      return list;
    }
    case YAML::NodeType::Map: {
      json map = json::object();
      for (const auto& entry : node) {
        const std::string key = data::yaml_key_text(path, entry.first, where);
        map[key] = as_text_tree(path, entry.second, where.empty() ? key : where + "." + key);
      }
      return map;
    }
  }
  return nullptr;
}

// Reads keys off one map and remembers which it read, so that anything left is reported.
class Section {
 public:
  Section(const fs::path& manifest, json& node, std::string where)
      : manifest_(manifest), node_(node), where_(std::move(where)) {
    if (node_.is_null()) node_ = json::object();
    if (!node_.is_object()) fail("", "must be a map of keys");
  }

  bool has(const std::string& key) {
    known_.insert(key);
    return node_.contains(key) && !node_[key].is_null();
  }
  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    if (!node_[key].is_string()) fail(key, "must be a single value");
    return node_[key].get<std::string>();
  }
  // A file name: not empty (`--set init=` names no file).
  std::string file(const std::string& key) {
    const std::string value = text(key, "");
    if (value.empty()) fail(key, "is empty; name a file, or leave the key out");
    return value;
  }
  // The whole of `value` as a T ("320abc" and "320.9" are no integers; "-1" no unsigned one).
  template <typename T>
  T parsed_number(const std::string& key, const std::string& value) {
    std::istringstream stream(value);
    T parsed{};
    if ((std::is_unsigned_v<T> && value.find('-') != std::string::npos) || !(stream >> parsed) ||
        !stream.eof())
      fail(key, "'" + value + "' is not " +
                    (std::is_integral_v<T> ? std::string(std::is_unsigned_v<T> ? "a whole number, 0 or more"
                                                                               : "a whole number")
                                           : std::string("a number")));
    return parsed;
  }
  template <typename T>
  T number(const std::string& key, T fallback) {
    if (!has(key)) return fallback;
    return parsed_number<T>(key, text(key, ""));
  }
  template <typename T>
  T positive(const std::string& key, T fallback) {
    const T value = number<T>(key, fallback);
    if (!(value > 0)) fail(key, "must be positive");
    return value;
  }
  template <typename T>
  T non_negative(const std::string& key, T fallback) {
    const T value = number<T>(key, fallback);
    if (value < 0) fail(key, "must not be negative");
    return value;
  }
  double probability(const std::string& key, double fallback) {
    const double value = number<double>(key, fallback);
    if (value < 0 || value > 1) fail(key, "must be a probability in [0, 1]");
    return value;
  }
  bool flag(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const std::string value = text(key, "");
    if (value == "true" || value == "yes" || value == "on" || value == "1") return true;
    if (value == "false" || value == "no" || value == "off" || value == "0") return false;
    fail(key, "'" + value + "' is not true or false");
  }
  // A list, or one comma-separated value ("night,fog" from --set).
  std::vector<std::string> list(const std::string& key) {
    std::vector<std::string> items;
    if (!has(key)) return items;
    const json& value = node_[key];
    const auto split = [&](const std::string& text) {
      std::stringstream stream(text);
      for (std::string item; std::getline(stream, item, ',');)
        if (!item.empty()) items.push_back(item);
    };
    if (value.is_string()) split(value.get<std::string>());
    else if (value.is_array())
      for (const json& item : value) {
        if (!item.is_string()) fail(key, "must be a list of values");
        split(item.get<std::string>());
      }
    else fail(key, "must be a list of values");
    return items;
  }
  // [low, high] within [least, most].
  Range range(const std::string& key, Range fallback, double least, double most) {
    const std::vector<std::string> bounds = list(key);
    if (bounds.empty()) return fallback;
    if (bounds.size() != 2) fail(key, "must be [low, high]");
    const Range range{parsed_number<double>(key, bounds[0]), parsed_number<double>(key, bounds[1])};
    if (range.high < range.low) fail(key, "low is above high");
    if (range.low < least || range.high > most) {
      std::ostringstream limits;
      limits << "must lie within [" << least << ", " << most << "]";
      fail(key, limits.str());
    }
    return range;
  }
  template <typename Parse>
  auto named(const std::string& key, const std::string& fallback, Parse parse) {
    const std::string value = text(key, fallback);
    try {
      return parse(value);
    } catch (const std::invalid_argument& error) {
      fail(key, error.what());
    }
  }
  json raw(const std::string& key) {
    known_.insert(key);
    return node_.contains(key) ? node_[key] : json(nullptr);
  }
  void require_all_known() {
    for (const auto& [key, value] : node_.items())
      if (!known_.count(key)) fail(key, "unknown key");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const std::string name = where_.empty() ? key : (key.empty() ? where_ : where_ + "." + key);
    throw data::FileError(manifest_, name.empty() ? "the recipe " + problem : name + ": " + problem);
  }

 private:
  const fs::path& manifest_;
  json& node_;
  std::string where_;
  std::set<std::string> known_;
};

void apply_override(const fs::path& manifest, json& tree, const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw data::UsageError("--set expects key=value, not '" + assignment + "'");
  const std::string path = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);
  json* node = &tree;
  std::stringstream parts(path);
  std::vector<std::string> keys;
  for (std::string key; std::getline(parts, key, '.');) keys.push_back(key);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    json& child = (*node)[keys[i]];
    if (child.is_null()) child = json::object();
    if (!child.is_object())
      throw data::FileError(manifest, "--set " + path + ": " + keys[i] + " is not a section");
    node = &child;
  }
  (*node)[keys.back()] = value;
}

// `network: small` names manifests/train/networks/small.yaml (or a file by path).
json read_network_file(const fs::path& manifest, const json& name) {
  const std::string text = name.get<std::string>();
  fs::path file = text;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    file = data::default_manifest_folder() / "train" / "networks" / (text + ".yaml");
  if (!fs::is_regular_file(file, ec))
    throw data::FileError(manifest, "network: no network file '" + text + "' (looked for " +
                                        file.string() + ")");
  json network = as_text_tree(file, data::load_yaml_file(file), "");
  if (!network.is_object()) throw data::FileError(file, "must be a map of RoSe options");
  return network;
}

json text_of(const fs::path& path) { return path.empty() ? json(nullptr) : json(path.string()); }

}  // namespace

TrainingRecipe load_training_recipe(const fs::path& manifest,
                                    const std::vector<std::string>& overrides) {
  json tree = as_text_tree(manifest, data::load_yaml_file(manifest), "");
  for (const std::string& assignment : overrides) apply_override(manifest, tree, assignment);

  TrainingRecipe recipe;
  recipe.manifest = manifest;
  Section top(manifest, tree, "");
  recipe.name = top.text("name", manifest.stem().string());
  try {
    data::require_path_component(recipe.name, "name");  // runs/<name> is its default folder
  } catch (const data::UsageError& error) {
    throw data::FileError(manifest, error.what());
  }
  recipe.step = top.named("step", "", training_step_from_name);

  DataRecipe& data = recipe.data;
  for (const std::string& catalog : top.list("catalog")) data.catalogs.emplace_back(catalog);
  if (top.has("dataset")) data.dataset = top.text("dataset", "");
  if (top.has("split")) data.split = top.text("split", "");
  data.weathers = top.list("weathers");
  data.sequences = data::resolve_sequence_names(data.dataset, top.list("sequences"));
  data.exclude_sequences = data::resolve_sequence_names(data.dataset, top.list("exclude_sequences"));
  const std::vector<std::string> crop = top.list("crop");
  if (!crop.empty()) {
    if (crop.size() != 2) top.fail("crop", "must be [width, height]");
    data.crop_width = top.parsed_number<int>("crop", crop[0]);
    data.crop_height = top.parsed_number<int>("crop", crop[1]);
    if (data.crop_width <= 0 || data.crop_height <= 0 || data.crop_width % 32 != 0 ||
        data.crop_height % 32 != 0)
      top.fail("crop", "width and height must be positive multiples of 32 (the network's stride)");
  }
  data.clear_as_adverse_probability =
      top.probability("clear_as_adverse_probability", data.clear_as_adverse_probability);
  data.validation_splits = top.list("validation_split");
  data.validation_pairs = top.non_negative("validation_pairs", data.validation_pairs);

  ScheduleRecipe& schedule = recipe.schedule;
  schedule.steps = top.positive("steps", schedule.steps);
  schedule.batch_size = top.positive("batch_size", schedule.batch_size);
  schedule.lr = top.positive("lr", schedule.lr);
  schedule.weight_decay = top.non_negative("weight_decay", schedule.weight_decay);
  schedule.warmup_fraction = top.probability("warmup_fraction", schedule.warmup_fraction);
  schedule.clip = top.non_negative("clip", schedule.clip);
  schedule.train_iterations = top.positive("train_iterations", schedule.train_iterations);
  schedule.validation_iterations =
      top.positive("validation_iterations", schedule.validation_iterations);
  if (top.has("batch_statistics")) schedule.batch_statistics = top.list("batch_statistics");
  schedule.afem_warmup_steps = top.non_negative("afem_warmup_steps", schedule.afem_warmup_steps);

  recipe.checkpoint_every = top.positive("checkpoint_every", recipe.checkpoint_every);
  recipe.validate_every = top.non_negative("validate_every", recipe.validate_every);
  recipe.log_every = top.positive("log_every", recipe.log_every);
  recipe.threads = top.non_negative("threads", recipe.threads);
  recipe.loader_threads = top.positive("loader_threads", recipe.loader_threads);
  recipe.seed = top.number<std::uint64_t>("seed", recipe.seed);
  if (top.has("init")) recipe.init = fs::path(top.file("init"));
  if (top.has("teacher")) recipe.teacher = fs::path(top.file("teacher"));
  if (top.has("foundation")) recipe.foundation = top.file("foundation");
  recipe.network = top.raw("network");
  if (recipe.network.is_string()) recipe.network = read_network_file(manifest, recipe.network);
  if (recipe.network.is_null()) recipe.network = json::object();
  if (!recipe.network.is_object())
    top.fail("network", "must be a map of RoSe options or the name of a file in "
                        "manifests/train/networks");

  json augment_node = top.raw("augment");
  Section augment(manifest, augment_node, "augment");
  AugmentationOptions& a = data.augmentation;
  a.color.enabled = augment.flag("color", a.color.enabled);
  a.color_target = augment.named("color_target", "adverse", jitter_target_from_name);
  // Factors of 0 to 10 (0: black, grey, ...), hue a fraction of the colour wheel either way.
  a.color.brightness = augment.range("brightness", a.color.brightness, 0, 10);
  a.color.contrast = augment.range("contrast", a.color.contrast, 0, 10);
  a.color.saturation = augment.range("saturation", a.color.saturation, 0, 10);
  a.color.hue = augment.range("hue", a.color.hue, -0.5, 0.5);
  a.color.gamma = augment.range("gamma", a.color.gamma, 0.01, 10);
  a.color.operation_probability = augment.probability("color_probability", a.color.operation_probability);
  a.vertical_flip_probability = augment.probability("vertical_flip", a.vertical_flip_probability);
  a.grid_mask_probability = augment.probability("grid_mask", a.grid_mask_probability);
  a.grid_cell_size = augment.positive("grid_cell_size", a.grid_cell_size);
  a.grid_cell_fraction = augment.probability("grid_cell_fraction", a.grid_cell_fraction);
  a.occlusion_probability = augment.probability("occlusion", a.occlusion_probability);
  const Range sides = augment.range("occlusion_sides", Range{double(a.occlusion_min_side),
                                                            double(a.occlusion_max_side)},
                                     1, 4096);
  a.occlusion_min_side = static_cast<int>(sides.low);
  a.occlusion_max_side = static_cast<int>(sides.high);
  augment.require_all_known();

  json loss_node = top.raw("loss");
  Section losses(manifest, loss_node, "loss");
  LossRecipe& l = recipe.loss;
  l.gamma = losses.positive("gamma", l.gamma);
  l.adjust_gamma = losses.flag("adjust_gamma", l.adjust_gamma);
  l.max_disparity = losses.positive("max_disparity", l.max_disparity);
  l.photometric.alpha = losses.probability("alpha", l.photometric.alpha);
  l.photometric.window = losses.named("ssim_window", "box3", ssim_window_from_name);
  l.photometric.penalty = losses.named("photometric_penalty", "l1", penalty_from_name);
  if (losses.text("smoothness_scale", "width") == "width") l.smoothness_scale = 0.0;
  else l.smoothness_scale = losses.positive("smoothness_scale", 1.0);
  l.photometric_weight = losses.non_negative("photometric_weight", l.photometric_weight);
  l.smoothness_weight = losses.non_negative("smoothness_weight", l.smoothness_weight);
  l.feature_weight = losses.non_negative("feature_weight", l.feature_weight);
  l.disparity_weight = losses.non_negative("disparity_weight", l.disparity_weight);
  l.feature_distance = losses.named("feature_distance", "cosine", feature_distance_from_name);
  l.consistency_penalty = losses.named("consistency_penalty", "l1", penalty_from_name);
  l.tau = losses.positive("tau", l.tau);
  l.photometric_on_adverse = losses.flag("photometric_on_adverse", l.photometric_on_adverse);
  l.min_valid_fraction = losses.probability("min_valid_fraction", l.min_valid_fraction);
  l.student_sees_both = losses.flag("student_sees_both", l.student_sees_both);
  l.self_supervise_every_iteration =
      losses.flag("every_iteration", l.self_supervise_every_iteration);
  l.imagenet_loss_images = losses.flag("imagenet_loss_images", l.imagenet_loss_images);
  l.smoothness_by_weight_sum = losses.flag("smoothness_by_weight_sum", l.smoothness_by_weight_sum);
  l.bidirectional = losses.flag("bidirectional", l.bidirectional);
  l.upsampling_temperature = losses.flag("upsampling_temperature", l.upsampling_temperature);
  l.separate_consistency_update =
      losses.flag("separate_consistency_update", l.separate_consistency_update);
  l.consistency_ground_truth_mask =
      losses.flag("consistency_ground_truth_mask", l.consistency_ground_truth_mask);
  losses.require_all_known();
  top.require_all_known();

  if (data.catalogs.empty())
    throw data::FileError(manifest, "catalog: no catalog to train on (give --set catalog=PATH)");
  const bool adverse = recipe.step != TrainingStep::kPretrain;
  if (adverse && data.weathers.empty())
    throw data::FileError(manifest, "weathers: the " + training_step_name(recipe.step) +
                                        " step needs adverse weathers to draw from");
  if (!adverse && !data.weathers.empty())
    throw data::FileError(manifest, "weathers: the pretrain step trains on clear pairs only");
  if (recipe.step == TrainingStep::kDistill && !recipe.teacher)
    throw data::FileError(manifest, "teacher: the distill step needs the step-1 checkpoint "
                                    "(give --set teacher=CKPT)");
  if (recipe.step != TrainingStep::kSelf && schedule.afem_warmup_steps > 0)
    throw data::FileError(manifest, "afem_warmup_steps: only step 1 (step: self) warms AFEM up");
  if (recipe.step != TrainingStep::kDistill && recipe.teacher)
    throw data::FileError(manifest, "teacher: only the distill step has a teacher");
  return recipe;
}

json TrainingRecipe::to_json() const {
  json catalogs = json::array();
  for (const fs::path& catalog : data.catalogs) catalogs.push_back(catalog.string());
  const AugmentationOptions& a = data.augmentation;
  const auto range = [](const Range& r) { return json::array({r.low, r.high}); };
  return {
      {"name", name},
      {"manifest", manifest.string()},
      {"step", training_step_name(step)},
      {"catalog", catalogs},
      {"dataset", data.dataset ? json(*data.dataset) : json(nullptr)},
      {"split", data.split ? json(*data.split) : json(nullptr)},
      {"weathers", data.weathers},
      {"sequences", data.sequences},
      {"exclude_sequences", data.exclude_sequences},
      {"crop", {data.crop_width, data.crop_height}},
      {"clear_as_adverse_probability", data.clear_as_adverse_probability},
      {"validation_split", data.validation_splits},
      {"validation_pairs", data.validation_pairs},
      {"steps", schedule.steps},
      {"batch_size", schedule.batch_size},
      {"lr", schedule.lr},
      {"weight_decay", schedule.weight_decay},
      {"warmup_fraction", schedule.warmup_fraction},
      {"clip", schedule.clip},
      {"train_iterations", schedule.train_iterations},
      {"validation_iterations", schedule.validation_iterations},
      {"batch_statistics", schedule.batch_statistics},
      {"afem_warmup_steps", schedule.afem_warmup_steps},
      {"checkpoint_every", checkpoint_every},
      {"validate_every", validate_every},
      {"log_every", log_every},
      {"threads", threads},
      {"loader_threads", loader_threads},
      {"seed", seed},
      {"init", init ? text_of(*init) : json(nullptr)},
      {"teacher", teacher ? text_of(*teacher) : json(nullptr)},
      {"foundation", foundation ? json(*foundation) : json(nullptr)},
      {"network", network},
      {"augment",
       {{"color", a.color.enabled},
        {"color_target", jitter_target_name(a.color_target)},
        {"brightness", range(a.color.brightness)},
        {"contrast", range(a.color.contrast)},
        {"saturation", range(a.color.saturation)},
        {"hue", range(a.color.hue)},
        {"gamma", range(a.color.gamma)},
        {"color_probability", a.color.operation_probability},
        {"vertical_flip", a.vertical_flip_probability},
        {"grid_mask", a.grid_mask_probability},
        {"grid_cell_size", a.grid_cell_size},
        {"grid_cell_fraction", a.grid_cell_fraction},
        {"occlusion", a.occlusion_probability},
        {"occlusion_sides", {a.occlusion_min_side, a.occlusion_max_side}}}},
      {"loss",
       {{"gamma", loss.gamma},
        {"adjust_gamma", loss.adjust_gamma},
        {"max_disparity", loss.max_disparity},
        {"alpha", loss.photometric.alpha},
        {"ssim_window", ssim_window_name(loss.photometric.window)},
        {"photometric_penalty", penalty_name(loss.photometric.penalty)},
        {"smoothness_scale", loss.smoothness_scale > 0 ? json(loss.smoothness_scale) : json("width")},
        {"photometric_weight", loss.photometric_weight},
        {"smoothness_weight", loss.smoothness_weight},
        {"feature_weight", loss.feature_weight},
        {"disparity_weight", loss.disparity_weight},
        {"feature_distance", feature_distance_name(loss.feature_distance)},
        {"consistency_penalty", penalty_name(loss.consistency_penalty)},
        {"tau", loss.tau},
        {"photometric_on_adverse", loss.photometric_on_adverse},
        {"min_valid_fraction", loss.min_valid_fraction},
        {"student_sees_both", loss.student_sees_both},
        {"every_iteration", loss.self_supervise_every_iteration},
        {"imagenet_loss_images", loss.imagenet_loss_images},
        {"smoothness_by_weight_sum", loss.smoothness_by_weight_sum},
        {"bidirectional", loss.bidirectional},
        {"upsampling_temperature", loss.upsampling_temperature},
        {"separate_consistency_update", loss.separate_consistency_update},
        {"consistency_ground_truth_mask", loss.consistency_ground_truth_mask}}}};
}

}  // namespace rose::train

#include "rose/train/training_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "rose/catalog/indexed_sample.h"
#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/image_io.h"
#include "rose/data/sample_inspection.h"
#include "rose/train/epoch_sampler.h"
#include "rose/train/validation_holdout.h"

namespace rose::train {

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

cv::Mat to_unit_float(const cv::Mat& rgb8) {
  cv::Mat result;
  rgb8.convertTo(result, CV_32FC3, 1.0 / 255.0);
  return result;
}

torch::Tensor image_tensor(const cv::Mat& image) {
  const cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  return torch::from_blob(const_cast<float*>(contiguous.ptr<float>()),
                          {contiguous.rows, contiguous.cols, contiguous.channels()}, torch::kFloat)
      .permute({2, 0, 1})
      .clone();
}

// An image or map grown to at least width x height by rows added at the top and columns at the
// right, as the released transforms pad a crop larger than the image: images repeat their edge,
// a disparity map is unknown (NaN) there.
cv::Mat padded_to(const cv::Mat& image, int width, int height) {
  const int top = std::max(0, height - image.rows), right = std::max(0, width - image.cols);
  if (top == 0 && right == 0) return image;
  cv::Mat grown;
  if (image.type() == CV_32FC1)
    cv::copyMakeBorder(image, grown, top, 0, 0, right, cv::BORDER_CONSTANT,
                       cv::Scalar::all(std::numeric_limits<double>::quiet_NaN()));
  else
    cv::copyMakeBorder(image, grown, top, 0, 0, right, cv::BORDER_REPLICATE);
  return grown;
}

torch::Tensor stack_defined(const std::vector<TrainingExample>& examples,
                            torch::Tensor TrainingExample::*member) {
  std::vector<torch::Tensor> parts;
  for (const TrainingExample& example : examples)
    if ((example.*member).defined()) parts.push_back(example.*member);
  if (parts.empty()) return {};
  TORCH_CHECK(parts.size() == examples.size(), "a batch mixes examples with and without a map");
  return torch::stack(parts);
}

}  // namespace

TrainingBatch collate(const std::vector<TrainingExample>& examples) {
  TrainingBatch batch;
  batch.clear_left = stack_defined(examples, &TrainingExample::clear_left);
  batch.clear_right = stack_defined(examples, &TrainingExample::clear_right);
  batch.adverse_left = stack_defined(examples, &TrainingExample::adverse_left);
  batch.adverse_right = stack_defined(examples, &TrainingExample::adverse_right);
  batch.plain_clear_left = stack_defined(examples, &TrainingExample::plain_clear_left);
  batch.plain_clear_right = stack_defined(examples, &TrainingExample::plain_clear_right);
  batch.plain_adverse_left = stack_defined(examples, &TrainingExample::plain_adverse_left);
  batch.plain_adverse_right = stack_defined(examples, &TrainingExample::plain_adverse_right);
  batch.disparity = stack_defined(examples, &TrainingExample::disparity);
  batch.disparity_valid = stack_defined(examples, &TrainingExample::disparity_valid);
  for (const TrainingExample& example : examples) batch.weathers.push_back(example.weather);
  return batch;
}

TrainingBatch to_device(TrainingBatch batch, const torch::Device& device) {
  if (device.is_cpu()) return batch;
  for (torch::Tensor* tensor :
       {&batch.clear_left, &batch.clear_right, &batch.adverse_left, &batch.adverse_right,
        &batch.plain_clear_left, &batch.plain_clear_right, &batch.plain_adverse_left,
        &batch.plain_adverse_right, &batch.disparity, &batch.disparity_valid})
    if (tensor->defined()) *tensor = tensor->to(device);
  return batch;
}

TrainingSelection training_selection(const TrainingRecipe& recipe) {
  TrainingSelection selection;
  selection.dataset = recipe.data.dataset;
  selection.split = recipe.data.split;
  selection.sequences = recipe.data.sequences;
  selection.exclude_sequences = recipe.data.exclude_sequences;
  selection.weathers = recipe.data.weathers;
  selection.validation_holdout = recipe.data.validation_holdout;
  selection.mixed_datasets = recipe.data.mixed_datasets;
  selection.needs_ground_truth =
      recipe.step == TrainingStep::kPretrain ||
      (recipe.step == TrainingStep::kSelf && recipe.loss.consistency_ground_truth_mask);
  return selection;
}

ExampleOptions example_options(const TrainingRecipe& recipe) {
  ExampleOptions options;
  options.crop_width = recipe.data.crop_width;
  options.crop_height = recipe.data.crop_height;
  options.augmentation = recipe.data.augmentation;
  options.clear_as_adverse_probability = recipe.data.clear_as_adverse_probability;
  return options;
}

TrainingSet::TrainingSet(catalog::Catalog& catalog, const TrainingSelection& selection)
    : catalog_path_(catalog.path()),
      needs_ground_truth_(selection.needs_ground_truth),
      has_weathers_(!selection.weathers.empty()) {
  std::vector<catalog::CatalogSample> rows = catalog.samples(
      {selection.dataset, selection.split, std::string("clear"), selection.sequences});
  const std::set<std::string> wanted(selection.weathers.begin(), selection.weathers.end());
  // The entries of `weathers` a rendition answers: its weather ("night": all of that weather's
  // renditions) and its split label ("syn-night-turbo": one network's); both may be asked for.
  const auto asked_as = [&](const catalog::RenditionRecord& record) {
    std::vector<std::string> entries;
    for (const std::string& name : {record.weather, record.split_label})
      if (wanted.count(name)) entries.push_back(name);
    return entries;
  };
  std::map<std::int64_t, std::vector<catalog::RenditionRecord>> renditions;
  if (has_weathers_)
    for (catalog::RenditionRecord& record : catalog::RenditionStore(catalog).all())
      if (record.status == catalog::RenditionStatus::kDone && !asked_as(record).empty())
        renditions[record.sample_id].push_back(std::move(record));

  for (const std::string& weather : selection.weathers) per_weather_[weather] = 0;
  std::size_t without_truth = 0;
  const std::vector<std::string>& excluded = selection.exclude_sequences;
  // A mixed dataset's samples are the mix's, never the selection's too.
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [&](const catalog::CatalogSample& row) {
                              return std::find(excluded.begin(), excluded.end(),
                                               row.sample.sequence) != excluded.end() ||
                                     selection.mixed_datasets.count(row.sample.dataset) > 0;
                            }),
             rows.end());
  std::size_t held_out = 0;
  for (catalog::CatalogSample& row : rows) {
    if (held_out_for_validation(row.sample, selection.validation_holdout)) {
      ++held_out;
      continue;
    }
    if (selection.needs_ground_truth && !data::has_ground_truth(row.sample.files)) {
      ++without_truth;
      continue;
    }
    Entry entry{std::move(row), {}};
    if (has_weathers_) {
      for (catalog::RenditionRecord& record : renditions[entry.row.sample.id])
        if (catalog::made_from_current_files(record.sample_fingerprint, entry.row))
          entry.renditions.push_back(std::move(record));
      if (entry.renditions.empty()) continue;  // no adverse copy of this sample yet
      std::set<std::string> answered;
      for (const catalog::RenditionRecord& record : entry.renditions)
        for (const std::string& name : asked_as(record)) answered.insert(name);
      for (const std::string& name : answered) ++per_weather_[name];
    }
    if (!adapters_.count(entry.row.sample.dataset))
      adapters_[entry.row.sample.dataset] = data::make_dataset_adapter(entry.row.sample.dataset);
    entries_.push_back(std::move(entry));
  }

  const std::string where =
      (selection.dataset ? " dataset " + *selection.dataset : std::string()) +
      (selection.split ? " split " + *selection.split : std::string()) +
      (selection.sequences.empty()
           ? std::string()
           : " in the " + std::to_string(selection.sequences.size()) + " sequences selected") +
      (selection.exclude_sequences.empty()
           ? std::string()
           : " outside the " + std::to_string(selection.exclude_sequences.size()) +
                 " sequences excluded");
  if (rows.empty())
    throw core::FileError(catalog_path_, "no clear samples to train on in" +
                                             (where.empty() ? std::string(" the catalog") : where));
  std::vector<std::string> missing;
  for (const auto& [weather, count] : per_weather_)
    if (count == 0) missing.push_back(weather);
  if (!missing.empty())
    throw core::FileError(
        catalog_path_,
        "no finished renditions of " + join(missing) + " for the selected samples" + where +
            "; run rose-synth run for them first (rose-synth status lists what there is)");
  if (entries_.empty() && held_out == rows.size())
    throw core::FileError(catalog_path_,
                          "every selected sample is held out for validation "
                          "(validation_holdout)");
  if (entries_.empty())
    throw core::FileError(
        catalog_path_, without_truth > 0 ? "none of the selected samples has ground truth, which "
                                           "this training step needs"
                                         : "no sample has renditions of the requested weathers");
  if (selection.adds_mixed_datasets) add_mixed_datasets(catalog, selection);
}

void TrainingSet::add_mixed_datasets(catalog::Catalog& catalog,
                                     const TrainingSelection& selection) {
  for (const auto& [dataset, repeat] : selection.mixed_datasets) {
    if (repeat <= 0) continue;
    std::vector<catalog::CatalogSample> rows = catalog.samples({dataset, {}, {}, {}});
    const std::size_t indexed = rows.size();
    // The validation holdout is by sample identity, mixed samples' too: a validation over every
    // dataset never scores a frame the mix trains on.
    rows.erase(std::remove_if(rows.begin(), rows.end(),
                              [&](const catalog::CatalogSample& row) {
                                return held_out_for_validation(row.sample,
                                                               selection.validation_holdout) ||
                                       (selection.needs_ground_truth &&
                                        !data::has_ground_truth(row.sample.files));
                              }),
               rows.end());
    if (rows.empty())
      throw core::FileError(
          catalog_path_,
          "mix: the recipe adds " + dataset + " " + std::to_string(repeat) +
              " times, and the catalog " +
              (indexed == 0
                   ? "has no " + dataset + " samples: index them into it (rose-synth index --db " +
                         catalog_path_.string() + " --dataset " + dataset + " --root DIR)"
                   : "leaves none of its " + std::to_string(indexed) + " " + dataset +
                         " samples to train on (held out for validation, or without the "
                         "ground truth this step needs)") +
              ", or train without it (--set mix." + dataset + "=0)");
    if (!adapters_.count(dataset)) adapters_[dataset] = data::make_dataset_adapter(dataset);
    for (int copy = 0; copy < repeat; ++copy)
      for (const catalog::CatalogSample& row : rows) entries_.push_back(Entry{row, {}, true, copy});
    mixed_[dataset] = rows.size() * static_cast<std::size_t>(repeat);
  }
}

TrainingSet::~TrainingSet() = default;

namespace {

bool made_with_ground_truth_depth(const catalog::RenditionRecord& record) {
  return record.depth_source == "gt" && record.translator != "torchscript";
}

}  // namespace

std::size_t TrainingSet::ground_truth_depth_renditions() const {
  std::size_t count = 0;
  for (const Entry& entry : entries_)
    count += std::count_if(entry.renditions.begin(), entry.renditions.end(),
                           made_with_ground_truth_depth);
  return count;
}

fs::path TrainingSet::ground_truth_depth_example() const {
  for (const Entry& entry : entries_)
    for (const catalog::RenditionRecord& record : entry.renditions)
      if (made_with_ground_truth_depth(record))
        return fs::path(record.output_root) / record.left_path;
  return {};
}

std::size_t TrainingSet::renditions() const {
  std::size_t count = 0;
  for (const Entry& entry : entries_) count += entry.renditions.size();
  return count;
}

std::size_t TrainingSet::sample_count() const {
  std::set<std::int64_t> samples;
  for (const Entry& entry : entries_) samples.insert(entry.row.sample.id);
  return samples.size();
}

std::set<std::uint64_t> TrainingSet::identities_by(
    const std::function<std::uint64_t(const catalog::CatalogSample&)>& identity_of) const {
  std::set<std::int64_t> done;
  std::set<std::uint64_t> identities;
  for (const Entry& entry : entries_) {
    if (!done.insert(entry.row.sample.id).second) continue;
    try {
      identities.insert(identity_of(entry.row));
    } catch (const core::FileError&) {
    }
  }
  return identities;
}

std::set<std::uint64_t> TrainingSet::frame_identities() const {
  return identities_by(
      [](const catalog::CatalogSample& row) { return catalog::frame_identity(row); });
}

std::set<std::uint64_t> TrainingSet::file_head_identities() const {
  return identities_by([](const catalog::CatalogSample& row) {
    return data::file_head_identity(row.root, row.sample);
  });
}

cv::Size TrainingSet::smallest_size() const {
  cv::Size smallest(INT32_MAX, INT32_MAX);
  for (const Entry& entry : entries_) {
    smallest.width = std::min(smallest.width, entry.row.sample.width);
    smallest.height = std::min(smallest.height, entry.row.sample.height);
  }
  return smallest;
}

const data::DatasetAdapter& TrainingSet::adapter_for(const std::string& name) const {
  auto found = adapters_.find(name);
  if (found == adapters_.end())
    throw core::FileError(catalog_path_, "no adapter loaded for dataset " + name);
  return *found->second;
}

TrainingExample TrainingSet::load(std::size_t index, std::size_t epoch, std::uint64_t seed,
                                  const ExampleOptions& options) const {
  const Entry& entry = entries_.at(index);
  const data::StereoSample& sample = entry.row.sample;
  // A mixed sample's repeats each draw their own crop and augmentation; the first draws as any.
  std::uint64_t example_seed = mix_seed(mix_seed(seed, epoch), data::sample_identity(sample));
  if (entry.copy > 0) example_seed = mix_seed(example_seed, static_cast<std::uint64_t>(entry.copy));
  std::mt19937_64 generator(example_seed);

  const data::DatasetAdapter& adapter = adapter_for(sample.dataset);
  // An example holds the disparity alone: a KITTI 2015 frame's noc and object maps stay unread.
  const data::StereoFrame frame =
      catalog::load_indexed_sample(adapter, entry.row, catalog::TruthMaps::kDisparity);
  const fs::path left_file = entry.row.root / sample.files.left;
  const int width = options.crop_width, height = options.crop_height;
  if (needs_ground_truth_ && frame.disparity.empty())
    throw core::FileError(left_file, "the sample has no ground truth disparity");
  // A crop larger than the frame takes it padded (padded_to); every view and map alike.
  const auto fitted = [&](const cv::Mat& image) { return padded_to(image, width, height); };
  const cv::Mat left = fitted(frame.left), right = fitted(frame.right);

  // Draws in a fixed order: crop, weather, flip, then the augmentations.
  const cv::Rect crop(std::uniform_int_distribution<int>(0, left.cols - width)(generator),
                      std::uniform_int_distribution<int>(0, left.rows - height)(generator), width,
                      height);
  cv::Mat clear_left = to_unit_float(left(crop)), clear_right = to_unit_float(right(crop));
  cv::Mat adverse_left, adverse_right;
  std::string weather = "clear";
  if (has_weathers_ && entry.mixed) {
    adverse_left = clear_left.clone();
    adverse_right = clear_right.clone();
    weather = sample.weather;
  } else if (has_weathers_) {
    const bool use_clear = std::bernoulli_distribution(
        std::clamp(options.clear_as_adverse_probability, 0.0, 1.0))(generator);
    const catalog::RenditionRecord& rendition =
        entry.renditions[std::uniform_int_distribution<std::size_t>(
            0, entry.renditions.size() - 1)(generator)];
    if (use_clear) {
      adverse_left = clear_left.clone();
      adverse_right = clear_right.clone();
    } else {
      const fs::path root(rendition.output_root);
      const cv::Mat rendered_left = data::read_image(root / rendition.left_path);
      const cv::Mat rendered_right = data::read_image(root / rendition.right_path);
      for (const auto& [image, path] : {std::pair{&rendered_left, rendition.left_path},
                                        std::pair{&rendered_right, rendition.right_path}})
        if (image->size() != frame.left.size())
          throw core::FileError(root / path, "the rendition is not the size of its sample (" +
                                                 std::to_string(frame.left.cols) + "x" +
                                                 std::to_string(frame.left.rows) + ")");
      adverse_left = to_unit_float(fitted(rendered_left)(crop));
      adverse_right = to_unit_float(fitted(rendered_right)(crop));
      weather = rendition.weather;
    }
  }
  cv::Mat1f disparity;
  if (!frame.disparity.empty()) disparity = fitted(frame.disparity)(crop).clone();

  const AugmentationOptions& augment = options.augmentation;
  if (std::bernoulli_distribution(augment.vertical_flip_probability)(generator)) {
    for (cv::Mat* image : {&clear_left, &clear_right, &adverse_left, &adverse_right})
      if (!image->empty()) cv::flip(*image, *image, 0);
    if (!disparity.empty()) cv::flip(disparity, disparity, 0);
  }
  const cv::Mat plain_clear_left = clear_left.clone(), plain_clear_right = clear_right.clone();
  const cv::Mat plain_adverse_left = adverse_left.clone(),
                plain_adverse_right = adverse_right.clone();
  // The copies the network being trained sees get the augmentations; with no adverse copy (the
  // supervised step) that is the clear pair.
  const bool augment_clear = !has_weathers_ || augment.color_target != JitterTarget::kAdverse;
  const bool augment_adverse = has_weathers_ && augment.color_target != JitterTarget::kClear;
  std::vector<cv::Mat*> jittered;
  if (augment_adverse) jittered.insert(jittered.end(), {&adverse_left, &adverse_right});
  if (augment_clear) jittered.insert(jittered.end(), {&clear_left, &clear_right});
  if (augment.color.enabled)
    for (cv::Mat* image : jittered) jitter_colors(*image, augment.color, generator);
  cv::Mat& masked_left = has_weathers_ ? adverse_left : clear_left;
  cv::Mat& occluded_right = has_weathers_ ? adverse_right : clear_right;
  if (std::bernoulli_distribution(augment.grid_mask_probability)(generator))
    mask_grid_cells(masked_left, augment.grid_cell_size, augment.grid_cell_fraction, generator);
  if (std::bernoulli_distribution(augment.occlusion_probability)(generator))
    occlude_box(occluded_right, augment.occlusion_min_side, augment.occlusion_max_side, generator);

  TrainingExample example;
  example.clear_left = image_tensor(clear_left);
  example.clear_right = image_tensor(clear_right);
  example.plain_clear_left = image_tensor(plain_clear_left);
  example.plain_clear_right = image_tensor(plain_clear_right);
  if (has_weathers_) {
    example.adverse_left = image_tensor(adverse_left);
    example.adverse_right = image_tensor(adverse_right);
    example.plain_adverse_left = image_tensor(plain_adverse_left);
    example.plain_adverse_right = image_tensor(plain_adverse_right);
  }
  if (!disparity.empty()) {
    cv::Mat1f known = disparity.clone();
    cv::Mat1f valid(known.size(), 0.0f);
    for (int y = 0; y < known.rows; ++y)
      for (int x = 0; x < known.cols; ++x) {
        const bool is_known = std::isfinite(known(y, x));
        valid(y, x) = is_known ? 1.0f : 0.0f;
        if (!is_known) known(y, x) = 0.0f;
      }
    example.disparity = torch::from_blob(known.ptr<float>(), {1, known.rows, known.cols}).clone();
    example.disparity_valid =
        torch::from_blob(valid.ptr<float>(), {1, valid.rows, valid.cols}).clone();
  }
  example.weather = weather;
  return example;
}

}  // namespace rose::train

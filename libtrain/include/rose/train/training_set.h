#pragma once

// The training examples of a catalog: each clear sample with ground truth where it has some, and
// one adverse rendition of the same sample drawn per epoch from the weathers asked for. An example
// is cropped, flipped and augmented with draws seeded by (seed, epoch, sample identity), so it is
// the same whatever the threads, the ranks or the order of loading.

#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/rendition_store.h"
#include "rose/data/dataset_adapter.h"
#include "rose/train/augmentation.h"
#include "rose/train/training_recipe.h"

namespace rose::train {

struct TrainingSelection {
  std::optional<std::string> dataset;  // adapter name; any when unset
  std::optional<std::string> split;    // any when unset
  // Adverse renditions to draw from, each a weather ("night": all its renditions) or a split label
  // ("syn-night-turbo": one network's, "syn-fog-s5": one severity's); none: clear pairs only.
  std::vector<std::string> weathers;
  bool needs_ground_truth = false;             // keep only samples with a disparity map
  std::vector<std::string> sequences;          // only samples of these sequences; empty: any
  std::vector<std::string> exclude_sequences;  // never samples of these
  double validation_holdout = 0.0;  // the share of samples validation takes (validation_holdout.h)
  // Datasets added to every epoch, each sample `repeat` times, its own pair as the adverse input
  // (DataRecipe::mixed_datasets): any split, weather or sequence; the validation holdout applies.
  std::map<std::string, int> mixed_datasets;
  // Whether this catalog gives the mix (a recipe's first catalog does; later ones leave the mixed
  // datasets out and add nothing, so a mix counts once however many catalogs hold it).
  bool adds_mixed_datasets = true;
};

struct ExampleOptions {
  int crop_width = 320, crop_height = 96;
  AugmentationOptions augmentation;
  // Probability that an example's adverse copy is its clear pair (the released step 1 draws clear
  // among the weathers; the paper's distillation trains the student on mixed pairs).
  double clear_as_adverse_probability = 0.0;
};

// One example; images [3, H, W] RGB in [0, 1], maps [1, H, W].
struct TrainingExample {
  // What the network is fed: augmented (colour jitter, grid mask, occlusion) where the recipe says.
  torch::Tensor clear_left, clear_right;
  torch::Tensor adverse_left, adverse_right;  // undefined when no weather was asked for
  // The same copies before any augmentation but the crop and flip: what the photometric losses
  // compare. Jitter is drawn per view, so the augmented views disagree at the true disparity.
  torch::Tensor plain_clear_left, plain_clear_right;
  torch::Tensor plain_adverse_left, plain_adverse_right;
  torch::Tensor disparity;        // 0 where unknown; undefined without ground truth
  torch::Tensor disparity_valid;  // 1 where the disparity is known
  std::string weather;            // of the adverse copy ("clear" when it is the clear pair)
};

struct TrainingBatch {
  torch::Tensor clear_left, clear_right, adverse_left, adverse_right, disparity, disparity_valid;
  torch::Tensor plain_clear_left, plain_clear_right, plain_adverse_left, plain_adverse_right;
  std::vector<std::string> weathers;
  std::size_t size() const { return weathers.size(); }
};
TrainingBatch collate(const std::vector<TrainingExample>& examples);
// The batch's tensors on `device` (the CPU's stay as they are).
TrainingBatch to_device(TrainingBatch batch, const torch::Device& device);

// What a recipe selects and how its examples are cut and augmented. The selection needs ground
// truth where the step does (pre-training; step 1 with loss.consistency_ground_truth_mask).
TrainingSelection training_selection(const TrainingRecipe& recipe);
ExampleOptions example_options(const TrainingRecipe& recipe);

class TrainingSet {
 public:
  // Reads the samples and their current, finished renditions. Throws FileError naming the catalog
  // when the selection is empty, when a requested weather has no renditions, or (with
  // needs_ground_truth) when no selected sample has ground truth.
  TrainingSet(catalog::Catalog& catalog, const TrainingSelection& selection);
  ~TrainingSet();

  std::size_t size() const { return entries_.size(); }
  // The sample with the smallest width and the one with the smallest height, as indexed.
  cv::Size smallest_size() const;
  // How many examples of each mixed dataset an epoch holds (samples x repeat).
  const std::map<std::string, std::size_t>& mixed_examples() const { return mixed_; }
  // How many catalog samples it draws from (a mixed dataset's once, whatever its repeat).
  std::size_t sample_count() const;
  // The identity of every frame it draws from (data/sample_inspection.h: by its pixels, so two
  // samples that show the same image are one frame); a frame whose left image cannot be read is
  // left out (it cannot be trained on either).
  std::set<std::uint64_t> frame_identities() const;
  // Their data::file_head_identity too: byte-identical copies always match by it, where two JPEG
  // decoders may decode the same file to other pixels.
  std::set<std::uint64_t> file_head_identities() const;
  // Of the renditions it draws from, those a physics translator made with the ground truth as
  // depth (rose-synth run --depth gt): adverse inputs that carry the labels.
  std::size_t ground_truth_depth_renditions() const;
  // The left image of the first of them, for a message; empty when there is none.
  std::filesystem::path ground_truth_depth_example() const;
  std::size_t renditions() const;
  // How many samples have a rendition of each requested weather.
  const std::map<std::string, std::size_t>& renditions_per_weather() const { return per_weather_; }

  // Loads and augments example `index` for `epoch`. A crop larger than the frame takes the frame
  // padded as the released transforms pad it: rows at the top and columns at the right, images
  // repeating their edge, the disparity unknown there. Throws FileError naming the file that
  // cannot be read or has changed since indexing.
  TrainingExample load(std::size_t index, std::size_t epoch, std::uint64_t seed,
                       const ExampleOptions& options) const;

 private:
  struct Entry {
    catalog::CatalogSample row;
    std::vector<catalog::RenditionRecord> renditions;
    bool mixed = false;  // of a mixed dataset: its own pair is the adverse input
    int copy = 0;        // which of its repeats (each draws its own crop and augmentation)
  };
  void add_mixed_datasets(catalog::Catalog& catalog, const TrainingSelection& selection);
  // `identity_of` each catalog sample once (a mixed dataset's copies share theirs); a sample whose
  // left image cannot be read is left out (recorded as a problem when it is loaded).
  std::set<std::uint64_t> identities_by(
      const std::function<std::uint64_t(const catalog::CatalogSample&)>& identity_of) const;
  const data::DatasetAdapter& adapter_for(const std::string& name) const;

  std::filesystem::path catalog_path_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> per_weather_;
  std::map<std::string, std::size_t> mixed_;
  bool needs_ground_truth_ = false;
  bool has_weathers_ = false;
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters_;
};

}  // namespace rose::train

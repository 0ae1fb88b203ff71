// Why step 1 alone trails photometric fine-tuning: what each loss term of step 1 (sample-self)
// and of the baseline (sample-photometric) pulls the network towards, at one checkpoint, on a
// catalog whose samples have ground truth. The labels are read here only to judge the terms
// (nothing is trained): a synthetic target, such as bench/adaptation's target-train.db, where the
// steps themselves never see them.
//
//   step_one_anatomy --checkpoint CKPT --catalog DB [--batches 8] [--threads 2]
//                    [--self RECIPE] [--photometric RECIPE] [--set key=value ...]
//
// Prints two tables. The branches: the test-mode EPE over the ground truth of the clear branch
// (the targets L_dc copies), inside the left-right mask that L_dc keeps and outside it, and of the
// adverse branch with AFEM (as step 1 trains it) and without (as the baseline runs an untrained
// AFEM: not at all). The terms: per weighted term, the norm of its gradient over every trained
// parameter and its cosine with the gradient of the supervised loss of the branch it trains (the
// direction that lowers EPE on those inputs): 1 pulls straight towards the truth, 0 sideways.
// Batches are the recipe's first steps (its seed, crops and augmentation) over the samples with
// ground truth (on a partly labelled catalog the others are left out, so the batches differ from
// the run's); figures are means over them. AdamW rescales each coordinate, so a norm says which
// term dominates the summed gradient before that rescaling, not the size of an update.

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/core/error.h"
#include "rose/core/setting_text.h"
#include "rose/data/dataset_manifest.h"
#include "rose/model/module_provenance.h"
#include "rose/model/rose_network.h"
#include "rose/train/epoch_sampler.h"
#include "rose/train/losses.h"
#include "rose/train/optimizer_state.h"
#include "rose/train/starting_weights.h"
#include "rose/train/training_objective.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_set.h"

namespace fs = std::filesystem;
using namespace rose;

namespace {

struct Arguments {
  fs::path checkpoint, catalog;
  std::string self_recipe = "sample-self", photometric_recipe = "sample-photometric";
  int batches = 8, threads = 2;
  std::vector<std::string> settings;
};

int count_of(const std::string& flag, const std::string& value) {
  const std::optional<int> number = core::whole_number<int>(value);
  if (!number || *number < 1 || *number > 1024)
    throw std::invalid_argument(flag + " '" + value + "' must be a whole number from 1 to 1024");
  return *number;
}

Arguments parse(int argc, char** argv) {
  Arguments arguments;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--checkpoint")
      arguments.checkpoint = value;
    else if (flag == "--catalog")
      arguments.catalog = value;
    else if (flag == "--self")
      arguments.self_recipe = value;
    else if (flag == "--photometric")
      arguments.photometric_recipe = value;
    else if (flag == "--batches")
      arguments.batches = count_of(flag, value);
    else if (flag == "--threads")
      arguments.threads = count_of(flag, value);
    else if (flag == "--set")
      arguments.settings.push_back(value);
    else
      throw std::invalid_argument("unknown flag " + flag);
  }
  if (arguments.checkpoint.empty() || arguments.catalog.empty())
    throw std::invalid_argument("--checkpoint and --catalog are needed");
  if (!fs::is_regular_file(arguments.catalog))
    throw std::invalid_argument(arguments.catalog.string() + ": no such catalog");
  return arguments;
}

train::TrainingRecipe recipe_named(const std::string& name, const Arguments& arguments) {
  fs::path manifest = name;
  if (!fs::is_regular_file(manifest))
    manifest = data::default_manifest_folder() / "train" / (name + ".yaml");
  std::vector<std::string> overrides{"catalog=" + arguments.catalog.string()};
  overrides.insert(overrides.end(), arguments.settings.begin(), arguments.settings.end());
  return train::load_training_recipe(manifest, overrides);
}

// The recipe's first `count` batches, as its run draws them (rank 0 of one).
std::vector<train::TrainingBatch> first_batches(const train::TrainingRecipe& recipe, int count) {
  // Read only: the tool writes nothing, the catalog included.
  catalog::Catalog catalog(recipe.data.catalogs.front(), catalog::CatalogAccess::kReadOnly);
  train::TrainingSelection selection = train::training_selection(recipe);
  selection.needs_ground_truth = true;  // to judge the terms
  const train::TrainingSet set(catalog, selection);
  const train::EpochSampler sampler(set.size(), train::mix_seed(recipe.seed, 0x5A3D1E),
                                    static_cast<std::size_t>(recipe.schedule.batch_size));
  const train::ExampleOptions options = train::example_options(recipe);
  std::vector<train::TrainingBatch> batches;
  for (int step = 0; step < count; ++step) {
    std::vector<train::TrainingExample> examples;
    for (const std::size_t index : sampler.batch(static_cast<std::size_t>(step), 0))
      examples.push_back(
          set.load(index, sampler.epoch_of(static_cast<std::size_t>(step)), recipe.seed, options));
    batches.push_back(train::collate(examples));
  }
  return batches;
}

// The gradient of `loss` over `parameters`, flattened (zeros where a parameter gets none).
torch::Tensor gradient_of(const torch::Tensor& loss, const train::NamedParameters& parameters) {
  for (const auto& [name, parameter] : parameters)
    if (parameter.grad().defined()) parameter.mutable_grad().zero_();
  loss.backward();
  std::vector<torch::Tensor> parts;
  for (const auto& [name, parameter] : parameters)
    parts.push_back(parameter.grad().defined() ? parameter.grad().detach().flatten().clone()
                                               : torch::zeros({parameter.numel()}));
  return torch::cat(parts);
}

// The supervised sequence L1 of a branch on a pair: the direction towards the truth.
torch::Tensor supervised_loss(model::RoseNetwork& network, const train::TrainingRecipe& recipe,
                              const torch::Tensor& left, const torch::Tensor& right, bool enhance,
                              const train::TrainingBatch& batch, double gamma) {
  const auto normalized = [](const torch::Tensor& unit) {
    return model::imagenet_normalized(unit * 255.0);
  };
  const model::RoseOutput output = network->forward(
      normalized(left), normalized(right), recipe.schedule.train_iterations, false, enhance);
  const torch::Tensor mask =
      batch.disparity_valid * (batch.disparity < recipe.loss.max_disparity).to(torch::kFloat);
  return train::sequence_loss(train::disparities_of(output), batch.disparity, mask, gamma);
}

double cosine(const torch::Tensor& a, const torch::Tensor& b) {
  const double denominator = a.norm().item<double>() * b.norm().item<double>();
  return denominator > 0 ? (a * b).sum().item<double>() / denominator : 0.0;
}

double mean_error(const torch::Tensor& disparity, const torch::Tensor& truth,
                  const torch::Tensor& where) {
  const double count = where.sum().item<double>();
  return count > 0 ? ((disparity - truth).abs() * where).sum().item<double>() / count : NAN;
}

// Means over batches, by name.
struct Means {
  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  std::vector<std::string> order;
  void add(const std::string& name, double value) {
    if (!std::isfinite(value)) return;
    if (!sum.count(name)) order.push_back(name);
    sum[name] += value;
    ++count[name];
  }
  double operator[](const std::string& name) const {
    return count.count(name) ? sum.at(name) / count.at(name) : NAN;
  }
};

}  // namespace

int anatomy(const Arguments& arguments) {
  torch::set_num_threads(arguments.threads);
  const train::TrainingRecipe self = recipe_named(arguments.self_recipe, arguments);
  const train::TrainingRecipe photometric = recipe_named(arguments.photometric_recipe, arguments);

  const train::StartingWeights start = train::read_starting_weights(arguments.checkpoint, "init");
  if (!start.network)
    throw core::UsageError(arguments.checkpoint.string() + " holds no whole RoSe network");
  const model::RoseConfig config = *start.network;
  torch::manual_seed(self.seed);
  model::RoseNetwork network(config);
  const model::ModuleProvenance modules = train::load_starting_weights(*network, start);
  const bool afem_trained = !model::has_initial_weights(modules, "enhance_block");
  network->train();
  train::freeze_batch_norm_except(*network, self.schedule.batch_statistics);
  const train::NamedParameters parameters = train::trainable_parameters(*network);

  // Each step-1 term alone: its weight kept, the other three at 0.
  const std::vector<std::pair<std::string, double train::LossRecipe::*>> weights = {
      {"L_photo (clear branch)", &train::LossRecipe::photometric_weight},
      {"L_s (clear branch)", &train::LossRecipe::smoothness_weight},
      {"L_fc (adverse features)", &train::LossRecipe::feature_weight},
      {"L_dc (adverse disparity)", &train::LossRecipe::disparity_weight}};
  const auto objective_with = [&](const train::TrainingRecipe& recipe) {
    return train::TrainingObjective(recipe, network, {}, afem_trained);
  };
  const auto total_of = [](train::BatchLoss loss) {
    torch::Tensor total = loss.total;
    if (loss.next) total = total + loss.next().total;  // the released step 1's second update
    return total;
  };

  Means branches, norms, towards_adverse, towards_clear;
  const std::vector<train::TrainingBatch> batches = first_batches(self, arguments.batches);
  const double gamma = train::TrainingObjective(self, network).sequence_gamma();
  for (std::size_t b = 0; b < batches.size(); ++b) {
    const train::TrainingBatch& batch = batches[b];
    {
      // The branches at test time, as the objective's mask sees them.
      const int iterations = self.schedule.train_iterations;
      const bool enhance_clear = config.enhances_clear_views();
      const auto clear = train::rose_labeller(network, iterations, enhance_clear);
      const torch::Tensor clear_left = clear(batch.clear_left, batch.clear_right);
      const torch::Tensor clear_right = train::flip_horizontally(clear(
          train::flip_horizontally(batch.clear_right), train::flip_horizontally(batch.clear_left)));
      const torch::Tensor kept =
          train::left_right_consistency(clear_left, clear_right, self.loss.tau);
      const torch::Tensor valid = batch.disparity_valid;
      const torch::Tensor inside = valid * kept, outside = valid * (1 - kept);
      branches.add("share of labelled pixels in the L_dc mask",
                   inside.sum().item<double>() / std::max(1.0, valid.sum().item<double>()));
      branches.add("clear branch EPE, all", mean_error(clear_left, batch.disparity, valid));
      branches.add("clear branch EPE, in the mask",
                   mean_error(clear_left, batch.disparity, inside));
      branches.add("clear branch EPE, outside it",
                   mean_error(clear_left, batch.disparity, outside));
      if (config.enhancement) {
        const torch::Tensor afem = train::rose_labeller(network, iterations, true)(
            batch.adverse_left, batch.adverse_right);
        branches.add("adverse branch (AFEM) EPE, all", mean_error(afem, batch.disparity, valid));
        branches.add("adverse branch (AFEM) EPE, in the mask",
                     mean_error(afem, batch.disparity, inside));
      }
      const torch::Tensor plain =
          train::rose_labeller(network, iterations, false)(batch.adverse_left, batch.adverse_right);
      branches.add("adverse branch (no AFEM) EPE, all", mean_error(plain, batch.disparity, valid));
      branches.add("adverse branch (no AFEM) EPE, in the mask",
                   mean_error(plain, batch.disparity, inside));
    }
    // The truth's directions: the adverse branch as step 1 runs it (AFEM on), as the baseline
    // runs it (AFEM only when trained), and the clear branch.
    const torch::Tensor truth_adverse =
        gradient_of(supervised_loss(network, self, batch.adverse_left, batch.adverse_right,
                                    config.enhancement, batch, gamma),
                    parameters);
    const torch::Tensor truth_baseline =
        afem_trained == config.enhancement
            ? truth_adverse
            : gradient_of(supervised_loss(network, self, batch.adverse_left, batch.adverse_right,
                                          afem_trained, batch, gamma),
                          parameters);
    const torch::Tensor truth_clear =
        gradient_of(supervised_loss(network, self, batch.clear_left, batch.clear_right,
                                    config.enhances_clear_views(), batch, gamma),
                    parameters);
    const auto judge = [&](const std::string& name, const torch::Tensor& gradient,
                           const torch::Tensor& adverse_truth) {
      norms.add(name, gradient.norm().item<double>());
      towards_adverse.add(name, cosine(gradient, adverse_truth));
      towards_clear.add(name, cosine(gradient, truth_clear));
    };
    judge("(a) photometric: L_photo + L_s on the adverse pair",
          gradient_of(total_of(objective_with(photometric)(batch, 0)), parameters), truth_baseline);
    judge("(b) step 1, every term",
          gradient_of(total_of(objective_with(self)(batch, 0)), parameters), truth_adverse);
    for (const auto& [name, weight] : weights) {
      train::TrainingRecipe alone = self;
      for (const auto& [other, other_weight] : weights)
        if (other != name) alone.loss.*other_weight = 0.0;
      judge("(b) " + name, gradient_of(total_of(objective_with(alone)(batch, 0)), parameters),
            truth_adverse);
    }
    std::fprintf(stderr, "step_one_anatomy: batch %zu of %zu\n", b + 1, batches.size());
  }

  std::printf("%s at %s, %zu batches of %d (%s), %dx%d crops\n\n", arguments.self_recipe.c_str(),
              arguments.checkpoint.string().c_str(), batches.size(), self.schedule.batch_size,
              arguments.catalog.string().c_str(), self.data.crop_width, self.data.crop_height);
  std::printf("| the branches at test time | value |\n|---|---:|\n");
  for (const std::string& name : branches.order)
    std::printf("| %s | %.3f |\n", name.c_str(), branches[name]);
  std::printf(
      "\n| term (weighted) | gradient norm | cos with the adverse truth | cos with the clear truth "
      "|\n"
      "|---|---:|---:|---:|\n");
  for (const std::string& name : norms.order)
    std::printf("| %s | %.4g | %+.3f | %+.3f |\n", name.c_str(), norms[name], towards_adverse[name],
                towards_clear[name]);
  return 0;
}

constexpr const char* kUsage =
    "usage: step_one_anatomy --checkpoint CKPT --catalog DB [--batches 8] [--threads 2]\n"
    "                        [--self RECIPE] [--photometric RECIPE] [--set key=value ...]\n"
    "What each loss term of step 1 (RECIPE, default sample-self) and of the photometric baseline\n"
    "(default sample-photometric) pulls the network at CKPT towards, on the first batches the\n"
    "recipe draws from DB's labelled samples: per term the gradient's norm and its cosine with\n"
    "the supervised direction, and the clear branch's EPE inside and outside L_dc's mask.\n"
    "--set applies to both recipes (e.g. loss.tau=1.5). Nothing is trained or written.\n";

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  Arguments arguments;
  try {
    arguments = parse(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "step_one_anatomy: %s\n%s", error.what(), kUsage);
    return 2;
  }
  try {
    return anatomy(arguments);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "step_one_anatomy: %s\n", error.what());
    return 1;
  }
}

#include "rose/train/validation.h"

#include <deque>
#include <map>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/eval/benchmark_inputs.h"
#include "rose/eval/metrics.h"
#include "rose/eval/rose_network_predictor.h"
#include "rose/train/validation_holdout.h"

namespace rose::train {

ValidationOptions validation_options(const TrainingRecipe& recipe) {
  ValidationOptions options;
  options.catalog = recipe.data.catalogs.front();
  options.dataset = recipe.data.dataset;
  options.splits = recipe.data.validation_splits;
  if (options.splits.empty() && recipe.data.split) options.splits.push_back(*recipe.data.split);
  options.max_pairs_per_label = static_cast<std::size_t>(recipe.data.validation_pairs);
  options.holdout = recipe.data.validation_holdout;
  options.iterations = recipe.schedule.validation_iterations;
  options.max_disparity = recipe.loss.max_disparity;
  return options;
}

struct Validation::State {
  ValidationOptions options;
  std::unique_ptr<catalog::Catalog> catalog;
  std::deque<eval::BenchmarkInputs> inputs;  // one per split; chosen points into them
  std::vector<const eval::BenchmarkInput*> chosen;
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;
};

Validation::Validation(const ValidationOptions& options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.options = options;
  s.catalog = std::make_unique<catalog::Catalog>(options.catalog);
  std::vector<std::optional<std::string>> splits(options.splits.begin(), options.splits.end());
  if (splits.empty()) splits.push_back(std::nullopt);
  std::map<std::string, std::size_t> per_label;
  std::string names;
  for (const std::optional<std::string>& split : splits) {
    eval::BenchmarkSelection selection;
    selection.dataset = options.dataset;
    if (split) selection.splits = {*split};
    names += (names.empty() ? "" : ", ") + split.value_or("(all)");
    s.inputs.push_back(eval::collect_benchmark_inputs(*s.catalog, selection));
    for (const eval::BenchmarkInput& input : s.inputs.back().inputs) {
      if (options.holdout > 0 && !held_out_for_validation(input.sample->sample, options.holdout))
        continue;
      std::size_t& count = per_label[input.label];
      if (options.max_pairs_per_label > 0 && count >= options.max_pairs_per_label) continue;
      ++count;
      s.chosen.push_back(&input);
      const std::string& dataset = input.sample->sample.dataset;
      if (!s.adapters.count(dataset)) s.adapters[dataset] = data::make_dataset_adapter(dataset);
    }
  }
  if (s.chosen.empty())
    throw core::FileError(options.catalog,
                          "no pair with ground truth in the validation splits " + names);
}

Validation::~Validation() = default;

std::size_t Validation::pairs() const { return state_->chosen.size(); }

std::vector<catalog::ValidationScore> Validation::score(
    std::shared_ptr<model::RoseNetworkImpl> network, bool enhance) const {
  const State& s = *state_;
  const auto predictor =
      eval::make_rose_network_predictor(std::move(network), s.options.iterations, enhance);
  eval::ScoringOptions scoring;
  scoring.max_disparity = s.options.max_disparity;
  std::map<std::string, std::vector<eval::ErrorCounts>> per_label;
  for (const eval::BenchmarkInput* input : s.chosen) {
    const eval::LoadedPair pair =
        eval::load_benchmark_pair(*input, *s.adapters.at(input->sample->sample.dataset), true);
    const eval::Prediction prediction = predictor->predict(pair.prediction_input);
    const eval::SampleScore score =
        eval::score_disparity(pair.truth, prediction.disparity, scoring);
    const auto& counts = score.at(eval::Scope::kFilled, eval::Region::kAll);
    per_label[input->label].push_back(counts ? *counts : eval::ErrorCounts{});
  }
  std::vector<catalog::ValidationScore> scores;
  for (const auto& [label, images] : per_label) {
    const eval::Metrics metrics = eval::aggregate(images, eval::Aggregation::kImageMean);
    catalog::ValidationScore score;
    score.label = label;
    score.pairs = images.size();
    if (metrics.valid > 0) {
      score.epe = metrics.epe;
      static_assert(eval::kErrorThresholds[3] == 3.0);
      score.bad_3 = metrics.bad[3];
    }
    scores.push_back(score);
  }
  return scores;
}

}  // namespace rose::train

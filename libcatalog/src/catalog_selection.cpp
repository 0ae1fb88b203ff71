#include "rose/catalog/catalog_selection.h"

#include <map>

#include "rose/data/dataset_manifest.h"

namespace rose::catalog {

namespace {

using Selection = CatalogSelection;

// An empty text selects nothing out, as no text does (`--dataset ""`).
std::optional<std::string> given(const std::optional<std::string>& text) {
  return text && !text->empty() ? text : std::nullopt;
}

SampleFilter sample_filter(const Selection& selection, bool of_renditions) {
  SampleFilter filter;
  filter.dataset = given(selection.dataset);
  filter.split = given(selection.split);
  if (!of_renditions) filter.weather = given(selection.weather);
  filter.sequences = data::resolve_sequence_names(filter.dataset, selection.sequences);
  return filter;
}

bool takes(const Selection& selection, const RenditionRecord& rendition) {
  const auto agrees = [](const std::optional<std::string>& wanted, const std::string& value) {
    return !given(wanted) || *wanted == value;
  };
  if (selection.severity && *selection.severity != rendition.severity) return false;
  if (selection.max_inconsistency && rendition.consistency &&
      *rendition.consistency > *selection.max_inconsistency)
    return false;
  return agrees(selection.split_label, rendition.split_label) &&
         agrees(selection.status, rendition_status_name(rendition.status)) &&
         agrees(selection.translator, rendition.translator) &&
         agrees(selection.depth_source, rendition.depth_source);
}

// The filters every listing has.
std::vector<core::Option<Selection>> sample_rows() {
  return {
      core::optional_text_option("dataset", &Selection::dataset,
                                 "Only this dataset (adapter name)"),
      core::optional_text_option("split", &Selection::split, "Only this split"),
      core::list_option("sequences", &Selection::sequences,
                        "Only samples of these sequences (comma-separated); with --dataset, a "
                        "name of one of its manifest's sequence_lists stands for its sequences"),
      core::optional_text_option("weather", &Selection::weather,
                                 "Only this weather label (of renditions: the rendition's "
                                 "weather)"),
  };
}

// The filters only renditions have.
const std::vector<core::Option<Selection>>& rendition_rows() {
  static const std::vector<core::Option<Selection>> rows = [] {
    std::vector<std::string> statuses;
    for (const RenditionStatus status :
         {RenditionStatus::kDone, RenditionStatus::kFailed, RenditionStatus::kRejected})
      statuses.push_back(rendition_status_name(status));
    return std::vector<core::Option<Selection>>{
        core::optional_number_option("severity", &Selection::severity, 0, 5,
                                     "Renditions of this severity only"),
        core::optional_text_option("split_label", &Selection::split_label,
                                   "Renditions scored under this split label only (syn-fog-s3, "
                                   "syn-night-turbo, ...)"),
        core::optional_choice_option("status", &Selection::status, statuses,
                                     "Renditions of this status only"),
        core::optional_text_option("translator", &Selection::translator,
                                   "Renditions of this translator only"),
        core::optional_text_option("depth_source", &Selection::depth_source,
                                   "Renditions made with this depth only: gt, or the predictor "
                                   "that estimated it (sgbm, ...)"),
        core::optional_number_option("max_inconsistency", &Selection::max_inconsistency, 0.0, 1e9,
                                     "Renditions whose consistency score is at most this (one "
                                     "without a score is kept)"),
    };
  }();
  return rows;
}

}  // namespace

const core::OptionTable<CatalogSelection>& catalog_selection_options() {
  static const core::OptionTable<Selection> table("catalog selection", [] {
    std::vector<core::Option<Selection>> rows = sample_rows();
    rows.insert(rows.end(), rendition_rows().begin(), rendition_rows().end());
    return rows;
  }());
  return table;
}

std::optional<std::string> rendition_filter_in(const CatalogSelection& selection) {
  const Selection none;
  for (const core::Option<Selection>& row : rendition_rows())
    if (row.write(selection) != row.write(none)) return row.key;
  return std::nullopt;
}

std::vector<CatalogSample> select_samples(const Catalog& catalog,
                                          const CatalogSelection& selection) {
  return catalog.samples(sample_filter(selection, false));
}

std::vector<ListedRendition> select_renditions(Catalog& catalog,
                                               const CatalogSelection& selection) {
  std::map<std::int64_t, CatalogSample> samples;
  for (CatalogSample& row : catalog.samples(sample_filter(selection, true)))
    samples.emplace(row.sample.id, std::move(row));
  std::vector<ListedRendition> listed;
  for (RenditionRecord& rendition : RenditionStore(catalog).all(given(selection.weather))) {
    const auto sample = samples.find(rendition.sample_id);
    if (sample != samples.end() && takes(selection, rendition))
      listed.push_back({std::move(rendition), sample->second});
  }
  return listed;
}

}  // namespace rose::catalog

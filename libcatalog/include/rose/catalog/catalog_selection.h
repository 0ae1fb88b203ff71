#pragma once

// What a reader selects of a catalog, as `rose-synth list` selects it: samples by where they come
// from, renditions also by how they were made. One option table declares the filters; the list
// command's flags and docs/datasets.md's table come from it.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/rendition_store.h"
#include "rose/core/option_table.h"

namespace rose::catalog {

struct CatalogSelection {
  std::optional<std::string> dataset;  // adapter name
  std::optional<std::string> split;
  // Any of these; with a dataset, a name of one of its manifest's sequence_lists stands for its
  // sequences (data::resolve_sequence_names). Empty: every sequence.
  std::vector<std::string> sequences;
  std::optional<std::string> weather;  // a sample's label; of renditions, the rendition's weather
  // Of renditions only:
  std::optional<int> severity;
  std::optional<std::string> split_label;  // "syn-fog-s3", "syn-night-turbo"
  std::optional<std::string> status;       // "done", "failed" or "rejected"
  std::optional<std::string> translator;
  std::optional<std::string> depth_source;  // "gt", or the predictor that estimated the depth
  // Renditions whose consistency score (of the scene-attached part) is at most this; a rendition
  // without a score (a network translator's) is kept.
  std::optional<double> max_inconsistency;
};
const core::OptionTable<CatalogSelection>& catalog_selection_options();

// The key of the first filter that only renditions have, none when `selection` sets none: what
// a listing of samples refuses rather than ignore.
std::optional<std::string> rendition_filter_in(const CatalogSelection& selection);

// The samples `selection` keeps (its rendition filters aside), in id order.
std::vector<CatalogSample> select_samples(const Catalog& catalog,
                                          const CatalogSelection& selection);

struct ListedRendition {
  RenditionRecord rendition;
  CatalogSample sample;
};
// The renditions `selection` keeps, of the samples it keeps (a sample's own weather aside), in
// rendition id order.
std::vector<ListedRendition> select_renditions(Catalog& catalog, const CatalogSelection& selection);

}  // namespace rose::catalog

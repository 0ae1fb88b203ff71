#pragma once

// What `rose-synth index` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags, its run record and docs/datasets.md's table come from it.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "rose/catalog/dataset_indexer.h"
#include "rose/core/option_table.h"

namespace rose::catalog {

struct IndexRequest {
  std::string db;
  std::string dataset;  // an adapter's name (data/dataset_registry.h)
  std::string root;
  std::string split;  // empty: every split
  int jobs = 0;
  bool quiet = false;

  // How index_dataset runs it, its progress going to `progress` unless quiet.
  IndexOptions index_options(std::int64_t run_id, std::ostream* progress) const;
};
const core::OptionTable<IndexRequest>& index_request_options();

// What an index run records as its summary: the counts of the report.
nlohmann::json to_json(const IndexReport& report);

}  // namespace rose::catalog

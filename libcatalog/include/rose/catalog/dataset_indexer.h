#pragma once

// Indexing: scan a dataset root with its adapter and bring the catalog in line with it.
// New samples are inspected (headers, calibration) and inserted; samples whose files changed
// (size or modification time) are re-inspected and updated in place, keeping their id; unchanged
// samples cost one stat per file; samples whose left image vanished from disk are removed. Bad new
// samples are skipped with their reason, recorded as problems of the index run, and the rest goes
// on. A sample the catalog already holds is never deleted or changed because one of its files is
// unreadable or bad now: it is kept as it was and reported. A folder of the layout that cannot be
// listed stops the index before it changes anything (report.incomplete).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/data/dataset_adapter.h"

namespace rose::catalog {

struct IndexOptions {
  std::optional<std::string> split;  // index only this split
  int jobs = 0;                      // worker threads for inspection; 0 = all cores
  std::size_t batch_size = 2000;     // samples per write transaction
  std::ostream* progress = nullptr;  // progress output, nullptr for none
  std::int64_t run_id = 0;           // catalog run that problems are recorded under (0: none)
};

struct IndexReport {
  std::int64_t dataset_id = 0;
  std::size_t scanned = 0;
  std::size_t added = 0;
  std::size_t updated = 0;
  std::size_t unchanged = 0;
  std::size_t removed = 0;
  std::size_t kept = 0;                    // held samples left as they were because of a problem
  bool incomplete = false;                 // a folder could not be listed; nothing was changed
  std::vector<data::ScanProblem> skipped;  // every problem: skipped new samples and kept ones
};

// Throws FileError when the root is not the adapter's layout or holds no sample at all.
IndexReport index_dataset(Catalog& catalog, const data::DatasetAdapter& adapter,
                          const std::filesystem::path& root, const IndexOptions& options = {});

}  // namespace rose::catalog

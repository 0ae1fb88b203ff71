#pragma once

// The shape every batch job over the catalog has (synthesis, benchmarking): work items processed
// in parallel, each result recorded by one writer thread as soon as it is ready, in transactions
// committed every few records, so a killed job loses at most the uncommitted tail.

#include <cstddef>
#include <functional>

#include "rose/data/catalog.h"

namespace rose::data {

struct PipelineOptions {
  int jobs = 0;                   // worker threads; 0 = all cores
  std::size_t commit_every = 16;  // records per transaction
};

// Calls process(i) for every i in [0, count) on the workers, at most 2 x jobs in flight, and
// record(i) on the calling thread's side in completion order, never concurrently with another
// record(). record returns the number of rows it wrote, which paces the commits. Whatever
// process(i) produces is the caller's to keep (in a slot per index) and to release in record(i),
// so memory stays bounded by the items in flight. Rolls back the open transaction and rethrows if
// either function throws.
void run_recording_pipeline(Catalog& catalog, std::size_t count, const PipelineOptions& options,
                            const std::function<void(std::size_t)>& process,
                            const std::function<std::size_t(std::size_t)>& record);

}  // namespace rose::data

#pragma once

// The shape every batch job over the catalog has (synthesis, benchmarking): work items processed
// in parallel, their results recorded by one writer thread in short transactions every few items
// (or every second), so a killed job loses at most the unrecorded tail, and other processes
// reading or writing the catalog meanwhile wait for milliseconds, not for the computation.

#include <chrono>
#include <cstddef>
#include <functional>

#include "rose/catalog/catalog.h"

namespace rose::catalog {

struct PipelineOptions {
  int jobs = 0;                                     // worker threads; 0 = all cores
  std::size_t commit_every = 16;                    // items per transaction
  std::chrono::milliseconds commit_interval{1000};  // ... or sooner when this has passed
};

// Calls process(i) for every i in [0, count) on the workers, at most 2 x jobs in flight, and
// record(i) inside a write transaction, in completion order, never concurrently with another
// record(). Whatever process(i) produces is the caller's to keep (in a slot per index) and to
// release in record(i), so memory stays bounded by the items in flight and waiting to be
// recorded. If process(i) throws, the items finished before it are still recorded, then the
// exception propagates; if record(i) throws, its transaction is rolled back. `batch_recorded`, when
// given, runs in each transaction after its record() calls, with `last` true in the last one (at
// the end, or after a failure: then also when no item was left to record): what is written once
// per batch or once per job, not once per item (the benchmark's panels), commits with the items
// it describes.
void run_recording_pipeline(Catalog& catalog, std::size_t count, const PipelineOptions& options,
                            const std::function<void(std::size_t)>& process,
                            const std::function<void(std::size_t)>& record,
                            const std::function<void(bool last)>& batch_recorded = {});

}  // namespace rose::catalog

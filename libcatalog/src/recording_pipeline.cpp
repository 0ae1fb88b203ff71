#include "rose/catalog/recording_pipeline.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <vector>

namespace rose::catalog {

void run_recording_pipeline(Catalog& catalog, std::size_t count, const PipelineOptions& options,
                            const std::function<void(std::size_t)>& process,
                            const std::function<void(std::size_t)>& record,
                            const std::function<void(bool last)>& batch_recorded) {
  if (count == 0) return;
  tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
  const std::size_t tokens = 2 * static_cast<std::size_t>(arena.max_concurrency());
  using Clock = std::chrono::steady_clock;

  // Finished items wait here until a flush records them in one short transaction: the catalog
  // is locked for the writes only, never while items are computed.
  std::vector<std::size_t> ready;
  auto last_flush = Clock::now();
  // The last flush runs even with nothing left to record, for `batch_recorded` to finish.
  const auto flush = [&](bool last) {
    if (ready.empty() && !(last && batch_recorded)) return;
    // Taken out first: a batch whose transaction fails is rolled back, never recorded again (its
    // items' results are released as they are recorded).
    std::vector<std::size_t> batch;
    batch.swap(ready);
    catalog.write_transaction([&] {
      for (const std::size_t index : batch) record(index);
      if (batch_recorded) batch_recorded(last);
    });
    last_flush = Clock::now();
  };
  std::size_t next = 0;
  try {
    arena.execute([&] {
      tbb::parallel_pipeline(
          tokens,
          tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                              [&](tbb::flow_control& control) -> std::size_t {
                                                if (next == count) control.stop();
                                                return next++;
                                              }) &
              tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel,
                                                         [&](std::size_t index) {
                                                           process(index);
                                                           return index;
                                                         }) &
              tbb::make_filter<std::size_t, void>(
                  tbb::filter_mode::serial_out_of_order, [&](std::size_t index) {
                    ready.push_back(index);
                    if (ready.size() >= options.commit_every ||
                        Clock::now() - last_flush > options.commit_interval)
                      flush(false);
                  }));
    });
  } catch (...) {
    // Keep what finished before the failure: its files are written, its rows must be too.
    try {
      flush(true);
    } catch (...) {
    }
    throw;
  }
  flush(true);
}

}  // namespace rose::catalog

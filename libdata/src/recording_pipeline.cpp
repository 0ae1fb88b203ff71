#include "rose/data/recording_pipeline.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

namespace rose::data {

void run_recording_pipeline(Catalog& catalog, std::size_t count, const PipelineOptions& options,
                            const std::function<void(std::size_t)>& process,
                            const std::function<std::size_t(std::size_t)>& record) {
  if (count == 0) return;
  tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
  const std::size_t tokens = 2 * static_cast<std::size_t>(arena.max_concurrency());
  SQLite::Database& database = catalog.database();
  std::size_t uncommitted = 0;
  database.exec("BEGIN");
  try {
    std::size_t next = 0;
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
                    uncommitted += record(index);
                    if (uncommitted >= options.commit_every) {
                      database.exec("COMMIT");
                      database.exec("BEGIN");
                      uncommitted = 0;
                    }
                  }));
    });
    database.exec("COMMIT");
  } catch (...) {
    database.exec("ROLLBACK");
    throw;
  }
}

}  // namespace rose::data

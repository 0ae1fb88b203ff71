#include "rose/catalog/recorded_run.h"

namespace rose::catalog {

RunOutcome run_recorded(Catalog& catalog, const std::string& command,
                        const std::string& command_line, const nlohmann::json& options,
                        const std::function<RunOutcome(std::int64_t run_id)>& work) {
  catalog.require_writable();
  const std::int64_t run = catalog.begin_run(command, command_line, options.dump());
  RunOutcome outcome;
  try {
    outcome = work(run);
  } catch (const std::exception& error) {
    try {
      catalog.finish_run(run, RunStatus::kFailed, nlohmann::json{{"error", error.what()}}.dump());
    } catch (const std::exception&) {
      // The work's error is the one to report; the run stays "running" until the next run marks
      // it interrupted.
    }
    throw;
  }
  catalog.finish_run(run, outcome.had_failures ? RunStatus::kDoneWithFailures : RunStatus::kDone,
                     outcome.summary.dump());
  return outcome;
}

}  // namespace rose::catalog

#pragma once

// A job recorded as a run of the catalog (Catalog::begin_run): the tools' batch commands and the
// Python package's run the work through here, so that every run ends recorded as done, done with
// failures, or failed with its error.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/catalog/catalog.h"

namespace rose::catalog {

// What a recorded job reports when it ends.
struct RunOutcome {
  bool had_failures = false;  // recorded as "done_with_failures"
  nlohmann::json summary = nlohmann::json::object();
};

// Runs `work` as a run of `command` recorded in the catalog (tool version, `command_line`, the
// resolved `options`): finished with work's outcome, or recorded as failed with the error and
// rethrown. Throws FileError first when the catalog cannot be written.
RunOutcome run_recorded(Catalog& catalog, const std::string& command,
                        const std::string& command_line, const nlohmann::json& options,
                        const std::function<RunOutcome(std::int64_t run_id)>& work);

}  // namespace rose::catalog

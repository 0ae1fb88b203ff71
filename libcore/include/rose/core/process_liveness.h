#pragma once

// Whether a process recorded by id (a run's writer, a temporary file's writer) still exists on
// this host: what tells a killed run from a live one.

#include <cstdint>

namespace rose::core {

// True when `pid` names an existing process (one we may not signal exists too); false for pid <= 0.
bool process_exists(std::int64_t pid);

}  // namespace rose::core

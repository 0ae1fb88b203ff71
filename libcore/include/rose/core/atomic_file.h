#pragma once

// Atomic file writes: the content goes to a temporary file in the destination folder, is flushed
// to disk (fsync), and is renamed over the destination, whose folder is then flushed too. A reader
// never sees a half-written file and a killed process leaves at most a temporary file whose name
// marks it as such.

#include <filesystem>
#include <functional>
#include <string_view>

namespace rose::core {

// Every temporary file name contains this marker (and keeps the destination's extension, so that
// format-by-extension writers work); `remove_stale_temporaries` looks for it.
inline constexpr std::string_view kTemporaryMarker = ".rose-tmp";

// Calls `write(temporary_path)` and then renames the temporary file to `destination`. Creates the
// destination's parent folders. If `write` throws, the temporary file is removed and the exception
// propagates; the destination is untouched. A destination that is a link, a folder, a device or a
// FIFO is never renamed over: FileError naming it (output_file.h).
void write_atomically(const std::filesystem::path& destination,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `bytes` to `destination` atomically.
void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes);

// Removes leftover temporary files of killed runs below `folder`: those whose writer process (its
// id is in the name) no longer exists on this host. Writers on other hosts sharing the folder
// are not seen: run one host's jobs per output folder. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& folder);

}  // namespace rose::core

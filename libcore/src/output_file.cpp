#include "rose/core/output_file.h"

#include <cstring>
#include <fstream>

#include "rose/core/error.h"

namespace rose::core {

namespace fs = std::filesystem;

std::string non_regular_kind(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  switch (status.type()) {
    case fs::file_type::not_found:
    case fs::file_type::none:
    case fs::file_type::regular:
      return "";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

void require_renamable_destination(const fs::path& path) {
  const std::string kind = non_regular_kind(path);
  if (!kind.empty())
    throw FileError(path, "refusing to write: it is " + kind +
                              ", and a write would replace it with a regular file");
}

bool is_sqlite_database(const fs::path& path) {
  static constexpr char kSignature[] = "SQLite format 3";  // with its terminating zero: 16 bytes
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return false;
  std::ifstream in(path, std::ios::binary);
  char head[sizeof kSignature] = {};
  return in.read(head, sizeof head) && std::memcmp(head, kSignature, sizeof head) == 0;
}

void require_writable_output(const fs::path& path, const std::string& option, bool force,
                             const OutputKind& kind) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (status.type() == fs::file_type::not_found) return;
  const auto refuse = [&](const std::string& problem) {
    throw UsageError(option + " " + path.string() + " " + problem);
  };
  if (ec) refuse("cannot be checked (" + ec.message() + "); give another name");
  const std::string non_regular = non_regular_kind(path);
  if (!non_regular.empty())
    refuse("is " + non_regular +
           ", which a write would replace with a regular file; give the "
           "name of a regular file or a new one");
  if (is_sqlite_database(path))
    refuse("is an SQLite database (a catalog?), which is never replaced; give another name");
  const std::string difference = kind.difference ? kind.difference(path) : "";
  if (!difference.empty())
    refuse("exists and is " + difference + ", not " + kind.name +
           ", so it is never replaced; give another name");
  if (!force) refuse("exists (" + kind.name + "); give --force to replace it, or another name");
}

}  // namespace rose::core

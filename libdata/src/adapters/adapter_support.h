#pragma once

// Folder-listing helpers shared by the dataset adapters. Adapters check for files through listings
// (one directory read per folder) rather than one stat per file, which keeps scans of datasets
// with 100k+ samples fast.

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

namespace rose::data::adapters {

// The names of everything directly in a folder (a folder, FIFO or device among them too: its
// reader then refuses it by name); empty when the folder does not exist.
// A folder that exists but cannot be read throws FileError: an index must never take a folder it
// could not list for an empty one (that would drop or downgrade what the catalog holds).
class FolderListing {
 public:
  FolderListing() = default;
  explicit FolderListing(const std::filesystem::path& folder);

  bool contains(const std::string& name) const { return names_.count(name) != 0; }
  bool empty() const { return names_.empty(); }
  // The names in lexicographic order, optionally only those with one of `extensions` (".png").
  std::vector<std::string> sorted(const std::vector<std::string>& extensions = {}) const;

 private:
  std::unordered_set<std::string> names_;
};

// `path` relative to `root` with '/' separators.
std::string relative_path(const std::filesystem::path& path, const std::filesystem::path& root);

// `relative` joined to `folder` when `listing` has `name`, else nullopt.
std::optional<std::string> if_listed(const FolderListing& listing, const std::string& folder,
                                     const std::string& name);

// Throws FileError naming `root` with "not a <dataset> layout: <expected>".
[[noreturn]] void throw_not_layout(const std::filesystem::path& root, const std::string& dataset,
                                   const std::string& expected);

bool folder_exists(const std::filesystem::path& path);

// The file name without its extension ("000012_10.png" -> "000012_10").
std::string stem_of(const std::string& name);

// Throws FileError: `folder` exists but could not be listed.
[[noreturn]] void throw_unreadable(const std::filesystem::path& folder, const std::error_code& ec);

// Every folder below `root` (recursively, not following links) whose name satisfies `accept`,
// in lexicographic path order. A folder that cannot be read throws FileError, as in FolderListing.
template <typename Predicate>
std::vector<std::filesystem::path> find_folders(const std::filesystem::path& root,
                                                Predicate accept) {
  std::set<std::filesystem::path> found;
  std::error_code ec;
  std::filesystem::path entered = root;  // the folder a failing step was about to list
  for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code type_error;
    if (!it->is_directory(type_error)) continue;
    entered = it->path();
    if (accept(it->path())) found.insert(it->path());
  }
  if (ec) throw_unreadable(entered, ec);
  return {found.begin(), found.end()};
}

}  // namespace rose::data::adapters

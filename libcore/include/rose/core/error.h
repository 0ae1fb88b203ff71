#pragma once

// Errors of the data layer. Every error that concerns a file names it, so that a message printed
// at a tool's boundary tells the user exactly which file to look at and what is wrong with it.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace rose::core {

// A problem with one input file (missing, unreadable, malformed, inconsistent).
class FileError : public std::runtime_error {
 public:
  FileError(std::filesystem::path path, const std::string& problem);

  const std::filesystem::path& path() const { return path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path path_;
  std::string problem_;
};

// A file or folder that exists but could not be read (permissions, I/O error): a job reports it
// and changes nothing that depends on it, rather than taking it for empty or missing.
class UnreadableError : public FileError {
 public:
  using FileError::FileError;
};

// A file that was read without problems but does not fit what it is used for (weights for another
// network configuration). Tools exit with 4 after reporting it in full.
class MismatchError : public FileError {
 public:
  using FileError::FileError;
};

// A file written by a newer toolkit than this one (a format or record version it does not know):
// never taken for damaged, so that nothing passes over it to an older file and writes over the
// newer one's work.
class NewerFormatError : public FileError {
 public:
  using FileError::FileError;
};

// What the catalog stores of a problem: its first line, at most 1000 characters (a library's
// message may carry a backtrace after it).
std::string stored_problem(const std::string& problem);

// A problem that is not about a single file: an unknown dataset name, an invalid option value.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rose::core

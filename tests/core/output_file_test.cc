// The rule for every file a tool writes: nothing but a regular file is renamed over, and an --out
// that exists is replaced only with --force and only when it is an earlier output of its kind.

#include "rose/core/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "test_support.h"

namespace rose::core {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

// A kind recognised by its first bytes, as the tools' kinds are.
const OutputKind kEarlierReport{"an earlier report", [](const fs::path& path) {
                                  return testing::read_bytes(path).rfind("report", 0) == 0
                                             ? std::string()
                                             : std::string("another program's file");
                                }};

// The non-regular files a test can make anywhere: a link (to a regular file, whose bytes must
// stay), a folder, a FIFO and, as root, a device node (a copy of /dev/null's).
std::vector<fs::path> non_regular_files(const fs::path& folder) {
  testing::write_text(folder / "target", "report: kept");
  fs::create_symlink(folder / "target", folder / "link");
  fs::create_directory(folder / "folder");
  EXPECT_EQ(::mkfifo((folder / "fifo").c_str(), 0644), 0);
  std::vector<fs::path> files = {folder / "link", folder / "folder", folder / "fifo"};
  if (::mknod((folder / "device").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
    files.push_back(folder / "device");
  return files;
}

TEST(OutputFile, AtomicWritesNeverRenameOverALinkAFolderAFifoOrADevice) {
  TemporaryFolder folder;
  for (const fs::path& path : non_regular_files(folder.path())) {
    const std::string kind = non_regular_kind(path);
    try {
      write_file_atomically(path, "new bytes");
      ADD_FAILURE() << "wrote over " << kind << " " << path;
    } catch (const FileError& error) {
      EXPECT_EQ(error.path(), path);
      EXPECT_NE(std::string(error.what()).find("it is " + kind), std::string::npos) << error.what();
    }
    EXPECT_EQ(non_regular_kind(path), kind) << path;
  }
  EXPECT_EQ(testing::read_bytes(folder / "target"), "report: kept");
  // No temporary is left behind either.
  for (const auto& entry : fs::directory_iterator(folder.path()))
    EXPECT_EQ(entry.path().filename().string().find(kTemporaryMarker), std::string::npos)
        << entry.path();
  EXPECT_EQ(non_regular_kind(folder / "target"), "");
  EXPECT_EQ(non_regular_kind(folder / "missing"), "");
}

TEST(OutputFile, AnExistingOutputNeedsForceAndMustBeOfItsKind) {
  TemporaryFolder folder;
  const fs::path out = folder / "out.txt";
  EXPECT_NO_THROW(require_writable_output(out, "--out", false, kEarlierReport));
  testing::write_text(out, "report 1");
  try {
    require_writable_output(out, "--out", false, kEarlierReport);
    ADD_FAILURE() << "replaced an output without --force";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("--out " + out.string() +
                        " exists (an earlier "
                        "report); give --force"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(require_writable_output(out, "--out", true, kEarlierReport));
  // Another program's file is never replaced, --force or not.
  testing::write_text(out, "a user's notes");
  for (const bool force : {false, true}) try {
      require_writable_output(out, "--out", force, kEarlierReport);
      ADD_FAILURE() << "replaced another program's file";
    } catch (const UsageError& error) {
      EXPECT_NE(std::string(error.what()).find("is another program's file, not an earlier report"),
                std::string::npos)
          << error.what();
    }
}

TEST(OutputFile, ACatalogOrANonRegularFileIsNeverAnOutputEvenWithForce) {
  TemporaryFolder folder;
  const fs::path catalog = folder / "catalog.db";
  testing::write_bytes(catalog, std::string("SQLite format 3\0report", 22));
  EXPECT_TRUE(is_sqlite_database(catalog));
  const OutputKind anything{"anything", nullptr};
  try {
    require_writable_output(catalog, "--out", true, anything);
    ADD_FAILURE() << "would replace a catalog";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find(catalog.string() + " is an SQLite database"),
              std::string::npos)
        << error.what();
  }
  for (const fs::path& path : non_regular_files(folder.path())) {
    try {
      require_writable_output(path, "--out", true, anything);
      ADD_FAILURE() << "would replace " << path;
    } catch (const UsageError& error) {
      EXPECT_NE(std::string(error.what()).find(path.string() + " is " + non_regular_kind(path)),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace rose::core

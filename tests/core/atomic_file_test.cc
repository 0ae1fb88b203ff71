// Atomic writes: the destination holds the old bytes or the new ones, never a part, and the
// leftovers of a killed writer are found and removed.

#include "rose/core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::core {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

std::size_t files_in(const fs::path& folder) {
  std::size_t count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) ++count;
  return count;
}

TEST(AtomicFile, WritesThroughATemporaryInTheSameFolderAndCreatesParents) {
  TemporaryFolder folder;
  const fs::path destination = folder / "a" / "b" / "out.txt";
  fs::path seen;
  write_atomically(destination, [&](const fs::path& temporary) {
    seen = temporary;
    EXPECT_EQ(temporary.parent_path(), destination.parent_path());
    EXPECT_NE(temporary.filename().string().find(kTemporaryMarker), std::string::npos);
    EXPECT_EQ(temporary.extension(), ".txt");  // format-by-extension writers keep working
    testing::write_text(temporary, "new");
  });
  EXPECT_EQ(testing::read_bytes(destination), "new");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(files_in(folder.path()), 1u);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  TemporaryFolder folder;
  const fs::path destination = folder / "out.bin";
  write_file_atomically(destination, "old");
  EXPECT_THROW(write_atomically(destination,
                                [](const fs::path& temporary) {
                                  testing::write_text(temporary, "half");
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_EQ(testing::read_bytes(destination), "old");
  EXPECT_EQ(files_in(folder.path()), 1u);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  TemporaryFolder folder;
  write_file_atomically(folder / "x", "first");
  write_file_atomically(folder / "x", std::string("second\0bytes", 12));
  EXPECT_EQ(testing::read_bytes(folder / "x"), std::string("second\0bytes", 12));
}

TEST(AtomicFile, RemovesOnlyTheTemporariesOfWritersThatAreGone) {
  TemporaryFolder folder;
  // A process id far above any pid_max names a writer that cannot exist; this process is alive.
  const fs::path dead = folder / "sub" / ".left.999999999-0.rose-tmp.png";
  const fs::path alive = folder / (".right." + std::to_string(::getpid()) + "-3" +
                                   std::string(kTemporaryMarker) + ".png");
  const fs::path unrelated = folder / "left.png";
  for (const fs::path& path : {dead, alive, unrelated}) testing::write_text(path, "x");
  EXPECT_EQ(remove_stale_temporaries(folder.path()), 1u);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(unrelated));
  EXPECT_EQ(remove_stale_temporaries(folder / "missing"), 0u);
}

}  // namespace
}  // namespace rose::core

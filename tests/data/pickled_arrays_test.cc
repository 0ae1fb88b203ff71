#include "rose/data/pickled_arrays.h"

#include <gtest/gtest.h>

#include "numpy_pickle_writer.h"
#include "rose/data/error.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

TEST(PickledArrays, ReadsEveryProtocolNumpySaveUses) {
  TemporaryFolder folder;
  const testing::TestArray matrix{{2, 3}, {1, 2, 3, 4, 5, 6}};
  const testing::TestArray big{{300}, std::vector<double>(300, 0.25)};  // BINBYTES, not SHORT
  for (const int protocol : {2, 3, 4}) {
    testing::write_bytes(folder / "a.npy",
                         testing::numpy_saved_dict({{"m", matrix}, {"big", big}}, protocol));
    const NumericArrayDict arrays = read_pickled_array_dict(folder / "a.npy");
    ASSERT_EQ(arrays.size(), 2u) << "protocol " << protocol;
    EXPECT_EQ(arrays.at("m").shape, (std::vector<long>{2, 3}));
    EXPECT_EQ(arrays.at("m").values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(arrays.at("big").values.size(), 300u);
    EXPECT_EQ(arrays.at("big").values[299], 0.25);
  }
}

TEST(PickledArrays, HandlesBigEndianAndFortranOrder) {
  TemporaryFolder folder;
  testing::TestArray matrix{{2, 3}, {1, 2, 3, 4, 5, 6}};
  matrix.big_endian = true;
  matrix.fortran_order = true;
  testing::write_bytes(folder / "a.npy", testing::numpy_saved_dict({{"m", matrix}}));
  EXPECT_EQ(read_pickled_array_dict(folder / "a.npy").at("m").values,
            (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(PickledArrays, RejectsArbitraryObjects) {
  // A pickle that would call os.system: the reader must refuse it by name, never run anything.
  using namespace std::string_literals;
  const std::string evil = "\x80\x03" "cos\nsystem\nq\x00X\x04\x00\x00\x00trueq\x01\x85q\x02Rq\x03."s;
  try {
    parse_pickled_array_dict("evil.npy", evil);
    FAIL();
  } catch (const FileError& error) {
    EXPECT_NE(error.problem().find("os.system"), std::string::npos) << error.what();
  }
}

TEST(PickledArrays, RejectsTruncatedStreams) {
  const testing::TestArray matrix{{2, 2}, {1, 2, 3, 4}};
  const std::string npy = testing::numpy_saved_dict({{"m", matrix}});
  TemporaryFolder folder;
  testing::write_bytes(folder / "cut.npy", npy.substr(0, npy.size() - 20));
  EXPECT_THROW(read_pickled_array_dict(folder / "cut.npy"), FileError);
}

}  // namespace
}  // namespace rose::data

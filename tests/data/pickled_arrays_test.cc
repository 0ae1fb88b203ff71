#include "rose/data/pickled_arrays.h"

#include <gtest/gtest.h>

#include <string>

#include "numpy_pickle_writer.h"
#include "rose/core/error.h"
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
  const std::string evil =
      "\x80\x03"
      "cos\nsystem\nq\x00X\x04\x00\x00\x00trueq\x01\x85q\x02Rq\x03."s;
  try {
    parse_pickled_array_dict("evil.npy", evil);
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_NE(error.problem().find("os.system"), std::string::npos) << error.what();
  }
}

TEST(PickledArrays, RejectsTruncatedStreams) {
  const testing::TestArray matrix{{2, 2}, {1, 2, 3, 4}};
  const std::string npy = testing::numpy_saved_dict({{"m", matrix}});
  TemporaryFolder folder;
  testing::write_bytes(folder / "cut.npy", npy.substr(0, npy.size() - 20));
  EXPECT_THROW(read_pickled_array_dict(folder / "cut.npy"), core::FileError);
}

void expect_pickle_problem(const std::string& pickle, const std::string& fragment) {
  try {
    parse_pickled_array_dict("p.npy", pickle);
    ADD_FAILURE() << "no error, expected " << fragment;
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), "p.npy");
    EXPECT_NE(error.problem().find(fragment), std::string::npos) << error.what();
  }
}

TEST(PickledArrays, HugeMemoIndexDoesNotAllocate) {
  // LONG_BINPUT 0xffffffff used to size the memo to 2^32 entries.
  using namespace std::string_literals;
  expect_pickle_problem("\x80\x02]r\xff\xff\xff\xff."s, "does not hold a dict");
  expect_pickle_problem("\x80\x02]j\xff\xff\xff\x7f."s, "unknown memo entry");
}

TEST(PickledArrays, OversizedDtypeIsRejectedBeforeCopying) {
  // numpy.core.multiarray.scalar(dtype('f16'), 16 bytes): an element size over 8 overflowed the
  // 8-byte element buffer.
  using namespace std::string_literals;
  const std::string pickle =
      "\x80\x02}X\x01\x00\x00\x00k"
      "cnumpy.core.multiarray\nscalar\n"
      "cnumpy\ndtype\nX\x03\x00\x00\x00"
      "f16\x85R"
      "C\x10"s +
      std::string(16, '\x01') + "\x86Rs."s;
  expect_pickle_problem(pickle, "unsupported array dtype 'f16'");
  std::string huge = pickle;
  huge.replace(huge.find("f16"), 3, "f99");
  expect_pickle_problem(huge, "unsupported array dtype 'f99'");
}

TEST(PickledArrays, ShapeMustMatchTheData) {
  TemporaryFolder folder;
  const testing::TestArray short_data{{3, 3}, {1, 2}};
  testing::write_bytes(folder / "a.npy", testing::numpy_saved_dict({{"m", short_data}}));
  try {
    read_pickled_array_dict(folder / "a.npy");
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "a.npy");
    EXPECT_NE(error.problem().find("does not match"), std::string::npos) << error.what();
  }
}

TEST(PickledArrays, CorruptStacksAndMarksAreReported) {
  using namespace std::string_literals;
  // MARK at depth 2, then APPEND pops below it, then TUPLE from the mark.
  expect_pickle_problem("\x80\x02]N(at."s, "below a mark");
  expect_pickle_problem("\x80\x02t."s, "no mark");
  expect_pickle_problem("\x80\x02."s, "stack underflow");
}

TEST(PickledArrays, CyclesAndBlowUpsAreBounded) {
  using namespace std::string_literals;
  // {'k': L} with L = [L]: a list appended to itself through the memo. Refused by the first bound
  // it reaches (nesting, or one visit per byte of the stream).
  expect_pickle_problem(
      "\x80\x02}X\x01\x00\x00\x00k]q\x00h\x00"
      "as."s,
      "entry 'k'");
  // T0 = [1], T(i+1) = (Ti, Ti, Ti) through the memo: 3^20 numbers from 170 bytes.
  std::string pickle =
      "\x80\x02}X\x01\x00\x00\x00k]K\x01"
      "aq\x00"s;
  for (int i = 0; i < 20; ++i) {
    pickle += "h"s + static_cast<char>(i) + "h"s + static_cast<char>(i);
    pickle += "\x87q"s + static_cast<char>(i + 1);
  }
  pickle += "s.";
  expect_pickle_problem(pickle, "more numbers than the pickle has bytes");
}

}  // namespace
}  // namespace rose::data

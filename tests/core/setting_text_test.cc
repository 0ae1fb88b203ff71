#include "rose/core/setting_text.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace rose::core {
namespace {

TEST(SettingText, SplitsAtTheFirstEqualsSign) {
  EXPECT_EQ(split_assignment("loss.tau=1.5"),
            std::make_pair(std::string("loss.tau"), std::string("1.5")));
  EXPECT_EQ(split_assignment("init="), std::make_pair(std::string("init"), std::string()));
  EXPECT_EQ(split_assignment("a=b=c"), std::make_pair(std::string("a"), std::string("b=c")));
  EXPECT_FALSE(split_assignment("lr"));
  EXPECT_FALSE(split_assignment("=1"));
  EXPECT_FALSE(split_assignment(""));
}

TEST(SettingText, KnowsOneSetOfBooleanWords) {
  for (const char* word : {"true", "yes", "on", "1"}) EXPECT_EQ(boolean_word(word), true) << word;
  for (const char* word : {"false", "no", "off", "0"}) EXPECT_EQ(boolean_word(word), false) << word;
  for (const char* word : {"", "True", "2", "y", " true"}) EXPECT_FALSE(boolean_word(word)) << word;
}

TEST(SettingText, ReadsNumbersWhole) {
  EXPECT_EQ(whole_number<int>("320"), 320);
  EXPECT_EQ(whole_number<int>("-4"), -4);
  for (const char* text : {"", "320abc", "320.9", " 320", "320 ", "3e2", "2147483648", "0x10"})
    EXPECT_FALSE(whole_number<int>(text)) << text;
  EXPECT_EQ(whole_number<std::int64_t>("2147483648"), std::int64_t{2147483648});
  EXPECT_EQ(whole_number<std::uint64_t>("18446744073709551615"), UINT64_MAX);
  for (const char* text : {"-1", "18446744073709551616", "1.0"})
    EXPECT_FALSE(whole_number<std::uint64_t>(text)) << text;
  EXPECT_EQ(whole_number<double>("2e-5"), 2e-5);
  EXPECT_EQ(whole_number<double>("-0.5"), -0.5);
  for (const char* text :
       {"", "nan", "inf", "-inf", "1e999", "1.5x", " 1", "0x20", "0x1p-12", "0X10"})
    EXPECT_FALSE(whole_number<double>(text)) << text;
}

}  // namespace
}  // namespace rose::core

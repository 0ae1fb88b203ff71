#include "rose/core/settings_reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "rose/core/error.h"

namespace rose::core {
namespace {

// A reader whose problems are std::invalid_argument("KEY: PROBLEM"), as a caller would make.
SettingsReader reader(const nlohmann::json& settings) {
  return SettingsReader(settings, [](const std::string& key, const std::string& problem) {
    throw std::invalid_argument(key + ": " + problem);
  });
}

std::string problem_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no problem";
}

TEST(SettingsReader, ReadsTextAndJsonValuesAlike) {
  // A recipe gives text ("3"), a checkpoint's configuration JSON numbers and booleans.
  for (const nlohmann::json& settings :
       {nlohmann::json{{"iters", "3"}, {"lr", "2e-5"}, {"on", "yes"}, {"mode", "hh"}},
        nlohmann::json{{"iters", 3}, {"lr", 2e-5}, {"on", true}, {"mode", "hh"}}}) {
    SettingsReader read = reader(settings);
    EXPECT_EQ(read.number<int>("iters", 0), 3);
    EXPECT_DOUBLE_EQ(read.number<double>("lr", 0.0), 2e-5);
    EXPECT_TRUE(read.flag("on", false));
    EXPECT_EQ(read.choice("mode", "sgbm", {"sgbm", "hh"}), "hh");
    EXPECT_TRUE(read.unread_keys().empty());
  }
}

TEST(SettingsReader, AbsentKeysGiveTheFallback) {
  SettingsReader read = reader(nullptr);  // no settings at all
  EXPECT_EQ(read.number<int>("iters", 32), 32);
  EXPECT_EQ(read.text("name", "x"), "x");
  EXPECT_FALSE(read.flag("on", false));
  EXPECT_TRUE(read.list("weathers").empty());
  EXPECT_TRUE(read.raw("network").is_null());
}

TEST(SettingsReader, EveryProblemNamesTheKey) {
  const nlohmann::json settings = {
      {"steps", "many"}, {"crop", "128.9"},    {"seed", "-1"},  {"lr", "nan"},    {"iters", 2000},
      {"tau", -1},       {"p", 1.5},           {"on", "maybe"}, {"mode", "fast"}, {"dims", {1, 2}},
      {"init", ""},      {"list", {{"a", 1}}}, {"name", {1, 2}}};
  SettingsReader read = reader(settings);
  EXPECT_EQ(problem_of([&] { read.number<int>("steps", 0); }),
            "steps: 'many' is not a whole number");
  EXPECT_EQ(problem_of([&] { read.number<int>("crop", 0); }),
            "crop: '128.9' is not a whole number");
  EXPECT_EQ(problem_of([&] { read.number<std::uint64_t>("seed", 0); }),
            "seed: '-1' is not a whole number, 0 or more");
  EXPECT_EQ(problem_of([&] { read.number<double>("lr", 0); }), "lr: 'nan' is not a finite number");
  EXPECT_EQ(problem_of([&] { read.number_in<int>("iters", 32, 1, 1000); }),
            "iters: must be in [1, 1000], not 2000");
  EXPECT_EQ(problem_of([&] { read.positive<int>("tau", 1); }), "tau: must be positive");
  EXPECT_EQ(problem_of([&] { read.probability("p", 0.5); }), "p: must be a probability in [0, 1]");
  EXPECT_EQ(problem_of([&] { read.flag("on", false); }), "on: 'maybe' is not true or false");
  EXPECT_EQ(problem_of([&] {
              read.choice("mode", "sgbm", {"sgbm", "hh"});
            }),
            "mode: must be one of sgbm, hh, not 'fast'");
  EXPECT_EQ(problem_of([&] { read.numbers<int>("dims", 3); }),
            "dims: needs 3 values (or one for all), not 2");
  EXPECT_EQ(problem_of([&] { read.file("init"); }),
            "init: is empty; name a file, or leave the key out");
  EXPECT_EQ(problem_of([&] { read.list("list"); }), "list: must be a list of values");
  EXPECT_EQ(problem_of([&] { read.text("name", ""); }), "name: must be a single value");
  EXPECT_EQ(problem_of([] { reader(nlohmann::json::array()); }), ": must be a map of keys");
}

// A whole number too large for its key says so, rather than that it is no whole number.
TEST(SettingsReader, AnOutOfRangeWholeNumberIsNamedAsSuch) {
  SettingsReader read = reader({{"iters", "3000000000"},
                                {"seed", "18446744073709551616"},
                                {"hex", "0x10"},
                                {"negative", "-3"}});
  EXPECT_EQ(problem_of([&] { read.number<int>("iters", 0); }),
            "iters: '3000000000' is out of range (-2147483648 to 2147483647)");
  EXPECT_EQ(problem_of([&] { read.number<std::uint64_t>("seed", 0); }),
            "seed: '18446744073709551616' is out of range (0 to 18446744073709551615)");
  EXPECT_EQ(problem_of([&] { read.number<double>("hex", 0); }),
            "hex: '0x10' is not a finite number");
  EXPECT_EQ(problem_of([&] { read.number<std::uint64_t>("negative", 0); }),
            "negative: '-3' is not a whole number, 0 or more");
}

TEST(SettingsReader, ListsAreAListOrOneCommaSeparatedValue) {
  SettingsReader read = reader({{"weathers", "night,fog"},
                                {"taps", {"2", "5", "8", "11"}},
                                {"dims", 96},
                                {"mixed", "2,5,8,11"}});
  EXPECT_EQ(read.list("weathers"), (std::vector<std::string>{"night", "fog"}));
  EXPECT_EQ(read.numbers<int>("taps", 4), (std::vector<int>{2, 5, 8, 11}));
  EXPECT_EQ(read.numbers<int>("dims", 3), (std::vector<int>{96, 96, 96}));  // one for all
  EXPECT_EQ(read.numbers<int>("mixed", 4), (std::vector<int>{2, 5, 8, 11}));
  // One value written as a list, as --set crop=[320,96] gives it, and spaces after the commas.
  SettingsReader bracketed = reader({{"crop", "[320,96]"}, {"weathers", "night, fog"}});
  EXPECT_EQ(bracketed.numbers<int>("crop", 2), (std::vector<int>{320, 96}));
  EXPECT_EQ(bracketed.list("weathers"), (std::vector<std::string>{"night", "fog"}));
}

TEST(SettingsReader, KeysNobodyAskedForAreRefused) {
  SettingsReader read = reader({{"lr", "1e-4"}, {"stepz", "3"}, {"steps", "5"}});
  EXPECT_EQ(read.number<int>("steps", 0), 5);
  read.has("lr");  // asking counts as reading
  EXPECT_EQ(read.unread_keys(), std::vector<std::string>{"stepz"});
  EXPECT_EQ(problem_of([&] { read.refuse_unread_keys(); }), "stepz: unknown key");
}

TEST(SettingsReader, AFileReaderNamesTheFileAndTheKeysPlace) {
  SettingsReader read = file_settings_reader("recipe.yaml", {{"tau", "-1"}}, "loss");
  try {
    read.positive<double>("tau", 1.0);
    ADD_FAILURE() << "a negative tau was accepted";
  } catch (const FileError& error) {
    EXPECT_EQ(error.path(), "recipe.yaml");
    EXPECT_EQ(error.problem(), "loss.tau: must be positive");
  }
}

}  // namespace
}  // namespace rose::core

// The command-line flags of an option table: each row that can be given is one flag (or a
// positional argument), read by the row's own reader, with a problem naming the flag.

#include "option_flags.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "rose/core/error.h"

namespace rose::tools {
namespace {

struct Request {
  std::vector<std::string> files;
  int count = 2;
  bool verbose = false;
  std::vector<std::string> names;
  int stop_after = 0;
};

const core::OptionTable<Request>& request_options() {
  static const core::OptionTable<Request> table(
      "request", {
                     core::repeated_option("files", &Request::files, "Input files")
                         .given_by_position()
                         .required_option()
                         .value_shown_as("FILE"),
                     core::number_option("count", &Request::count, 1, 9, "How many"),
                     core::switch_option("verbose", &Request::verbose, "Say more"),
                     core::list_option("names", &Request::names, "Names"),
                     core::non_negative_option("stop_after", &Request::stop_after, "For tests")
                         .hidden_from_help(),
                 });
  return table;
}

// The request `command_line` gives, parsed by a command holding the table's flags.
std::shared_ptr<Request> parsed(const std::string& command_line) {
  CLI::App app("test");
  auto request = std::make_shared<Request>();
  add_option_flags(app, request_options(), request);
  app.parse(command_line);
  return request;
}

TEST(OptionFlags, EachRowIsAFlagOrAPositionalArgument) {
  const auto request = parsed("a.ckpt b,c.ckpt --count 5 --verbose --names x,y --stop-after 3");
  EXPECT_EQ(request->files, (std::vector<std::string>{"a.ckpt", "b,c.ckpt"}));  // commas kept
  EXPECT_EQ(request->count, 5);
  EXPECT_TRUE(request->verbose);
  EXPECT_EQ(request->names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(request->stop_after, 3);
  EXPECT_EQ(parsed("a.ckpt")->count, 2);  // the default
}

TEST(OptionFlags, AProblemNamesTheFlag) {
  try {
    parsed("a.ckpt --count 12");
    FAIL() << "--count 12 was taken";
  } catch (const core::UsageError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("--count: ", 0), 0u) << error.what();
  }
  EXPECT_THROW(parsed("a.ckpt --stop-after -1"), core::UsageError);
  EXPECT_THROW(parsed("a.ckpt --names \" \""), core::UsageError);
  EXPECT_THROW(parsed("--count 3"), CLI::RequiredError);  // no file
}

TEST(OptionFlags, TheHelpShowsDefaultsAndValueNamesButNoHiddenFlag) {
  CLI::App app("test");
  add_option_flags(app, request_options(), std::make_shared<Request>());
  const std::string help = app.help();
  EXPECT_NE(help.find("files FILE"), std::string::npos) << help;
  EXPECT_NE(help.find("--count INT=2"), std::string::npos) << help;
  EXPECT_EQ(help.find("stop-after"), std::string::npos) << help;
}

}  // namespace
}  // namespace rose::tools

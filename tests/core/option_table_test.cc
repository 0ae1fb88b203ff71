// An option table: one row per option serves the reader of a file or --set, the run record, the
// key listing of messages and the docs' table.

#include "rose/core/option_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "rose/core/common_options.h"

namespace rose::core {
namespace {

using nlohmann::json;

enum class Shape { kRound, kSquare };

Shape shape_from_name(const std::string& name) {
  if (name == "round") return Shape::kRound;
  if (name == "square") return Shape::kSquare;
  throw std::invalid_argument("unknown shape '" + name + "' (round, square)");
}

std::string shape_name(Shape shape) { return shape == Shape::kRound ? "round" : "square"; }

struct Brush {
  int radius = 3;
  double opacity = 0.5;
  bool soft = false;
  std::string colour = "red";
  Shape shape = Shape::kRound;
  std::array<int, 2> offset{0, 0};
  std::vector<std::string> layers;
  std::vector<std::string> params;
  int jobs = 0;
  std::optional<Shard> shard;
};

const OptionTable<Brush>& brush_options() {
  static const OptionTable<Brush> table(
      "brush",
      {
          number_option("radius", &Brush::radius, 1, 64, "Radius in pixels"),
          positive_option("opacity", &Brush::opacity, "Opacity | alpha"),
          switch_option("soft", &Brush::soft, "Soft edges"),
          choice_option("colour", &Brush::colour, {"red", "blue"}, "Colour"),
          named_option("shape", &Brush::shape, shape_from_name, shape_name, "Tip"),
          numbers_option("offset", &Brush::offset, "Offset x, y"),
          list_option("layers", &Brush::layers, "Layers to paint"),
          repeated_option("params", &Brush::params, "key=value").named_on_command_line("param"),
          jobs_option(&Brush::jobs),
          shard_option(&Brush::shard),
          resolved_value<Brush>(
              "area", [](const Brush& brush) { return json(3.0 * brush.radius * brush.radius); }),
      });
  return table;
}

SettingsReader reader(json settings) {
  return SettingsReader(std::move(settings),
                        [](const std::string& key, const std::string& problem) {
                          throw std::invalid_argument(key + ": " + problem);
                        });
}

TEST(OptionTable, ReadsEveryRowItKnowsAndLeavesTheRestToTheCaller) {
  Brush brush;
  SettingsReader from = reader({{"radius", "7"},
                                {"opacity", 0.25},
                                {"soft", "yes"},
                                {"colour", "blue"},
                                {"shape", "square"},
                                {"offset", "2"},
                                {"layers", "a, b"},
                                {"params", json::array({"x=1,2", "y=3"})},
                                {"shard", "1/4"},
                                {"typo", 1}});
  brush_options().read(from, brush);
  EXPECT_EQ(brush.radius, 7);
  EXPECT_DOUBLE_EQ(brush.opacity, 0.25);
  EXPECT_TRUE(brush.soft);
  EXPECT_EQ(brush.colour, "blue");
  EXPECT_EQ(brush.shape, Shape::kSquare);
  EXPECT_EQ(brush.offset, (std::array<int, 2>{2, 2}));
  EXPECT_EQ(brush.layers, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(brush.params, (std::vector<std::string>{"x=1,2", "y=3"}));  // commas kept
  ASSERT_TRUE(brush.shard);
  EXPECT_EQ(brush.shard->text(), "1/4");
  EXPECT_EQ(from.unread_keys(), std::vector<std::string>{"typo"});
}

TEST(OptionTable, AbsentKeysKeepTheirValues) {
  Brush brush;
  brush.radius = 9;
  SettingsReader from = reader(json::object());
  brush_options().read(from, brush);
  EXPECT_EQ(brush.radius, 9);
  EXPECT_FALSE(brush.shard);
}

TEST(OptionTable, EachRowChecksItsValueByName) {
  const auto refused = [](json settings) {
    Brush brush;
    SettingsReader from = reader(std::move(settings));
    try {
      brush_options().read(from, brush);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(refused({{"radius", "65"}}).find("radius: "), std::string::npos);
  EXPECT_NE(refused({{"radius", "3.5"}}).find("radius: "), std::string::npos);
  EXPECT_NE(refused({{"opacity", "0"}}).find("opacity: "), std::string::npos);
  EXPECT_NE(refused({{"colour", "green"}}).find("red, blue"), std::string::npos);
  EXPECT_NE(refused({{"shape", "oval"}}).find("unknown shape 'oval'"), std::string::npos);
  EXPECT_NE(refused({{"offset", "1,2,3"}}).find("offset: "), std::string::npos);
  EXPECT_NE(refused({{"shard", "4/4"}}).find("'4/4' is not i/N"), std::string::npos);
  EXPECT_NE(refused({{"jobs", "-1"}}).find("jobs: "), std::string::npos);
  EXPECT_NE(refused({{"soft", "maybe"}}).find("soft: "), std::string::npos);
}

TEST(OptionTable, TheRecordHoldsTheRecordedRowsAndTheResolvedValues) {
  Brush brush;
  brush.radius = 2;
  brush.shard = Shard{0, 2};
  const json record = brush_options().record(brush);
  EXPECT_FALSE(record.contains("jobs"));  // not recorded
  EXPECT_EQ(record["radius"], 2);
  EXPECT_EQ(record["shape"], "round");
  EXPECT_EQ(record["offset"], json::array({0, 0}));
  EXPECT_EQ(record["shard"], "0/2");
  EXPECT_DOUBLE_EQ(record["area"].get<double>(), 12.0);
  EXPECT_EQ(brush_options().record(Brush{})["shard"], "");

  // What the record says reads back as the same brush.
  Brush copy;
  json given = record;
  given.erase("area");
  SettingsReader from = reader(given);
  brush_options().read(from, copy);
  EXPECT_EQ(brush_options().record(copy), record);
}

TEST(OptionTable, ListsItsKeysAndWritesItsDocsTable) {
  EXPECT_EQ(brush_options().keys(),
            "radius, opacity, soft, colour, shape, offset, layers, params, jobs, shard");
  const std::string flags = brush_options().markdown(true);
  EXPECT_NE(flags.find("| `--radius` | `3` | Radius in pixels |"), std::string::npos) << flags;
  EXPECT_NE(flags.find("| `--param` |"), std::string::npos) << flags;
  EXPECT_NE(flags.find("Opacity / alpha"), std::string::npos) << flags;  // no broken table
  EXPECT_EQ(flags.find("area"), std::string::npos) << flags;             // never given
  EXPECT_NE(brush_options().markdown(false).find("| `params` |"), std::string::npos);
}

TEST(OptionTable, AKeyDeclaredTwiceIsAMistakeOfTheTable) {
  EXPECT_THROW(OptionTable<Brush>("twice", {switch_option("soft", &Brush::soft, ""),
                                            switch_option("soft", &Brush::soft, "")}),
               std::logic_error);
}

TEST(OptionTable, FlagNamesComeFromTheKeys) {
  EXPECT_EQ(brush_options().find("radius")->flag_name(), "--radius");
  EXPECT_EQ(brush_options().find("params")->flag_name(), "--param");
  EXPECT_EQ(shard_option(&Brush::shard).flag_name(), "--shard");
  EXPECT_EQ(brush_options().find("nothing"), nullptr);
}

// A painting: a brush held as a member, its rows those of the brush's table; a name whose
// default is derived from the canvas, a required kind, and a stroke count a resumed painting may
// change.
struct Painting {
  std::string canvas = "linen";
  std::string name;
  std::optional<std::string> title;
  std::optional<std::string> varnish;
  std::string kind;
  int strokes = 10;
  Brush brush;
};

const OptionTable<Painting>& painting_options() {
  static const OptionTable<Painting> table("painting", [] {
    Option<Painting> name = make_option<Painting>(
        "name", "The painting's name; its canvas's when absent", OptionForm::kValue,
        [](SettingsReader& from, Painting& into) {
          into.name = from.text("name", into.canvas + "-painting");
        },
        [](const Painting& painting) { return json(painting.name); });
    name.derived_default = true;
    Option<Painting> kind = make_option<Painting>(
        "kind", "oil or water", OptionForm::kValue,
        [](SettingsReader& from, Painting& into) {
          into.kind = from.choice("kind", "", {"oil", "water"});
        },
        [](const Painting& painting) { return json(painting.kind); });
    kind.required = true;
    return std::vector<Option<Painting>>{
        text_option("canvas", &Painting::canvas, "Canvas"),
        std::move(name),
        std::move(kind),
        optional_text_option("title", &Painting::title, "Title"),
        optional_choice_option("varnish", &Painting::varnish, {"matt", "gloss"}, "Varnish"),
        number_option("strokes", &Painting::strokes, 1, 100, "Strokes").may_change_on_resume(),
        within(&Painting::brush, number_option("radius", &Brush::radius, 1, 64, "Brush radius")),
        within(&Painting::brush, switch_option("soft", &Brush::soft, "Soft brush")),
    };
  }());
  return table;
}

TEST(OptionTable, RowsOfAHeldStructReadAndWriteThroughTheirMember) {
  Painting painting;
  SettingsReader from = reader({{"kind", "oil"}, {"radius", "9"}, {"soft", true}});
  painting_options().read(from, painting);
  EXPECT_EQ(painting.brush.radius, 9);
  EXPECT_TRUE(painting.brush.soft);
  const json record = painting_options().record(painting);
  EXPECT_EQ(record["radius"], 9);
  EXPECT_EQ(record["soft"], true);
  EXPECT_EQ(painting_options().find("radius")->help, "Brush radius");
}

TEST(OptionTable, ARequiredOrDerivedRowReadsItsAbsence) {
  Painting painting;
  painting.canvas = "jute";
  SettingsReader from = reader({{"kind", "water"}});
  painting_options().read(from, painting);
  EXPECT_EQ(painting.name, "jute-painting");  // derived from what was read before it
  Painting unnamed;
  SettingsReader without_kind = reader(json::object());
  try {
    painting_options().read(without_kind, unnamed);
    FAIL() << "a painting without its required kind was read";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("kind: ", 0), 0u) << error.what();
  }
}

TEST(OptionTable, OptionalRowsAreNoneUntilGivenAndChoicesAreChecked) {
  Painting painting;
  SettingsReader from = reader({{"kind", "oil"}, {"title", "Dusk"}});
  painting_options().read(from, painting);
  EXPECT_EQ(painting.title, "Dusk");
  EXPECT_FALSE(painting.varnish);
  const json record = painting_options().record(painting);
  EXPECT_TRUE(record["varnish"].is_null());
  EXPECT_EQ(record["title"], "Dusk");
  SettingsReader glossy = reader({{"kind", "oil"}, {"varnish", "gloss"}});
  painting_options().read(glossy, painting);
  EXPECT_EQ(painting.varnish, "gloss");
  SettingsReader waxed = reader({{"kind", "oil"}, {"varnish", "wax"}});
  EXPECT_THROW(painting_options().read(waxed, painting), std::invalid_argument);
}

TEST(OptionTable, WhatAResumedRunMayChangeIsOutsideTheIdentityAndSaidInTheDocs) {
  EXPECT_FALSE(painting_options().find("strokes")->identity);
  EXPECT_TRUE(painting_options().find("radius")->identity);
  const std::string docs = painting_options().markdown(false);
  EXPECT_NE(docs.find("| Strokes (a resumed run may change it) |"), std::string::npos) << docs;
  EXPECT_NE(docs.find("| `kind` | `(required)` |"), std::string::npos) << docs;
}

TEST(OptionTable, APositionalRowIsNamedWithoutDashesAndAHiddenOneIsNotDocumented) {
  const OptionTable<Brush> table(
      "strokes", {
                     repeated_option("layers", &Brush::layers, "Layers").given_by_position(),
                     number_option("radius", &Brush::radius, 1, 64, "Radius").hidden_from_help(),
                     switch_option("soft", &Brush::soft, "Soft"),
                 });
  EXPECT_EQ(table.find("layers")->flag_name(), "layers");
  const std::string docs = table.markdown(true);
  EXPECT_NE(docs.find("| `layers` |"), std::string::npos) << docs;
  EXPECT_EQ(docs.find("radius"), std::string::npos) << docs;
  // Hidden from people only: a file or --set still gives it.
  Brush brush;
  SettingsReader from = reader({{"radius", 7}});
  table.read(from, brush);
  EXPECT_EQ(brush.radius, 7);
}

}  // namespace
}  // namespace rose::core

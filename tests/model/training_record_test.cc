// The toolkit's part of a checkpoint's training record: typed provenance and frames, read back as
// written, what an older record implies, and values of the wrong type refused by key.

#include "rose/model/training_record.h"

#include <gtest/gtest.h>

#include "rose/model/rose_config.h"

namespace rose::model {
namespace {

using nlohmann::json;

ModuleProvenance mixed_provenance() {
  ModuleProvenance provenance;
  provenance["cnet"] = ModuleSource{};
  mark_trained(provenance, "update_block", "self", "kitti-self");
  provenance["backbone"] = loaded_source("/weights/depth_anything_v2_vits.pth", "ab12");
  return provenance;
}

TEST(TrainingRecord, ReadsBackAsWrittenBesideOtherSections) {
  TrainingRecord record;
  record.step = 12;
  record.modules = mixed_provenance();
  data::TrainingExposure seen;
  seen.frames = {1, 0xfeedULL};
  seen.runs = {"kitti-self (self, 2 samples)"};
  record.seen = seen;
  json training = {{"recipe", {{"step", "self"}}}};
  write_training_record(record, training);
  EXPECT_EQ(training["recipe"]["step"], "self");  // the other sections stay

  const TrainingRecord again = training_record_from_json(training, to_json(RoseConfig{}));
  EXPECT_EQ(again.step, 12);
  ASSERT_TRUE(again.modules);
  EXPECT_EQ(*again.modules, mixed_provenance());
  ASSERT_TRUE(again.seen);
  EXPECT_EQ(again.seen->frames, seen.frames);
  EXPECT_EQ(again.seen->runs, seen.runs);
  EXPECT_EQ(describe_provenance(*again.modules),
            "backbone loaded (depth_anything_v2_vits.pth, sha256 ab12), cnet initial, "
            "update_block trained (self, kitti-self)");
}

TEST(TrainingRecord, AnOlderRecordReadsWithWhatItsRecipeImplies) {
  // Before provenance was recorded: a paper-variant pre-training never ran AFEM.
  const json pretraining = {{"step", 5}, {"recipe", {{"step", "pretrain"}}}};
  const TrainingRecord pretrained = training_record_from_json(pretraining, to_json(RoseConfig{}));
  ASSERT_TRUE(pretrained.modules);
  EXPECT_TRUE(has_initial_weights(*pretrained.modules, "enhance_block"));
  EXPECT_FALSE(pretrained.seen);  // not recorded: not known

  RoseConfig released;
  released.variant = RoseVariant::kReleased;
  EXPECT_FALSE(training_record_from_json(pretraining, to_json(released)).modules);
  EXPECT_FALSE(
      training_record_from_json({{"recipe", {{"step", "self"}}}}, to_json(RoseConfig{})).modules);
  EXPECT_EQ(training_record_from_json(json::object(), json::object()).step, 0);
}

TEST(TrainingRecord, AValueOfTheWrongTypeIsRefusedByKey) {
  for (const auto& [training, words] : std::vector<std::pair<json, std::string>>{
           {json::array(), "must be a map"},
           {{{"step", "ten"}}, "'step' must be a whole number"},
           {{{"step", -3}}, "'step' must be a whole number"},
           {{{"modules", {1, 2}}}, "modules: must be a map"},
           {{{"modules", {{"fnet", "loaded"}}}}, "'fnet' must be a map with a 'source'"},
           {{{"modules", {{"fnet", {{"source", "borrowed"}}}}}}, "'borrowed' is no source"},
           {{{"modules", {{"fnet", {{"source", "loaded"}, {"file", 3}}}}}}, "'file' must be text"},
           {{{"seen", 5}}, "'seen'"}}) {
    try {
      training_record_from_json(training, json::object());
      ADD_FAILURE() << training.dump();
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos)
          << training.dump() << ": " << error.what();
    }
  }
}

}  // namespace
}  // namespace rose::model

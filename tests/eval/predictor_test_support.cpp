#include "predictor_test_support.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include "rose/model/checkpoint.h"
#include "test_support.h"

namespace rose::testing {

std::filesystem::path write_network_checkpoint(const std::filesystem::path& path,
                                               const std::string& name,
                                               const nlohmann::json& config,
                                               torch::nn::Module& network) {
  model::Checkpoint checkpoint;
  checkpoint.network = name;
  checkpoint.config = config;
  checkpoint.weights = model::state_dict_of(network);
  model::save_checkpoint(path, checkpoint);
  return path;
}

void expect_every_pixel_predicted(eval::Predictor& predictor, cv::Size size) {
  eval::PredictionInput input;
  input.left = make_rgb_image(size.width, size.height, 1);
  input.right = make_rgb_image(size.width, size.height, 2);
  input.size = size;
  const eval::Prediction prediction = predictor.predict(input);
  EXPECT_EQ(prediction.disparity.size(), size);
  EXPECT_EQ(cv::countNonZero(prediction.disparity == prediction.disparity), size.area());
}

std::string index_sample_catalog(const std::filesystem::path& folder) {
  const std::string synth = ROSE_SYNTH_EXECUTABLE;
  const std::string db = (folder / "c.db").string();
  EXPECT_EQ(
      run_command(synth + " sample --out " + (folder / "s").string() + " --frames 2 --size 96x64")
          .exit_code,
      0);
  EXPECT_EQ(run_command(synth + " index --quiet --db " + db + " --dataset kitti2015 --root " +
                        (folder / "s").string())
                .exit_code,
            0);
  return db;
}

double total_absolute_error(const std::string& catalog, const std::string& name) {
  SQLite::Database database(catalog, SQLite::OPEN_READONLY);
  SQLite::Statement query(database,
                          "SELECT sum(c.abs_error_sum), count(*) FROM benchmark_counts c "
                          "JOIN benchmark_items i ON i.id = c.item_id "
                          "JOIN benchmarks b ON b.id = i.benchmark_id WHERE b.name = ?");
  query.bind(1, name);
  query.executeStep();
  EXPECT_GT(query.getColumn(1).getInt(), 0) << name;
  return query.getColumn(0).getDouble();
}

}  // namespace rose::testing

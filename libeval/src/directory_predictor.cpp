#include "directory_predictor.h"

#include "parameter_reader.h"
#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/eval/predictor_parameters.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

class DirectoryPredictor final : public Predictor {
 public:
  DirectoryPredictor(fs::path folder, double scale) : folder_(std::move(folder)), scale_(scale) {}

  std::string id() const override { return "dir"; }
  std::string version() const override {
    return folder_.string() + " (png scale " + std::to_string(scale_) + ")";
  }
  bool needs_images() const override { return false; }

  Prediction predict(const PredictionInput& input) override {
    const fs::path file = find_prediction(input.image_path);
    Prediction prediction;
    prediction.source = file.string();
    prediction.disparity = data::read_disparity(file, data::DisparityOptions{scale_});
    return prediction;
  }

 private:
  fs::path find_prediction(const std::string& image_path) const {
    const fs::path same_name = folder_ / image_path;
    if (fs::is_regular_file(same_name)) return same_name;
    for (const char* extension : {".png", ".pfm", ".npy"}) {
      fs::path candidate = same_name;
      candidate.replace_extension(extension);
      if (fs::is_regular_file(candidate)) return candidate;
    }
    throw core::FileError(same_name,
                          "no prediction file (looked for this name and the same stem "
                          "with .png, .pfm and .npy)");
  }

  fs::path folder_;
  double scale_;
};

}  // namespace

std::unique_ptr<Predictor> make_directory_predictor(const fs::path& folder,
                                                    const PredictorOptions& options) {
  if (!fs::is_directory(folder)) throw core::FileError(folder, "is not a folder of predictions");
  ParameterReader read("dir", options.parameters);
  const DirectoryParameters parameters = read.read(directory_parameter_options());
  read.reject_unused();
  return std::make_unique<DirectoryPredictor>(fs::absolute(folder).lexically_normal(),
                                              parameters.scale);
}

}  // namespace rose::eval

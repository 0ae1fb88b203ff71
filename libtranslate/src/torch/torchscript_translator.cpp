#include "rose/translate/torchscript_translator.h"

#include <algorithm>
#include <limits>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/core/procedural_noise.h"
#include "rose/data/rendition_name.h"
#include "rose/torchscript/torchscript_file.h"
#include "rose/translate/stereo_fuse.h"

namespace rose::translate {

namespace fs = std::filesystem;

namespace {

struct NetworkFeeding {
  double low = -1.0, high = 1.0;  // input_range
  int multiple_of = 8;
  std::optional<int> max_side;
  bool deterministic = false;
};

// The pairs' views that go through the network together, and the seed of that forward.
struct Forward {
  std::vector<std::pair<std::size_t, int>> views;  // (pair within the group, 0 left / 1 right)
  std::uint64_t seed = 0;
};

// Chunks of `per_forward` images. A network with randomness never shares a forward between pairs,
// and each forward of a pair takes a seed of its own from the pair's seed, so its bytes do not
// depend on which pairs were batched together.
std::vector<Forward> plan_forwards(std::size_t pairs, int per_forward, bool deterministic,
                                   const std::vector<std::uint64_t>& pair_seeds) {
  std::vector<Forward> forwards;
  const auto size = static_cast<std::size_t>(std::max(1, per_forward));
  for (std::size_t pair = 0; pair < pairs; ++pair)
    for (int view = 0; view < 2; ++view) {
      const bool starts_pair = view == 0 && !deterministic;
      if (forwards.empty() || forwards.back().views.size() >= size || starts_pair)
        forwards.push_back(
            {{}, view == 0 ? pair_seeds[pair] : core::mix_seed(pair_seeds[pair], 1)});
      forwards.back().views.emplace_back(pair, view);
    }
  return forwards;
}

// A size from rose.json: a whole number of pixels (8.5 or 1e12 would be cut to something else).
int whole_number(const fs::path& file, const nlohmann::json& metadata, const char* key,
                 int fallback) {
  if (!metadata.contains(key)) return fallback;
  const nlohmann::json& value = metadata[key];
  constexpr std::int64_t kLargest = 1 << 16;
  if (!value.is_number_integer() || value.get<std::int64_t>() < 1 ||
      value.get<std::int64_t>() > kLargest)
    throw core::FileError(file, std::string("rose.json: ") + key +
                                    " must be a whole number from 1 to " +
                                    std::to_string(kLargest));
  return value.get<int>();
}

NetworkFeeding read_feeding(const fs::path& file, const nlohmann::json& metadata) {
  NetworkFeeding feeding;
  try {
    if (metadata.contains("input_range")) {
      const auto& range = metadata["input_range"];
      if (!range.is_array() || range.size() != 2 ||
          !(range[0].get<double>() < range[1].get<double>()))
        throw core::FileError(file, "rose.json: input_range must be [low, high] with low < high");
      feeding.low = range[0].get<double>();
      feeding.high = range[1].get<double>();
    }
    feeding.multiple_of = whole_number(file, metadata, "multiple_of", feeding.multiple_of);
    feeding.deterministic = metadata.value("deterministic", false);
    if (metadata.contains("max_side") && !metadata["max_side"].is_null())
      feeding.max_side = whole_number(file, metadata, "max_side", 0);
  } catch (const nlohmann::json::exception& error) {
    throw core::FileError(file, std::string("rose.json: ") + error.what());
  }
  // Networks pad to multiples of 8 to 64; an image is downscaled to no fewer than 64 pixels.
  if (feeding.multiple_of < 1 || feeding.multiple_of > 512)
    throw core::FileError(file, "rose.json: multiple_of must be 1 to 512");
  if (feeding.max_side && *feeding.max_side < std::max(64, feeding.multiple_of))
    throw core::FileError(file, "rose.json: max_side must be at least 64 and at least multiple_of");
  return feeding;
}

// A name from rose.json (or its fallback, the file's stem for the network's name) that becomes
// part of a folder name: a plain name.
std::string metadata_name(const fs::path& file, const nlohmann::json& metadata, const char* key,
                          const std::string& fallback) {
  if (metadata.contains(key) && !metadata[key].is_string())
    throw core::FileError(file, std::string("rose.json: ") + key + " must be a string");
  const std::string name = metadata.contains(key) ? metadata[key].get<std::string>() : fallback;
  try {
    catalog::require_path_component(name, std::string("rose.json's ") + key);
  } catch (const core::UsageError& error) {
    throw core::FileError(file, error.what());
  }
  return name;
}

class TorchScriptTranslator final : public Translator {
 public:
  TorchScriptTranslator(fs::path path, torchscript::TorchScriptFile file, NetworkFeeding feeding,
                        std::string name, TorchScriptTranslatorOptions options)
      : path_(std::move(path)),
        file_(std::move(file)),
        feeding_(feeding),
        name_(std::move(name)),
        options_(options),
        images_per_forward_(options.images_per_forward > 0 ? options.images_per_forward
                            : file_.device.is_cuda()       ? std::numeric_limits<int>::max()
                                                           : 1) {}

  std::string id() const override { return "torchscript"; }
  std::string version() const override {
    std::string version = name_ + " xxh3:" + file_.content_hash;
    if (options_.stereo_fuse) version += " stereo-fuse:" + std::to_string(options_.fuse_blend_px);
    // Whether a pair's views share a forward changes a random network's draws.
    if (!feeding_.deterministic && images_per_forward_ == 1) version += " forward:view";
    return version;
  }
  bool needs_depth() const override { return options_.stereo_fuse; }

  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override {
    return translate_batch({&scene}, weather, {seed}).front();
  }

  std::vector<TranslatedPair> translate_batch(
      const std::vector<const StereoScene*>& scenes, const WeatherSpec&,
      const std::vector<std::uint64_t>& seeds) const override {
    // Pairs of one size share a forward; others (rare within a dataset) get their own.
    std::vector<TranslatedPair> pairs(scenes.size());
    std::vector<bool> done(scenes.size(), false);
    for (std::size_t first = 0; first < scenes.size(); ++first) {
      if (done[first]) continue;
      std::vector<std::size_t> group;
      for (std::size_t i = first; i < scenes.size(); ++i)
        if (!done[i] && scenes[i]->left.size() == scenes[first]->left.size()) {
          group.push_back(i);
          done[i] = true;
        }
      std::vector<std::uint64_t> group_seeds;
      for (const std::size_t i : group) group_seeds.push_back(seeds.at(i));
      for (const Forward& forward :
           plan_forwards(group.size(), images_per_forward_, feeding_.deterministic, group_seeds)) {
        std::vector<cv::Mat> images;
        for (const auto& [k, view] : forward.views) {
          const StereoScene& scene = *scenes[group[k]];
          images.push_back(to_network_size(view == 0 ? scene.left : scene.right));
        }
        const std::vector<cv::Mat> translated =
            run_network(images, scenes[first]->left.size(), forward.seed);
        for (std::size_t n = 0; n < forward.views.size(); ++n) {
          const auto& [k, view] = forward.views[n];
          (view == 0 ? pairs[group[k]].left : pairs[group[k]].right) = translated[n];
        }
      }
      for (std::size_t k = 0; k < group.size(); ++k) {
        const StereoScene& scene = *scenes[group[k]];
        TranslatedPair& pair = pairs[group[k]];
        if (options_.stereo_fuse)
          pair.right = fuse_right_view(pair.left, pair.right, scene.right_disparity,
                                       scene.left_ground_truth, options_.fuse_blend_px);
      }
    }
    return pairs;
  }

 private:
  // Downscaled so that the long side is at most max_side, the aspect ratio kept.
  cv::Mat to_network_size(const cv::Mat& image) const {
    const int long_side = std::max(image.cols, image.rows);
    if (!feeding_.max_side || long_side <= *feeding_.max_side) return image;
    const double scale = static_cast<double>(*feeding_.max_side) / long_side;
    cv::Mat resized;
    cv::resize(image, resized,
               cv::Size(std::max(1, static_cast<int>(std::lround(image.cols * scale))),
                        std::max(1, static_cast<int>(std::lround(image.rows * scale)))),
               0, 0, cv::INTER_AREA);
    return resized;
  }

  std::vector<cv::Mat> run_network(const std::vector<cv::Mat>& images, cv::Size original,
                                   std::uint64_t seed) const {
    const int height = images.front().rows, width = images.front().cols;
    const double scale = (feeding_.high - feeding_.low) / 255.0;
    torch::Tensor output;
    {
      std::lock_guard<std::mutex> lock(forward_mutex_);
      torch::NoGradGuard no_grad;
      torch::manual_seed(seed);
      torch::Tensor input = torchscript::images_to_tensor(images).mul(scale).add(feeding_.low);
      input =
          torchscript::pad_to_multiple(input, feeding_.multiple_of, torchscript::PadMode::kReflect)
              .to(file_.device, file_.dtype);
      const torch::jit::IValue result = torchscript::run_forward(file_, path_, {input});
      if (!result.isTensor())
        throw core::FileError(path_, "forward returned " + result.tagKind() + ", not a tensor");
      output = result.toTensor();
      if (output.sizes() != input.sizes())
        throw core::FileError(path_, "forward returned shape " + torchscript::shape_of(output) +
                                         " for an input of shape " + torchscript::shape_of(input));
      output = output.to(torch::kCPU, torch::kFloat);
    }
    check_range(output);
    output = output.slice(2, 0, height).slice(3, 0, width).sub(feeding_.low).div(scale);
    std::vector<cv::Mat> translated;
    for (std::int64_t i = 0; i < output.size(0); ++i) {
      cv::Mat image = torchscript::tensor_to_image(output[i]);
      if (image.size() != original) cv::resize(image, image, original, 0, 0, cv::INTER_CUBIC);
      translated.push_back(image);
    }
    return translated;
  }

  // Outputs must be finite and stay in the input range (a little overshoot is clamped later).
  void check_range(const torch::Tensor& output) const {
    if (!torch::isfinite(output).all().item<bool>())
      throw core::FileError(path_, "forward returned non-finite values");
    const double margin = 0.1 * (feeding_.high - feeding_.low);
    const double low = output.min().item<double>(), high = output.max().item<double>();
    if (low < feeding_.low - margin || high > feeding_.high + margin)
      throw core::FileError(path_, "forward returned values in [" + std::to_string(low) + ", " +
                                       std::to_string(high) + "], outside its input range [" +
                                       std::to_string(feeding_.low) + ", " +
                                       std::to_string(feeding_.high) + "]");
  }

  fs::path path_;
  mutable torchscript::TorchScriptFile file_;  // forward() is not const; calls hold the mutex
  NetworkFeeding feeding_;
  std::string name_;
  TorchScriptTranslatorOptions options_;
  int images_per_forward_;
  mutable std::mutex forward_mutex_;
};

}  // namespace

LoadedTranslator load_torchscript_translator(const fs::path& path,
                                             const TorchScriptTranslatorOptions& options,
                                             std::ostream* warnings) {
  torchscript::set_torch_threads(options.threads);
  torchscript::TorchScriptFile file = torchscript::load_torchscript_file(path, options.device);
  file.forward_limit_s = options.forward_limit_s;
  if (!file.has_metadata && warnings)
    *warnings << "warning: " << path.string()
              << " has no rose.json; assuming input_range [-1, 1], multiple_of 8, no max_side, "
                 "weather 'translated'\n";
  const NetworkFeeding feeding = read_feeding(path, file.metadata);
  LoadedTranslator loaded;
  loaded.name = metadata_name(path, file.metadata, "name", path.stem().string());
  loaded.weather = metadata_name(path, file.metadata, "weather", "translated");
  try {
    data::network_rendition_name(loaded.weather, loaded.name);  // names that make one folder
  } catch (const core::UsageError& error) {
    throw core::FileError(path, std::string("rose.json: ") + error.what());
  }
  loaded.preferred_batch = file.device.is_cuda() ? 4 : 1;
  loaded.translator =
      std::make_unique<TorchScriptTranslator>(path, std::move(file), feeding, loaded.name, options);
  return loaded;
}

}  // namespace rose::translate

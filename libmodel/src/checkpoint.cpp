#include "rose/model/checkpoint.h"

#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/data/tensor_container.h"
#include "rose/data/training_exposure.h"
#include "rose/model/legacy_checkpoint.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/rose_config.h"
#include "rose/model/training_record.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "rose-checkpoint";
// 3: the header carries seen_hash, the hash of the training record's "seen".
constexpr int kFormatVersion = 3;
constexpr int kFirstVersionWithSeenHash = 3;
constexpr const char* kWeights = "weights";
constexpr const char* kOptimizer = "optimizer";

const std::vector<std::pair<torch::Dtype, const char*>>& dtype_names() {
  static const std::vector<std::pair<torch::Dtype, const char*>> names = {
      {torch::kFloat, "float32"},  {torch::kHalf, "float16"}, {torch::kBFloat16, "bfloat16"},
      {torch::kDouble, "float64"}, {torch::kLong, "int64"},   {torch::kInt, "int32"},
      {torch::kShort, "int16"},    {torch::kChar, "int8"},    {torch::kByte, "uint8"},
      {torch::kBool, "bool"}};
  return names;
}

std::string dtype_name(const fs::path& path, const std::string& tensor, torch::Dtype dtype) {
  for (const auto& [type, name] : dtype_names())
    if (type == dtype) return name;
  throw core::FileError(
      path, "cannot store the tensor " + tensor + " of type " + std::string(c10::toString(dtype)));
}

torch::Dtype dtype_of(const std::string& name) {
  for (const auto& [type, known] : dtype_names())
    if (name == known) return type;
  return torch::kFloat;  // the container refuses names it does not know before this is asked
}

// The toolkit's part of the training record, checked; throws FileError naming `path`.
template <typename Read>
TrainingRecord checked_training_record(const fs::path& path, Read read) {
  try {
    return read();
  } catch (const NewerVersionError& error) {
    throw core::NewerFormatError(path, std::string("its training record: ") + error.what());
  } catch (const std::invalid_argument& error) {
    throw core::FileError(path, std::string("its training record: ") + error.what());
  }
}

// A header is data anyone may have edited (its hash is no signature): what the readers use must
// have the type they use it as, so that every reader refuses a wrong value naming the file.
void check_header(const fs::path& path, const Checkpoint& checkpoint) {
  try {
    if (checkpoint.network == "rose")
      rose_config_from_json(checkpoint.config);
    else if (checkpoint.network == "raft-stereo")
      raft_stereo_config_from_json(checkpoint.config);
    else
      throw core::FileError(path, "a checkpoint of an unknown network '" + checkpoint.network +
                                      "' (rose or raft-stereo)");
  } catch (const std::invalid_argument& error) {
    throw core::FileError(path, std::string("its network configuration: ") + error.what());
  }
  // rose-train's own sections are read by it (training_state.h); every reader refuses them when
  // they are not even maps.
  for (const char* key : {"recipe", "validation", "status"})
    if (checkpoint.training.contains(key) && !checkpoint.training[key].is_object())
      throw core::FileError(
          path, std::string("its training record: '") + key + "' must be a map of keys");
  checked_training_record(path, [&] { return training_record_of(checkpoint); });
}

}  // namespace

std::string weights_hash(const StateDict& weights) {
  std::string digest;
  for (const auto& [name, tensor] : weights) {
    const torch::Tensor bytes = tensor.detach().to(torch::kCPU).contiguous();
    std::ostringstream header;
    header << name << '|' << bytes.scalar_type() << '|' << bytes.sizes() << '|';
    digest += header.str();
    digest += core::hash_to_hex(core::hash_bytes(std::string_view(
        static_cast<const char*>(bytes.data_ptr()), bytes.numel() * bytes.element_size())));
  }
  return core::hash_to_hex(core::hash_bytes(digest));
}

std::string exposure_hash(const nlohmann::json& training) {
  const nlohmann::json seen =
      training.is_object() ? training.value("seen", nlohmann::json()) : nlohmann::json();
  return core::hash_to_hex(core::hash_bytes(seen.dump()));
}

std::string save_checkpoint(const fs::path& path, const Checkpoint& checkpoint) {
  const std::string hash = weights_hash(checkpoint.weights);
  const nlohmann::json content = {{"format", kFormat},
                                  {"version", kFormatVersion},
                                  {"network", checkpoint.network},
                                  {"config", checkpoint.config},
                                  {"training", checkpoint.training},
                                  {"weights_hash", hash},
                                  {"seen_hash", exposure_hash(checkpoint.training)}};
  std::vector<torch::Tensor> held;  // contiguous CPU copies, alive until written
  std::vector<data::TensorToWrite> tensors;
  for (const auto& [group, dict] :
       {std::pair{kWeights, &checkpoint.weights}, std::pair{kOptimizer, &checkpoint.optimizer}}) {
    for (const auto& [name, tensor] : *dict) {
      held.push_back(tensor.detach().to(torch::kCPU).contiguous());
      data::TensorToWrite item;
      item.description.group = group;
      item.description.name = name;
      item.description.dtype = dtype_name(path, name, held.back().scalar_type());
      item.description.shape.assign(held.back().sizes().begin(), held.back().sizes().end());
      item.data = held.back().data_ptr();
      tensors.push_back(std::move(item));
    }
  }
  data::write_tensor_container(path, content, tensors);
  return hash;
}

bool is_toolkit_checkpoint(const fs::path& path) { return data::is_tensor_container(path); }

std::int64_t checkpoint_step(const fs::path& path) {
  if (!data::is_tensor_container(path)) refuse_legacy_checkpoint(path);
  const nlohmann::json content = data::read_tensor_container_content(path);
  if (!content.is_object() || content.value("format", nlohmann::json()) != kFormat)
    throw core::FileError(path, "not a rose checkpoint (its content is of another kind)");
  const nlohmann::json training = content.value("training", nlohmann::json::object());
  if (!training.is_object()) throw core::FileError(path, "its training record is not an object");
  return checked_training_record(path, [&] { return training_record_version_and_step(training); })
      .step;
}

Checkpoint load_checkpoint(const fs::path& path) {
  if (!data::is_tensor_container(path)) refuse_legacy_checkpoint(path);
  Checkpoint checkpoint;
  const nlohmann::json content =
      data::read_tensor_container(path, [&](const data::ContainedTensor& described) -> void* {
        StateDict& dict = described.group == kWeights ? checkpoint.weights : checkpoint.optimizer;
        if (described.group != kWeights && described.group != kOptimizer)
          throw core::FileError(path,
                                "it holds tensors of an unknown kind '" + described.group + "'");
        torch::Tensor tensor = torch::empty(described.shape, dtype_of(described.dtype));
        dict[described.name] = tensor;
        return tensor.data_ptr();
      });
  if (!content.is_object() || content.value("format", nlohmann::json()) != kFormat)
    throw core::FileError(path, "not a rose checkpoint (its content is of another kind)");
  std::string recorded;
  int version = 0;
  try {
    version = content.at("version").get<int>();
    if (version > kFormatVersion)
      throw core::NewerFormatError(
          path, "checkpoint format version " + std::to_string(content["version"].get<int>()) +
                    " is newer than this toolkit reads; update the toolkit");
    checkpoint.network = content.at("network").get<std::string>();
    checkpoint.config = content.at("config");
    checkpoint.training = content.at("training");
    recorded = content.at("weights_hash").get<std::string>();
    if (!checkpoint.config.is_object() || !checkpoint.training.is_object())
      throw core::FileError(path, "its network configuration or training record is not an object");
  } catch (const nlohmann::json::exception&) {
    throw core::FileError(path,
                          "its header lacks the version, network, configuration, training "
                          "record or weights hash, or holds them as the wrong types");
  }
  check_header(path, checkpoint);
  // Whenever there is one, and from format 3 on always.
  if ((version >= kFirstVersionWithSeenHash || content.contains("seen_hash")) &&
      content.value("seen_hash", nlohmann::json()) != exposure_hash(checkpoint.training))
    throw core::FileError(path,
                          "its record of the frames it trained on does not match its "
                          "recorded hash (an altered file)");
  if (weights_hash(checkpoint.weights) != recorded)
    throw core::FileError(path, "the weights do not match their recorded hash " + recorded +
                                    " (a damaged or altered file)");
  return checkpoint;
}

}  // namespace rose::model

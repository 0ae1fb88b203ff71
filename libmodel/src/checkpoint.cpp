#include "rose/model/checkpoint.h"

#include "rose/data/atomic_file.h"
#include "rose/data/error.h"
#include "rose/data/hashing.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "rose-checkpoint";
constexpr int kFormatVersion = 1;

}  // namespace

std::string weights_hash(const StateDict& weights) {
  std::string digest;
  for (const auto& [name, tensor] : weights) {
    const torch::Tensor bytes = tensor.detach().to(torch::kCPU).contiguous();
    std::ostringstream header;
    header << name << '|' << bytes.scalar_type() << '|' << bytes.sizes() << '|';
    digest += header.str();
    digest += data::hash_to_hex(data::hash_bytes(std::string_view(
        static_cast<const char*>(bytes.data_ptr()), bytes.numel() * bytes.element_size())));
  }
  return data::hash_to_hex(data::hash_bytes(digest));
}

void save_checkpoint(const fs::path& path, const Checkpoint& checkpoint) {
  nlohmann::json header = {{"format", kFormat},
                           {"version", kFormatVersion},
                           {"network", checkpoint.network},
                           {"config", checkpoint.config},
                           {"training", checkpoint.training},
                           {"weights_hash", weights_hash(checkpoint.weights)},
                           {"tensors", nlohmann::json::array()},
                           {"optimizer_tensors", nlohmann::json::array()}};
  torch::serialize::OutputArchive archive;
  std::size_t index = 0;
  for (const auto& [name, tensor] : checkpoint.weights) {
    // Archive keys may not hold dots: tensors are numbered, their names are in the header.
    header["tensors"].push_back(name);
    archive.write("t" + std::to_string(index++), tensor.detach().to(torch::kCPU), true);
  }
  index = 0;
  for (const auto& [name, tensor] : checkpoint.optimizer) {
    header["optimizer_tensors"].push_back(name);
    archive.write("o" + std::to_string(index++), tensor.detach().to(torch::kCPU), true);
  }
  archive.write("header", c10::IValue(header.dump()));
  data::write_atomically(path, [&](const fs::path& temporary) {
    try {
      archive.save_to(temporary.string());
    } catch (const c10::Error& error) {
      throw data::FileError(path, std::string("cannot write the checkpoint: ") +
                                      error.what_without_backtrace());
    }
  });
}

Checkpoint load_checkpoint(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw data::FileError(path, "no such checkpoint file");
  torch::serialize::InputArchive archive;
  nlohmann::json header;
  try {
    archive.load_from(path.string(), torch::kCPU);
    c10::IValue text;
    archive.read("header", text);
    header = nlohmann::json::parse(text.toStringRef());
  } catch (const std::exception& error) {
    throw data::FileError(path, "not a rose checkpoint (.ckpt written by this toolkit)");
  }
  if (header.value("format", "") != kFormat)
    throw data::FileError(path, "not a rose checkpoint (.ckpt written by this toolkit)");
  if (header.value("version", 0) > kFormatVersion)
    throw data::FileError(path, "checkpoint format version " +
                                    std::to_string(header.value("version", 0)) +
                                    " is newer than this toolkit reads; update the toolkit");
  Checkpoint checkpoint;
  checkpoint.network = header.value("network", "");
  checkpoint.config = header.value("config", nlohmann::json::object());
  checkpoint.training = header.value("training", nlohmann::json::object());
  std::size_t index = 0;
  for (const auto& name : header.at("tensors")) {
    torch::Tensor tensor;
    if (!archive.try_read("t" + std::to_string(index++), tensor, true))
      throw data::FileError(path, "the checkpoint lacks the tensor of " + name.get<std::string>());
    checkpoint.weights[name.get<std::string>()] = tensor;
  }
  index = 0;
  for (const auto& name : header.value("optimizer_tensors", nlohmann::json::array())) {
    torch::Tensor tensor;
    if (!archive.try_read("o" + std::to_string(index++), tensor, true))
      throw data::FileError(path, "the checkpoint lacks the optimiser state " +
                                      name.get<std::string>());
    checkpoint.optimizer[name.get<std::string>()] = tensor;
  }
  const std::string recorded = header.value("weights_hash", "");
  if (weights_hash(checkpoint.weights) != recorded)
    throw data::FileError(path, "the weights do not match their recorded hash " + recorded +
                                    " (a damaged or altered file)");
  return checkpoint;
}

}  // namespace rose::model

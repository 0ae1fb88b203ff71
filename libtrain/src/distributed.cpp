#include "rose/train/distributed.h"

// c10d declares ProcessGroupGloo only under USE_C10D_GLOO, which LibTorch's CMake config defines
// for every target that links it (Debian's libtorch is built with Gloo; libgloo-dev has the
// headers).
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
// And ProcessGroupNCCL only under USE_C10D_NCCL: a CUDA LibTorch built with NCCL defines it.
#include <chrono>
#include <cstdlib>
#include <string>
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include "rose/core/error.h"
#include "rose/core/setting_text.h"
#include "rose/train/gradient_averager.h"

namespace rose::train {

namespace {

std::string environment(const char* name, const std::string& fallback = "") {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : fallback;
}

int environment_integer(const char* name, int fallback) {
  const std::string text = environment(name);
  if (text.empty()) return fallback;
  if (const std::optional<int> value = core::whole_number<int>(text)) return *value;
  throw core::UsageError(std::string(name) + "='" + text + "' is not an integer");
}

// Gradients are all-reduced in buckets of about this many bytes: one call per bucket instead of
// one per parameter, without a second copy of the whole model.
constexpr std::int64_t kBucketBytes = 32 << 20;

class GroupAverager final : public GradientAverager {
 public:
  // `agent_store`: torch.distributed.run's agent already serves the store on the port (it sets
  // TORCHELASTIC_USE_AGENT_STORE); every process is then a client, its keys under the restart's
  // prefix as PyTorch's own env:// rendezvous does.
  // `rendezvous_s`: how long the processes wait for each other to join; `timeout_s`: how long a
  // collective may take once they have.
  // `device`: where the gradients are. A GPU's go through NCCL where the build has it, otherwise
  // through Gloo via host memory.
  GroupAverager(int rank, int world_size, const std::string& address, int port, int rendezvous_s,
                int timeout_s, bool agent_store, int restart, const torch::Device& device)
      : rank_(rank), world_size_(world_size), timeout_(std::chrono::seconds(timeout_s)) {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<std::uint16_t>(port);
    store_options.isServer = rank == 0 && !agent_store;
    store_options.numWorkers = static_cast<std::size_t>(world_size);
    store_options.waitWorkers = false;  // the rendezvous below waits, for a bounded time
    store_options.timeout = std::chrono::seconds(rendezvous_s);
    std::string missing;
    try {
      c10::intrusive_ptr<c10d::Store> tcp =
          c10::make_intrusive<c10d::TCPStore>(address, store_options);
      store_ = tcp;
      if (agent_store)
        store_ = c10::make_intrusive<c10d::PrefixStore>(
            "/worker/attempt_" + std::to_string(restart), tcp);
      // Every rank says it is here and waits for all the others: then the group connects at once.
      std::vector<std::string> joined;
      for (int other = 0; other < world_size; ++other)
        joined.push_back("rose/joined/" + std::to_string(other));
      store_->set(joined[static_cast<std::size_t>(rank)], std::vector<std::uint8_t>{1});
      try {
        store_->wait(joined, std::chrono::seconds(rendezvous_s));
      } catch (const std::exception&) {
        for (int other = 0; other < world_size; ++other)
          if (!store_->check({joined[static_cast<std::size_t>(other)]}))
            missing += (missing.empty() ? "" : ", ") + std::to_string(other);
        throw;
      }
#ifdef USE_C10D_NCCL
      if (device.is_cuda()) {
        auto nccl = c10d::ProcessGroupNCCL::Options::create();
        nccl->timeout = timeout_;
        group_ = c10::make_intrusive<c10d::ProcessGroupNCCL>(store_, rank, world_size, nccl);
        return;
      }
#endif
      stage_on_host_ = device.is_cuda();
      auto options = c10d::ProcessGroupGloo::Options::create();
      options->timeout = timeout_;
      const bool loopback = address == "127.0.0.1" || address == "localhost";
      options->devices.push_back(loopback
                                     ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                     : c10d::ProcessGroupGloo::createDefaultDevice());
      group_ = c10::make_intrusive<c10d::ProcessGroupGloo>(store_, rank, world_size, options);
    } catch (const std::exception& error) {
      const std::string where = address + ":" + std::to_string(port);
      const std::string waited = " within " + std::to_string(rendezvous_s) +
                                 " s (ROSE_RENDEZVOUS_TIMEOUT_S sets the wait)";
      std::string problem;
      if (!missing.empty())
        problem = (missing.find(',') == std::string::npos ? "rank " : "ranks ") + missing +
                  " did not join at " + where + waited +
                  "; did they start, with the same MASTER_ADDR, MASTER_PORT and WORLD_SIZE?";
      else if (rank == 0)
        problem = "cannot hold the rendezvous at " + where + waited;
      else
        problem = "cannot join rank 0 at " + where + waited +
                  "; is rank 0 running and the address reachable from here?";
      throw core::UsageError("rank " + std::to_string(rank) + " of " + std::to_string(world_size) +
                             ": " + problem + " (" + short_message(error) + ")");
    }
  }

  int rank() const override { return rank_; }
  int world_size() const override { return world_size_; }

  void average(std::vector<torch::Tensor>& gradients) override {
    std::size_t first = 0;
    while (first < gradients.size()) {
      std::size_t last = first;
      std::int64_t bytes = 0;
      std::vector<torch::Tensor> flat;
      while (last < gradients.size() && (last == first || bytes < kBucketBytes)) {
        flat.push_back(gradients[last].reshape({-1}));
        bytes += gradients[last].numel() * gradients[last].element_size();
        ++last;
      }
      std::vector<torch::Tensor> bucket{torch::cat(flat)};
      if (stage_on_host_) bucket[0] = bucket[0].to(torch::kCPU);  // Gloo reduces host memory
      wait(group_->allreduce(bucket), "all-reduce the gradients");
      bucket[0].div_(world_size_);
      std::int64_t offset = 0;
      for (std::size_t i = first; i < last; ++i) {
        const std::int64_t count = gradients[i].numel();
        gradients[i].copy_(bucket[0].slice(0, offset, offset + count).view_as(gradients[i]));
        offset += count;
      }
      first = last;
    }
  }

  void barrier() override { wait(group_->barrier(), "meet the other processes"); }

 private:
  static std::string short_message(const std::exception& error) {
    const auto* c10_error = dynamic_cast<const c10::Error*>(&error);
    return c10_error ? c10_error->what_without_backtrace() : error.what();
  }

  void wait(const c10::intrusive_ptr<c10d::Work>& work, const std::string& what) {
    try {
      work->wait(timeout_);
    } catch (const std::exception& error) {
      throw std::runtime_error(
          "rank " + std::to_string(rank_) + " of " + std::to_string(world_size_) + ": could not " +
          what + " (another process stopped or is unreachable): " + short_message(error));
    }
  }

  int rank_, world_size_;
  std::chrono::milliseconds timeout_;
  c10::intrusive_ptr<c10d::Store> store_;
  c10::intrusive_ptr<c10d::ProcessGroup> group_;
  bool stage_on_host_ = false;
};

}  // namespace

int rank_from_environment() {
  return environment_integer("WORLD_SIZE", 1) > 1 ? environment_integer("RANK", 0) : 0;
}

std::shared_ptr<GradientAverager> averager_from_environment(std::ostream& log,
                                                            const torch::Device& device) {
  const int world_size = environment_integer("WORLD_SIZE", 1);
  if (world_size < 1)
    throw core::UsageError("WORLD_SIZE='" + environment("WORLD_SIZE") +
                           "' is not a number of processes (1 or more)");
  if (world_size == 1) {
    if (!environment("RANK").empty() && environment_integer("RANK", 0) != 0)
      throw core::UsageError("RANK=" + environment("RANK") +
                             " with WORLD_SIZE 1: a single process is rank 0");
    return std::make_shared<LocalAverager>();
  }
  const int rank = environment_integer("RANK", -1);
  if (rank < 0 || rank >= world_size)
    throw core::UsageError("RANK must be set to 0.." + std::to_string(world_size - 1) +
                           " when WORLD_SIZE is " + std::to_string(world_size));
  const std::string address = environment("MASTER_ADDR");
  const int port = environment_integer("MASTER_PORT", 0);
  if (address.empty() || environment("MASTER_PORT").empty())
    throw core::UsageError(
        "MASTER_ADDR and MASTER_PORT must be set for distributed training "
        "(python3 -m torch.distributed.run sets them)");
  if (port <= 0 || port > 65535)
    throw core::UsageError("MASTER_PORT='" + environment("MASTER_PORT") +
                           "' is not a port (1-65535)");
  if (rank == 0)
    log << "distributed: " << world_size << " processes, rendezvous at " << address << ":" << port
        << '\n';
  const bool agent_store = environment("TORCHELASTIC_USE_AGENT_STORE") == "True";
  const int timeout_s = environment_integer("ROSE_DISTRIBUTED_TIMEOUT_S", 1800);
  if (timeout_s <= 0) throw core::UsageError("ROSE_DISTRIBUTED_TIMEOUT_S must be positive");
  const int rendezvous_s = environment_integer("ROSE_RENDEZVOUS_TIMEOUT_S", 300);
  if (rendezvous_s <= 0) throw core::UsageError("ROSE_RENDEZVOUS_TIMEOUT_S must be positive");
  return std::make_shared<GroupAverager>(
      rank, world_size, address, port, rendezvous_s, timeout_s, agent_store,
      environment_integer("TORCHELASTIC_RESTART_COUNT", 0), device);
}

}  // namespace rose::train

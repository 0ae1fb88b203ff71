// Data-parallel gradients: two processes that meet through the environment's rendezvous end with
// the mean of their gradients, across more than one all-reduce bucket, and a wrong environment is
// a usage error that names the variable.

#include "rose/train/gradient_averager.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

#include "rose/core/error.h"
#include "rose/train/distributed.h"

namespace rose::train {
namespace {

// A port nobody listens on now (the kernel's choice for a socket bound to port 0).
int free_port() {
  const int socket_fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  ::bind(socket_fd, reinterpret_cast<sockaddr*>(&address), size);
  ::getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &size);
  ::close(socket_fd);
  return ntohs(address.sin_port);
}

// Sets the variables for its lifetime and puts the old values back.
class Environment {
 public:
  explicit Environment(const std::map<std::string, std::string>& values) {
    for (const auto& [name, value] : values) {
      const char* before = std::getenv(name.c_str());
      saved_[name] = before ? std::optional<std::string>(before) : std::nullopt;
      ::setenv(name.c_str(), value.c_str(), 1);
    }
  }
  ~Environment() {
    for (const auto& [name, value] : saved_)
      value ? ::setenv(name.c_str(), value->c_str(), 1) : ::unsetenv(name.c_str());
  }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

// Rank r's gradients: (r + 1) times a ramp, in tensors of several shapes, one of them larger than
// an all-reduce bucket (32 MiB).
std::vector<torch::Tensor> gradients_of(int rank) {
  std::vector<torch::Tensor> gradients;
  for (const std::vector<std::int64_t>& shape :
       std::vector<std::vector<std::int64_t>>{{3, 4}, {9'000'000}, {5}, {2, 3, 7}})
    gradients.push_back(torch::arange(torch::empty(shape).numel(), torch::kFloat).view(shape) *
                        static_cast<float>(rank + 1));
  return gradients;
}

// Runs as rank `rank` of two in a child process: 0 when its gradients became the mean.
int run_rank(int rank, int port) {
  try {
    Environment environment({{"WORLD_SIZE", "2"},
                             {"RANK", std::to_string(rank)},
                             {"MASTER_ADDR", "127.0.0.1"},
                             {"MASTER_PORT", std::to_string(port)},
                             {"ROSE_RENDEZVOUS_TIMEOUT_S", "60"}});
    std::ostringstream log;
    const std::shared_ptr<GradientAverager> averager = averager_from_environment(log, torch::kCPU);
    if (averager->world_size() != 2 || averager->rank() != rank) return 2;
    std::vector<torch::Tensor> gradients = gradients_of(rank);
    averager->average(gradients);
    const std::vector<torch::Tensor> ramps = gradients_of(0);
    for (std::size_t i = 0; i < gradients.size(); ++i)
      if (!torch::allclose(gradients[i], ramps[i] * 1.5f)) return 3;
    averager->barrier();
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rank %d: %s\n", rank, error.what());
    return 4;
  }
}

TEST(GradientAverager, TwoProcessesEndWithTheMeanOfTheirGradients) {
  const int port = free_port();
  pid_t children[2];
  for (int rank = 0; rank < 2; ++rank) {
    children[rank] = ::fork();
    if (children[rank] == 0) ::_exit(run_rank(rank, port));
  }
  for (int rank = 0; rank < 2; ++rank) {
    int status = 0;
    ::waitpid(children[rank], &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "rank " << rank;
    EXPECT_EQ(WEXITSTATUS(status), 0) << "rank " << rank;
  }
}

TEST(GradientAverager, OneProcessAveragesNothing) {
  Environment environment(std::map<std::string, std::string>{{"WORLD_SIZE", "1"}});
  std::ostringstream log;
  const auto averager = averager_from_environment(log, torch::kCPU);
  EXPECT_EQ(averager->world_size(), 1);
  std::vector<torch::Tensor> gradients = gradients_of(3);
  averager->average(gradients);
  EXPECT_TRUE(torch::equal(gradients[0], gradients_of(3)[0]));
}

TEST(GradientAverager, AWrongEnvironmentNamesTheVariable) {
  const auto expect_usage_error = [](const std::map<std::string, std::string>& values,
                                     const std::string& words) {
    Environment environment(values);
    std::ostringstream log;
    try {
      averager_from_environment(log, torch::kCPU);
      ADD_FAILURE() << words << ": accepted";
    } catch (const core::UsageError& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  expect_usage_error({{"WORLD_SIZE", "2"}, {"RANK", "2"}}, "RANK must be set to 0..1");
  expect_usage_error({{"WORLD_SIZE", "two"}}, "WORLD_SIZE='two' is not an integer");
  expect_usage_error({{"WORLD_SIZE", "-3"}}, "WORLD_SIZE='-3' is not a number of processes");
  expect_usage_error({{"WORLD_SIZE", "0"}}, "WORLD_SIZE='0' is not a number of processes");
  expect_usage_error({{"WORLD_SIZE", "1"}, {"RANK", "3"}}, "RANK=3 with WORLD_SIZE 1");
  expect_usage_error(
      {{"WORLD_SIZE", "2"}, {"RANK", "0"}, {"MASTER_ADDR", "127.0.0.1"}, {"MASTER_PORT", "99999"}},
      "MASTER_PORT='99999' is not a port");
  expect_usage_error({{"WORLD_SIZE", "2"},
                      {"RANK", "1"},
                      {"MASTER_ADDR", "127.0.0.1"},
                      {"MASTER_PORT", "29500"},
                      {"ROSE_RENDEZVOUS_TIMEOUT_S", "0"}},
                     "ROSE_RENDEZVOUS_TIMEOUT_S must be positive");
}

}  // namespace
}  // namespace rose::train

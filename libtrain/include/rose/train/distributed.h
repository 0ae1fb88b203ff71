#pragma once

// Data-parallel training across processes started by PyTorch's launcher
// (python3 -m torch.distributed.run --no_python ...): RANK, WORLD_SIZE, MASTER_ADDR and
// MASTER_PORT from the environment, a c10d TCPStore to meet, and a process group to all-reduce
// the gradients (flattened into buckets): ProcessGroupGloo for the CPU, and for a GPU's
// gradients ProcessGroupNCCL where the LibTorch build has NCCL (Gloo via host memory otherwise).

#include <torch/torch.h>

#include <memory>
#include <ostream>

namespace rose::train {

class GradientAverager;

// This process's rank: RANK when WORLD_SIZE is above 1, otherwise 0.
int rank_from_environment();

// One process when WORLD_SIZE is unset or 1; otherwise joins the group and throws
// core::UsageError naming what is missing or wrong. A collective waits at most
// ROSE_DISTRIBUTED_TIMEOUT_S seconds (default 1800: rank 0 validates and writes checkpoints while
// the others wait) for a process that hangs; one that dies is noticed at once (its connections
// close).
// `device`: where the gradients will be (the recipe's device).
std::shared_ptr<GradientAverager> averager_from_environment(std::ostream& log,
                                                            const torch::Device& device);

}  // namespace rose::train

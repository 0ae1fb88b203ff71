#pragma once

// Upper bounds of the sizes a user sets, in one place for every tool and library: a value past
// them is refused by name instead of spawning threads without end or iterating for days.

namespace rose::core {

// Worker threads of a job or a network (--jobs, threads=): no machine here has more cores.
inline constexpr int kMaxThreads = 1024;
// GRU iterations of a network's forward (iters=, train_iterations, validation_iterations):
// RAFT-Stereo and RoSe use 7 to 32.
inline constexpr int kMaxIterations = 1000;
// The GRU iterations of a forward where nobody asks for others: the official evaluations' 32.
inline constexpr int kDefaultIterations = 32;

// The device requests a tool or recipe may name (cpu, cuda, auto): what
// torchscript::compute_device() takes, here for the option tables of libraries without LibTorch.
inline const char* const kDeviceRequests[] = {"cpu", "cuda", "auto"};

}  // namespace rose::core

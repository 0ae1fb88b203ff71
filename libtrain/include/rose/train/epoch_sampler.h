#pragma once

// Which samples each training step takes. Every epoch is a seeded permutation of the data set; the
// steps walk through it in global batches of batch_size x world_size, and rank r takes the r-th
// slice of each global batch. Each rank so sees a disjoint part of every epoch, N ranks with batch
// B see exactly what one process with batch N x B sees, and the position is a function of the
// step alone: a resumed run needs no sampler state beyond its step.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rose::train {

class EpochSampler {
 public:
  // Throws std::invalid_argument when the data set holds fewer samples than one global batch.
  EpochSampler(std::size_t dataset_size, std::uint64_t seed, std::size_t batch_size,
               std::size_t world_size = 1);

  std::size_t steps_per_epoch() const { return steps_per_epoch_; }
  std::size_t epoch_of(std::size_t step) const { return step / steps_per_epoch_; }

  // Data set indices of rank `rank`'s part of step `step` (0-based), batch_size of them.
  std::vector<std::size_t> batch(std::size_t step, std::size_t rank) const;

  // The permutation of epoch `epoch` (the same on every machine: no std::shuffle).
  std::vector<std::size_t> permutation(std::size_t epoch) const;

 private:
  std::size_t dataset_size_;
  std::uint64_t seed_;
  std::size_t batch_size_, world_size_, steps_per_epoch_;
};

// A 64-bit mix of a seed and values (SplitMix64 steps): per-sample seeds, epoch seeds.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value);

}  // namespace rose::train

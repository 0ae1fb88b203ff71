#include "rose/train/epoch_sampler.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace rose::train {

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (value + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

EpochSampler::EpochSampler(std::size_t dataset_size, std::uint64_t seed, std::size_t batch_size,
                           std::size_t world_size)
    : dataset_size_(dataset_size), seed_(seed), batch_size_(batch_size), world_size_(world_size) {
  if (batch_size == 0 || world_size == 0)
    throw std::invalid_argument("batch size and world size must be positive");
  steps_per_epoch_ = dataset_size / (batch_size * world_size);
  if (steps_per_epoch_ == 0)
    throw std::invalid_argument("the training set has " + std::to_string(dataset_size) +
                                " samples, fewer than one batch of " +
                                std::to_string(batch_size * world_size) +
                                " (batch_size x processes)");
}

std::vector<std::size_t> EpochSampler::permutation(std::size_t epoch) const {
  std::vector<std::size_t> order(dataset_size_);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::uint64_t state = mix_seed(seed_, epoch);
  // Fisher-Yates with our own generator and an explicit reduction, identical everywhere.
  for (std::size_t i = dataset_size_; i > 1; --i) {
    state = mix_seed(state, i);
    const std::size_t j = static_cast<std::size_t>(state % i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

std::vector<std::size_t> EpochSampler::batch(std::size_t step, std::size_t rank) const {
  if (rank >= world_size_) throw std::invalid_argument("rank out of range");
  const std::vector<std::size_t> order = permutation(epoch_of(step));
  const std::size_t first =
      (step % steps_per_epoch_) * batch_size_ * world_size_ + rank * batch_size_;
  return {order.begin() + static_cast<std::ptrdiff_t>(first),
          order.begin() + static_cast<std::ptrdiff_t>(first + batch_size_)};
}

}  // namespace rose::train

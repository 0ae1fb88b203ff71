#pragma once

// Deterministic randomness and smooth noise shared by the procedural sample and the weather
// models. SplitMix64 rather than <random>'s distributions, whose outputs the standard leaves to
// the implementation: a seed must give the same bytes on every platform.

#include <cstdint>

namespace rose::core {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // Uniform in [low, high).
  double uniform(double low = 0.0, double high = 1.0);
  // Standard normal (Box-Muller).
  double normal();

 private:
  std::uint64_t state_;
};

// A well-mixed hash of two 64-bit values (for deriving seeds).
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

// Smooth 3-D value noise in [0, 1] with unit lattice spacing.
double value_noise(double x, double y, double z, std::uint64_t seed);
// Five octaves of value noise in [0, 1]; `scale` is the coarsest feature size.
double fractal_noise(double x, double y, double z, double scale, std::uint64_t seed);

}  // namespace rose::core

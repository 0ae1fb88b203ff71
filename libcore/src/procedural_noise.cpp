#include "rose/core/procedural_noise.h"

#include <cmath>

namespace rose::core {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform(double low, double high) {
  return low + (high - low) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double SplitMix64::normal() {
  const double u1 = uniform(1e-300, 1.0);
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  return SplitMix64(a * 0x632BE59BD9B4E019ULL ^ b).next();
}

namespace {

// One multiply per axis and a single finaliser (MurmurHash3's fmix64): value noise evaluates
// eight of these per sample, on every pixel of the weather models.
double lattice(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t seed) {
  std::uint64_t h = seed ^ (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL) ^
                    (static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL) ^
                    (static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ULL);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ULL;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

double value_noise(double x, double y, double z, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy),
             iz = static_cast<std::int64_t>(fz);
  auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double tx = smooth(x - fx), ty = smooth(y - fy), tz = smooth(z - fz);
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  double plane[2];
  for (int c = 0; c < 2; ++c) {
    const double x0 = lerp(lattice(ix, iy, iz + c, seed), lattice(ix + 1, iy, iz + c, seed), tx);
    const double x1 =
        lerp(lattice(ix, iy + 1, iz + c, seed), lattice(ix + 1, iy + 1, iz + c, seed), tx);
    plane[c] = lerp(x0, x1, ty);
  }
  return lerp(plane[0], plane[1], tz);
}

double fractal_noise(double x, double y, double z, double scale, std::uint64_t seed) {
  double sum = 0.0, weight = 0.5, total = 0.0;
  double frequency = 1.0 / scale;
  for (int octave = 0; octave < 5; ++octave) {
    sum += weight * value_noise(x * frequency, y * frequency, z * frequency, seed + octave);
    total += weight;
    weight *= 0.5;
    frequency *= 2.3;
  }
  return sum / total;
}

}  // namespace rose::core

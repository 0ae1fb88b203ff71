// Known answers for the seeded generators every weather and the procedural sample draw from: the
// promise "same seed, same bytes, on any machine" holds only while these outputs stay pinned. The
// SplitMix64 values are the published reference outputs (seeds 0 and 1234567); the rest were
// computed by an independent Python transcription of the same formulas.

#include "rose/core/procedural_noise.h"

#include <gtest/gtest.h>

namespace rose::core {
namespace {

TEST(ProceduralNoise, SplitMix64GivesTheReferenceSequence) {
  SplitMix64 zero(0);
  EXPECT_EQ(zero.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(zero.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(zero.next(), 0x06C45D188009454FULL);
  SplitMix64 other(1234567);
  EXPECT_EQ(other.next(), 6457827717110365317ULL);
  EXPECT_EQ(other.next(), 3203168211198807973ULL);
}

TEST(ProceduralNoise, UniformAndNormalDrawsArePinned) {
  SplitMix64 uniform(42);
  EXPECT_EQ(uniform.uniform(), 0.7415648787718233);  // 53 bits of one draw: exact
  EXPECT_EQ(uniform.uniform(-2.0, 3.0), -1.2004480356153995);
  // Box-Muller goes through log and cos: a few ulps of libm freedom.
  SplitMix64 normal(7);
  EXPECT_DOUBLE_EQ(normal.normal(), 1.3649922974572284);
  EXPECT_DOUBLE_EQ(normal.normal(), -0.396523975253818);
}

TEST(ProceduralNoise, SeedMixingIsPinned) {
  EXPECT_EQ(mix_seed(1, 2), 0x30883360CC68D7B1ULL);
  EXPECT_EQ(mix_seed(0xFFFFFFFFFFFFFFFFULL, 12345), 0xC43A4E540786CBBDULL);
  EXPECT_NE(mix_seed(1, 2), mix_seed(2, 1));
}

TEST(ProceduralNoise, ValueAndFractalNoiseArePinned) {
  // Only +, *, floor: the same bits on every IEEE-754 machine.
  EXPECT_EQ(value_noise(0.5, 1.25, -2.75, 99), 0.49916540519264996);
  EXPECT_EQ(value_noise(10.0, 20.0, 30.0, 5), 0.600946520252925);
  EXPECT_EQ(fractal_noise(3.7, -1.2, 0.0, 16.0, 2024), 0.380840275861405);
}

}  // namespace
}  // namespace rose::core

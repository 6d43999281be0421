#include <gtest/gtest.h>

#include <cmath>

#include "lampyris/core/rng.h"

namespace lampyris {

// Known-answer test from the Random123 distribution (kat_vectors: philox4x32_10).
TEST(Philox, MatchesRandom123KnownAnswers) {
  auto zero = philox4x32({0, 0, 0, 0}, {0, 0});
  EXPECT_EQ(zero[0], 0x6627e8d5u);
  EXPECT_EQ(zero[1], 0xe169c58du);
  EXPECT_EQ(zero[2], 0xbc57ac4cu);
  EXPECT_EQ(zero[3], 0x9b00dbd8u);
  auto ones = philox4x32({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu});
  EXPECT_EQ(ones[0], 0x408f276du);
  EXPECT_EQ(ones[1], 0x41c83b0eu);
  EXPECT_EQ(ones[2], 0xa20bc7c6u);
  EXPECT_EQ(ones[3], 0x6d5451fdu);
}

// The stream is Philox of counters 0, 1, 2, … in word 0 (index and stream in words 1–3),
// whatever the generator computes ahead: block i's four words come out in order.
TEST(Rng, StreamIsPhiloxOfSuccessiveCounters) {
  const uint64_t seed = 0x123456789abcdefULL, stream = 5, index = 0xfedcba987ULL;
  Rng r(seed, stream, index);
  for (uint32_t block = 0; block < 9; ++block) {
    const auto expected = philox4x32({block, uint32_t(index), uint32_t(index >> 32), uint32_t(stream)},
                                     {uint32_t(seed), uint32_t(seed >> 32)});
    for (int w = 0; w < 4; ++w) EXPECT_EQ(r.next32(), expected[size_t(w)]) << "block " << block << " word " << w;
  }
}

TEST(Rng, SameKeyGivesSameStreamAndDifferentKeysDiffer) {
  Rng a(7, 3, 12345), b(7, 3, 12345), c(7, 3, 12346), d(8, 3, 12345);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_NE(x, c.uniform());
    EXPECT_NE(x, d.uniform());
  }
}

// Mean and variance of U(0,1) from 10^6 draws: 5σ bounds (false alarm < 1e-6).
TEST(Rng, UniformMomentsMatch) {
  const int n = 1000000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    Rng r(1, 0, uint64_t(i));
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));
}

// Lag-1 correlation within one stream, and between the first draws of neighbouring indices
// (photons i and i+1): both 0 for independent draws; 5σ bounds, σ = 1/√n (false alarm < 1e-6).
TEST(Rng, SuccessiveDrawsAndNeighbouringStreamsAreUncorrelated) {
  const int n = 1000000;
  auto correlation = [n](auto&& draw) {
    double prev = draw(), sxy = 0, sx = 0, sx2 = 0;
    for (int i = 0; i < n; ++i) {
      const double x = draw();
      sxy += (prev - 0.5) * (x - 0.5);
      sx += x - 0.5;
      sx2 += (x - 0.5) * (x - 0.5);
      prev = x;
    }
    return (sxy / n) / (sx2 / n - (sx / n) * (sx / n));
  };
  Rng one(3, 1, 0);
  EXPECT_LT(std::abs(correlation([&] { return one.uniform(); })), 5 / std::sqrt(double(n)));
  uint64_t index = 0;
  EXPECT_LT(std::abs(correlation([&] { return Rng(3, 1, index++).uniform(); })), 5 / std::sqrt(double(n)));
}

}  // namespace lampyris

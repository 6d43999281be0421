#pragma once
// Randomised quasi-Monte Carlo: the Sobol sequence (direction numbers of Joe & Kuo 2008) with a
// nested uniform (Owen) scramble per dimension, done by a hash-based permutation of the bits
// (Laine & Karras 2011; Burley 2020). The first 2^k points of every dimension fall one in each of
// 2^k equal intervals, and (dimensions 0, 1) form a (0, 2)-sequence: a pixel's sub-pixel
// positions stratify its area at every power of two. Each scramble seed gives an independent,
// uniformly distributed randomisation, so estimates from different seeds are independent
// replicas whose spread is an honest error estimate.
#include <cstdint>

#include "lampyris/core/rng.h"

namespace lampyris {

constexpr int kSobolDimensions = 10;

// Dimension `dim` (< kSobolDimensions) of Sobol point `index`, unscrambled, as 32 bits of a
// fraction in [0, 1).
uint32_t sobolBits(uint32_t index, int dim);

// The same point scrambled by `seed`: a value in [0, 1).
double owenScrambledSobol(uint32_t index, int dim, uint32_t seed);

// 32 well-mixed bits of a few integers (for scramble seeds).
uint32_t mixBits(uint64_t a, uint64_t b = 0, uint64_t c = 0);

// The random numbers of one sample of a path: its first kSobolDimensions numbers are the
// scrambled Sobol point `index` (one scramble per dimension, from `seed`), the rest come from
// `rng`. A path drawing its numbers in a fixed order (pixel position, wavelength, then its
// vertices) so gets its first decisions stratified across the samples of a pixel.
class PathSampler {
 public:
  PathSampler(uint32_t index, uint32_t seed, Rng& rng) : index_(index), seed_(seed), rng_(rng) {}
  double uniform() {
    if (dim_ < kSobolDimensions) {
      const int d = dim_++;
      return owenScrambledSobol(index_, d, mixBits(seed_, uint64_t(d)));
    }
    return rng_.uniform();
  }
  // The plain random stream (for numbers that need no stratification, such as probe rays).
  Rng& rng() { return rng_; }

 private:
  uint32_t index_, seed_;
  Rng& rng_;
  int dim_ = 0;
};

}  // namespace lampyris

#include "lampyris/core/sobol.h"

#include <array>
#include <cstddef>

namespace lampyris {

using std::size_t;

namespace {

// Joe & Kuo (2008), new-joe-kuo-6.21201, dimensions 2–10: degree s, coefficients a, initial m.
struct Primitive {
  int s;
  uint32_t a;
  std::array<uint32_t, 5> m;
};
constexpr std::array<Primitive, kSobolDimensions - 1> kPrimitives{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
}};

using Directions = std::array<std::array<uint32_t, 32>, kSobolDimensions>;

// V[d][k] is column k (bit k of the index) of dimension d's generator matrix, left-aligned.
constexpr Directions makeDirections() {
  Directions v{};
  for (int k = 0; k < 32; ++k) v[0][size_t(k)] = 1u << (31 - k);  // van der Corput
  for (int d = 1; d < kSobolDimensions; ++d) {
    const Primitive& p = kPrimitives[size_t(d - 1)];
    auto& col = v[size_t(d)];
    for (int k = 0; k < p.s; ++k) col[size_t(k)] = p.m[size_t(k)] << (31 - k);
    for (int k = p.s; k < 32; ++k) {
      uint32_t x = col[size_t(k - p.s)] ^ (col[size_t(k - p.s)] >> p.s);
      for (int i = 1; i < p.s; ++i)
        if ((p.a >> (p.s - 1 - i)) & 1u) x ^= col[size_t(k - i)];
      col[size_t(k)] = x;
    }
  }
  return v;
}
constexpr Directions kDirections = makeDirections();

uint32_t reverseBits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// A random permutation of [0, 2³²) in which every bit is flipped by a function of the bits
// above it only, i.e. a nested uniform scramble: done on the reversed bits by a multiply–xor
// hash in which each bit depends on the lower ones only (Burley 2020, after Laine & Karras).
uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
  x = reverseBits(x);
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return reverseBits(x);
}

}  // namespace

uint32_t sobolBits(uint32_t index, int dim) {
  uint32_t x = 0;
  const auto& col = kDirections[size_t(dim)];
  for (int k = 0; index != 0; index >>= 1, ++k)
    if (index & 1u) x ^= col[size_t(k)];
  return x;
}

double owenScrambledSobol(uint32_t index, int dim, uint32_t seed) {
  // 32 bits scrambled, then 21 more random bits below them so the value has a double's
  // resolution and never lands on a lattice point.
  const uint32_t bits = nestedUniformScramble(sobolBits(index, dim), seed);
  const uint32_t low = mixBits(seed, index, 0x5bd1e995u) >> 11;
  return (double(bits) * 0x1.0p-32) + double(low) * 0x1.0p-53;
}

uint32_t mixBits(uint64_t a, uint64_t b, uint64_t c) {
  uint64_t x =
      a * 0x9e3779b97f4a7c15ull ^ (b + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull ^ c * 0x94d049bb133111ebull;
  x ^= x >> 31;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 33;
  return uint32_t(x);
}

}  // namespace lampyris

#pragma once
// Adaptive camera sampling: how many camera samples each pixel gets per pass, from a pilot.
//
// The pilot (its own random streams, not part of the image) traces a few samples per pixel and
// gives, per pixel, the mean Y of a sample and the spread of the samples. The image's noise
// measure is the RMS over lit pixels of the relative standard error, Σ s_i²/(n_i μ_i²) over lit
// pixels; with a budget Σ n_i = B it is smallest for n_i ∝ s_i/μ_i (Lagrange). So a lit pixel
// gets samples in proportion to its relative spread (die edges, specular chains, a lit pixel
// whose pilot samples were mostly dark); a pixel the pilot found dark beside a lit one counts
// as a lit sliver all of whose samples missed (relative spread √(n + 1)); a pixel next to one
// that needs many gets as many (a 3 × 3 maximum); every pixel gets at least `floor`, none more
// than `cap`. The allocation is fixed for the run: every pass is then an
// unbiased estimate of each pixel, the passes stay independent replicas (the noise from their
// spread stays honest), and every process and every resume uses the same allocation.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lampyris {

struct PilotPixels {
  int width = 0, height = 0;
  int samples = 2;              // per pixel
  std::vector<double> meanY;    // per pixel: the mean of its pilot samples' Y (cd/m²)
  std::vector<double> spreadY;  // per pixel: their standard deviation (cd/m²)
};

struct SampleAllocation {
  std::vector<uint16_t> perPixel;  // row-major from the top-left pixel; empty: uniform
  long total = 0;                  // Σ perPixel
  long litPixels = 0;              // pixels the pilot found lit (imageStatistics' threshold)
  int floor = 1, cap = 1;
  [[nodiscard]] int at(size_t pixel, int uniform) const { return perPixel.empty() ? uniform : perPixel[pixel]; }
};

// Spreads `budget` samples (about pixels × the uniform count) over the pixels as above.
SampleAllocation allocatePixelSamples(const PilotPixels& pilot, long budget, int floor, int cap);

}  // namespace lampyris

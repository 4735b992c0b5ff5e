// Sums of harmonics on a uniform grid without a sin/cos per sample: e^{i (phi0 + omega m dt)} by
// the recurrence rot *= e^{i omega dt}, restarted exactly (std::polar) at the first sample of every
// block of kRotationBlock samples, so the recurrence's rounding (~1e-16 per step) cannot drift
// over a long grid. Callers loop over the blocks and, inside one, over every component, so that a
// block of their output (64 samples) stays in the L1 cache while the components are added to it.
// Used by HarmonicSeries' table (hydro/harmonic_series.cpp) and WaveField::elevations.
#pragma once

#include <algorithm>
#include <complex>
#include <cstddef>

namespace heavesim {

inline constexpr std::size_t kRotationBlock = 64;  ///< samples per exact restart of the recurrence

/// Calls block(b0, b1) for the blocks [b0, b1) of [0, n), kRotationBlock samples each (the last
/// may be shorter).
template <class Block>
inline void forEachRotationBlock(std::size_t n, Block&& block) {
  for (std::size_t b0 = 0; b0 < n; b0 += kRotationBlock) block(b0, std::min(n, b0 + kRotationBlock));
}

/// Calls sample(m, rot) for m = 0 .. count - 1 with rot = start step^m (by recurrence from the
/// exact start, e.g. std::polar(amplitude, phase of the block's first sample)).
template <class Sample>
inline void rotateBlock(std::complex<double> start, std::complex<double> step, std::size_t count, Sample&& sample) {
  for (std::size_t m = 0; m < count; ++m) {
    sample(m, start);
    start *= step;
  }
}

}  // namespace heavesim

// y(t) = sum_k Re(A_k e^{i omega_k t}) for 6 channels (forces, motions), with its first two time
// derivatives. With many components it is tabulated once at setup on a uniform grid (step
// h = 2 pi / (32 omega_max), values and both derivatives exact at the nodes, the rotation
// e^{i omega_k n h} by recurrence, re-anchored exactly every 64 nodes) and evaluated by quintic
// Hermite interpolation: no sin/cos of any component, no allocation, O(1) per evaluation.
// Interpolation error per component of amplitude |A|: value <= |A| (omega h)^6 / 46080
// <= 1.3e-9 |A| (Hermite remainder f^(6) (h/2)^6 / 6!); first and second derivatives
// O(h^5), O(h^4) (measured in hydro/tests/test_sea_state.cpp). Beyond the table's end (at most
// 500000 nodes) and before t = 0 the sum is evaluated directly.
#pragma once

#include <vector>

#include "hydro/database.hpp"

namespace heavesim {

/// y(t) = sum_k Re(A_k e^{i omega_k t}), 6 channels; tabulated on [0, table_end] when table_end > 0
/// and there is more than one component (see the file comment).
class HarmonicSeries {
 public:
  HarmonicSeries() = default;
  HarmonicSeries(std::vector<double> omega, std::vector<Vec6c> amplitude, double table_end);

  bool empty() const { return w_.empty(); }
  int size() const { return static_cast<int>(w_.size()); }
  bool tabulated() const { return nodes_ > 0; }
  double tableStep() const { return h_; }
  /// Value and its first and second time derivatives at t (any pointer may be null). No allocation.
  void evaluate(double t, Vec6* y, Vec6* yd, Vec6* ydd) const;
  Vec6 value(double t) const {
    Vec6 y;
    evaluate(t, &y, nullptr, nullptr);
    return y;
  }
  /// The direct sum (for tests and beyond the table), over the same driven channels as the table
  /// (the others exactly zero).
  void evaluateDirect(double t, Vec6* y, Vec6* yd, Vec6* ydd) const;
  /// Number of channels some component drives (a nonzero amplitude), and the i-th of them.
  int drivenChannels() const { return nch_; }
  int drivenChannel(int i) const { return channel_[i]; }

 private:
  std::vector<double> w_;
  std::vector<Vec6c> A_;
  double h_ = 0.0;
  int nodes_ = 0;
  int channel_[6] = {};  ///< the driven channels, ascending
  int nch_ = 0;
  std::vector<double> table_;  ///< per node: y[6], yd[6], ydd[6]
};

}  // namespace heavesim

#include "hydro/harmonic_series.hpp"

#include "hydro/block_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace heavesim {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kStride = 18;             ///< doubles per table node: y, yd, ydd (6 each)
constexpr int kMaxNodes = 500000;       ///< 72 MB; beyond, the sum is evaluated directly
constexpr double kNodesPerPeriod = 32;  ///< of the highest component
}  // namespace

HarmonicSeries::HarmonicSeries(std::vector<double> omega, std::vector<Vec6c> amplitude, double table_end)
    : w_(std::move(omega)), A_(std::move(amplitude)) {
  if (w_.size() != A_.size()) throw std::logic_error("HarmonicSeries: sizes differ");
  // channels that some component drives (head seas: no sway, roll, yaw; a heave RAO: heave only);
  // the others are exactly zero in the table and in the direct sum
  for (int i = 0; i < 6; ++i) {
    bool used = false;
    for (const Vec6c& A : A_) used = used || A(i) != Complex(0.0, 0.0);
    if (used) channel_[nch_++] = i;
  }
  if (!(table_end > 0.0) || w_.size() < 2) return;
  const double w_max = *std::max_element(w_.begin(), w_.end());
  if (!(w_max > 0.0)) return;
  h_ = 2.0 * kPi / (kNodesPerPeriod * w_max);
  const double want = std::ceil(table_end / h_) + 2.0;
  nodes_ = static_cast<int>(std::min<double>(want, kMaxNodes));
  table_.assign(static_cast<std::size_t>(nodes_) * kStride, 0.0);
  std::vector<Complex> step(w_.size());
  for (std::size_t k = 0; k < w_.size(); ++k) step[k] = std::polar(1.0, w_[k] * h_);
  // block by block of kRotationBlock nodes (9 KB, in the L1 cache), every component into the
  // block: the same sums in the same order as component by component over the whole table, which
  // streamed the table (1.4 MB for 600 s at 3.14 rad/s) through memory once per component
  forEachRotationBlock(static_cast<std::size_t>(nodes_), [&](std::size_t n0, std::size_t n1) {
    double* const block = &table_[n0 * kStride];
    for (std::size_t k = 0; k < w_.size(); ++k) {
      const double w = w_[k];
      const Vec6c& A = A_[k];
      rotateBlock(std::polar(1.0, w * h_ * static_cast<double>(n0)), step[k], n1 - n0, [&](std::size_t m, Complex rot) {
        double* p = block + m * kStride;
        for (int c = 0; c < nch_; ++c) {
          const int i = channel_[c];
          const double re = A(i).real() * rot.real() - A(i).imag() * rot.imag();
          const double im = A(i).real() * rot.imag() + A(i).imag() * rot.real();
          p[i] += re;
          p[6 + i] -= w * im;
          p[12 + i] -= w * w * re;
        }
      });
    }
  });
}

void HarmonicSeries::evaluateDirect(double t, Vec6* y, Vec6* yd, Vec6* ydd) const {
  Vec6 s = Vec6::Zero(), sd = Vec6::Zero(), sdd = Vec6::Zero();
  for (std::size_t k = 0; k < w_.size(); ++k) {
    const double c = std::cos(w_[k] * t), sn = std::sin(w_[k] * t);
    for (int ch = 0; ch < nch_; ++ch) {  // the driven channels, as the table
      const int i = channel_[ch];
      const double re = A_[k](i).real() * c - A_[k](i).imag() * sn;
      const double im = A_[k](i).real() * sn + A_[k](i).imag() * c;
      s(i) += re;
      sd(i) -= w_[k] * im;
      sdd(i) -= w_[k] * w_[k] * re;
    }
  }
  if (y) *y = s;
  if (yd) *yd = sd;
  if (ydd) *ydd = sdd;
}

void HarmonicSeries::evaluate(double t, Vec6* y, Vec6* yd, Vec6* ydd) const {
  const double u = nodes_ > 0 ? t / h_ : -1.0;
  if (!(u >= 0.0) || !(u < static_cast<double>(nodes_ - 1))) {
    evaluateDirect(t, y, yd, ydd);
    return;
  }
  const int n = static_cast<int>(u);
  const double s = u - n, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h = h_, hh = h * h;
  const double* p0 = &table_[static_cast<std::size_t>(n) * kStride];
  const double* p1 = p0 + kStride;
  // quintic Hermite basis on [0, 1]: values (H0, H5), slopes (H1, H4), curvatures (H2, H3)
  if (y) {
    const double H0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5, H5 = 1.0 - H0;
    const double H1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5, H4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    const double H2 = 0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5), H3 = 0.5 * (s3 - 2.0 * s4 + s5);
    for (int i = 0; i < 6; ++i)
      (*y)(i) = H0 * p0[i] + H5 * p1[i] + h * (H1 * p0[6 + i] + H4 * p1[6 + i]) + hh * (H2 * p0[12 + i] + H3 * p1[12 + i]);
  }
  if (yd) {
    const double D0 = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;  // D5 = -D0
    const double D1 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4, D4 = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
    const double D2 = 0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4), D3 = 0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4);
    for (int i = 0; i < 6; ++i)
      (*yd)(i) = D0 * (p0[i] - p1[i]) / h + (D1 * p0[6 + i] + D4 * p1[6 + i]) + h * (D2 * p0[12 + i] + D3 * p1[12 + i]);
  }
  if (ydd) {
    const double E0 = -60.0 * s + 180.0 * s2 - 120.0 * s3;  // E5 = -E0
    const double E1 = -36.0 * s + 96.0 * s2 - 60.0 * s3, E4 = -24.0 * s + 84.0 * s2 - 60.0 * s3;
    const double E2 = 0.5 * (2.0 - 18.0 * s + 36.0 * s2 - 20.0 * s3), E3 = 0.5 * (6.0 * s - 24.0 * s2 + 20.0 * s3);
    for (int i = 0; i < 6; ++i)
      (*ydd)(i) = E0 * (p0[i] - p1[i]) / hh + (E1 * p0[6 + i] + E4 * p1[6 + i]) / h + (E2 * p0[12 + i] + E3 * p1[12 + i]);
  }
}

}  // namespace heavesim

#include "hydro/radiation.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace heavesim {

RadiationStateSpace makeRadiationStateSpace(const RadiationFit& fit) {
  RadiationStateSpace m;
  for (const PairFit& f : fit.pairs) {
    for (std::size_t n = 0; n < f.poles.size(); ++n) {
      const Complex p = f.poles[n], r = f.residues[n];
      if (p.imag() < 0.0) continue;  // conjugate of a listed pair
      RadiationBlock b;
      b.out = f.i;
      b.in = f.j;
      b.offset = m.nstates;
      if (p.imag() == 0.0) {
        b.dim = 1;
        b.A(0, 0) = p.real();
        b.b(0) = 1.0;
        b.c(0) = r.real();
      } else {
        // K = r/(s-p) + conj(r)/(s-conj(p)) = c (sI - A)^-1 b with A = [[a, w], [-w, a]], b = [2, 0]
        b.dim = 2;
        b.A << p.real(), p.imag(), -p.imag(), p.real();
        b.b << 2.0, 0.0;
        b.c << r.real(), r.imag();
      }
      m.nstates += b.dim;
      m.blocks.push_back(b);
    }
  }
  return m;
}

void radiationSteadyState(const RadiationStateSpace& model, double w, const Vec6c& v_hat, double t, double* x_rad) {
  const Complex e = std::polar(1.0, w * t);
  for (const RadiationBlock& b : model.blocks) {
    const Complex u = v_hat(b.in) * e;
    if (b.dim == 1) {
      x_rad[b.offset] = (b.b(0) * u / (Complex(0, w) - b.A(0, 0))).real();
    } else {
      Eigen::Matrix2cd M = Complex(0, w) * Eigen::Matrix2cd::Identity() - b.A.cast<Complex>();
      const Eigen::Vector2cd x = M.inverse() * (b.b.cast<Complex>() * u);
      x_rad[b.offset] = x(0).real();
      x_rad[b.offset + 1] = x(1).real();
    }
  }
}

RadiationKernels kernelsFromFit(const RadiationFit& fit) {
  RadiationKernels k;
  k.dt = fit.kernel.dt;
  for (std::size_t p = 0; p < fit.pairs.size(); ++p) {
    k.out.push_back(fit.pairs[p].i);
    k.in.push_back(fit.pairs[p].j);
    k.K.push_back(fit.kernels[p]);
  }
  return k;
}

ConvolutionRadiation::ConvolutionRadiation(RadiationKernels kernels) : k_(std::move(kernels)) {
  if (k_.K.empty()) throw std::invalid_argument("ConvolutionRadiation: no kernels");
  n_ = static_cast<int>(k_.K.front().size()) - 1;  // one sample kept for the shifted lookup
  if (n_ < 2) throw std::invalid_argument("ConvolutionRadiation: kernels too short");
  for (auto& K : k_.K) {
    if (static_cast<int>(K.size()) != n_ + 1) throw std::invalid_argument("ConvolutionRadiation: kernel lengths differ");
    K.push_back(0.0);  // K beyond the memory: zero
  }
  h_.assign(6, std::vector<double>(2 * n_, 0.0));
  reset(0.0, [](double) { return Vec6::Zero(); });
}

void ConvolutionRadiation::reset(double t0, const std::function<Vec6(double)>& past) {
  t_last_ = t0;
  head_ = 0;
  for (int k = 0; k < n_; ++k) {
    const Vec6 v = past(t0 - k * k_.dt);
    for (int d = 0; d < 6; ++d) h_[d][k] = h_[d][k + n_] = v(d);
  }
}

void ConvolutionRadiation::record(double t, const Vec6& v) {
  if (std::abs(t - (t_last_ + k_.dt)) > 1e-9 * k_.dt + 1e-12 * std::abs(t))
    throw std::logic_error("ConvolutionRadiation::record: outputs must be spaced exactly one kernel step");
  head_ = head_ == 0 ? n_ - 1 : head_ - 1;
  for (int d = 0; d < 6; ++d) h_[d][head_] = h_[d][head_ + n_] = v(d);
  t_last_ = t;
}

Vec6 ConvolutionRadiation::force(double t, const Vec6& v_now) const {
  const double dt = k_.dt;
  const double delta = t - t_last_;
  if (delta < -1e-9 * dt) throw std::logic_error("ConvolutionRadiation::force: time before the recorded history");
  const double d = std::max(delta, 0.0);
  // tau_k = d + k dt: kernel index m + k with weight s towards m + k + 1
  const int m = static_cast<int>(d / dt);
  const double s = d / dt - m;
  Vec6 F = Vec6::Zero();
  const int n = n_;
  for (std::size_t p = 0; p < k_.K.size(); ++p) {
    const std::vector<double>& K = k_.K[p];
    const double* v = h_[k_.in[p]].data() + head_;
    const int count = std::min(n, static_cast<int>(K.size()) - 2 - m);
    if (count <= 0) continue;
    const double* K0 = K.data() + m;
    double s0 = 0.0, s1 = 0.0;
    for (int k = 0; k < count; ++k) {
      s0 += K0[k] * v[k];
      s1 += K0[k + 1] * v[k];
    }
    // trapezoid end corrections (half weights at the first and last samples)
    const double first = (1.0 - s) * K0[0] + s * K0[1];
    const double last = (1.0 - s) * K0[count - 1] + s * K0[count];
    double integral = dt * ((1.0 - s) * s0 + s * s1 - 0.5 * first * v[0] - 0.5 * last * v[count - 1]);
    // segment from the newest sample to the trial point: K(0) v_now and K(d) v[0]
    integral += 0.5 * d * (K[0] * v_now(k_.in[p]) + first * v[0]);
    F(k_.out[p]) -= integral;
  }
  return F;
}

}  // namespace heavesim

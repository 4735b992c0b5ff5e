#include "models/rig/run.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "models/rig/dae.hpp"
#include "pneumatics/end_stop.hpp"

namespace heavesim {

HarmonicFit firstHarmonic(const std::vector<double>& t, const std::vector<double>& y, double period, double t_start) {
  HarmonicFit f;
  f.amplitude = std::numeric_limits<double>::quiet_NaN();
  if (t.empty() || t.size() != y.size() || !(period > 0.0)) return f;
  const double span = t.back() - t_start;
  const int n = static_cast<int>(std::floor(span / period + 1e-9));
  if (n < 1) return f;
  f.periods = n;
  f.window_start = t_start;
  f.window_end = t_start + n * period;
  const double w = 2.0 * M_PI / period, tm = 0.5 * (f.window_start + f.window_end);
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  const double eps = 1e-9 * period;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < f.window_start - eps || t[k] > f.window_end + eps) continue;
    const Eigen::Vector4d phi(1.0, t[k] - tm, std::cos(w * t[k]), std::sin(w * t[k]));
    A += phi * phi.transpose();
    b += phi * y[k];
  }
  const Eigen::Vector4d c = A.ldlt().solve(b);
  f.mean = c[0];
  f.amplitude = std::hypot(c[2], c[3]);
  f.phase = std::atan2(c[2], c[3]);
  return f;
}

RigRunSummary runRig(Rig& rig, const IntegratorOptions& options, double duration, double output_step,
                     double analysis_start, const std::function<void(double, const RigOutputs&)>& observe) {
  RigOde ode(rig);
  RigRunSummary s;
  std::vector<double> ts, zp, zc;
  const size_t n = static_cast<size_t>(duration / output_step) + 2;
  ts.reserve(n), zp.reserve(n), zc.reserve(n);
  const EndStopParams& stops = rig.params().end_stops;
  bool first = true, in_contact = false;
  const auto start = std::chrono::steady_clock::now();
  auto record = [&](double t, const Eigen::VectorXd& x) {
    const RigOutputs o = ode.outputs(t, x);
    ts.push_back(t), zp.push_back(o.platform.z), zc.push_back(o.crown_heave);
    if (first) {
      s.stroke_min = s.stroke_max = o.stroke;
      s.min_gas_pressure = s.max_gas_pressure = o.gas_pressure;
      s.min_hook_load = s.max_hook_load = o.hook_load;
      first = false;
    }
    s.stroke_min = std::min(s.stroke_min, o.stroke), s.stroke_max = std::max(s.stroke_max, o.stroke);
    s.min_gas_pressure = std::min(s.min_gas_pressure, o.gas_pressure);
    s.max_gas_pressure = std::max(s.max_gas_pressure, o.gas_pressure);
    s.min_hook_load = std::min(s.min_hook_load, o.hook_load);
    s.max_hook_load = std::max(s.max_hook_load, o.hook_load);
    s.max_constraint_residual = std::max(s.max_constraint_residual, o.constraint_residual);
    const bool contact = endStopGap(stops, o.stroke) <= 0.0;
    if (contact && !in_contact) s.end_stop_hits.push_back({t, o.stroke > 0.0});
    in_contact = contact;
    s.t_end = t;
    if (observe) observe(t, o);
  };
  const std::vector<double> times = outputTimes(0.0, duration, output_step);
  try {
    if (options.method == Method::Ida) {
      // the DAE form: same outputs, evaluated by RigOde::outputs at x = (q, v, e) of y
      RigDae dae(rig);
      Eigen::VectorXd y0, yp0, x(dae.multiplierOffset());
      dae.initialValues(y0, yp0);
      DaeOptions d = daeOptions(options);
      d.atol_per_component = dae.absoluteTolerances(options.atol, options.multiplier_atol);
      s.stats = integrateDae(dae, y0, yp0, times, d, [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
        x = y.head(x.size());
        record(t, x);
      });
    } else {
      s.stats = integrate(ode, rig.initialState(), times, options, record);
    }
  } catch (const IntegrationError& e) {
    s.error = e.what();
    s.stats = e.stats;
  }
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const PlatformMotion& pm = rig.params().platform;
  if (pm.waves && pm.amplitude > 0.0 && (rig.hydrodynamic() || pm.heave_rao > 0.0)) {
    s.platform = firstHarmonic(ts, zp, pm.period, analysis_start);
    s.crown = firstHarmonic(ts, zc, pm.period, analysis_start);
    s.efficiency = 1.0 - s.crown.amplitude / s.platform.amplitude;
  } else {
    s.efficiency = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

}  // namespace heavesim

// A run of the rig: integration with per-output quantities, end-stop hits found from the output
// trajectory, and the steady-state analysis (first-harmonic amplitudes, efficiency).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "models/rig/ode.hpp"
#include "solver/integrator.hpp"

namespace heavesim {

/// Least-squares fit y ~ c0 + c1 (t - t_mid) + a cos(w t) + b sin(w t) over the samples in
/// [t_start, t_start + N T], N the largest whole number of periods that fits before the last
/// sample. amplitude = hypot(a, b). periods = 0 (and amplitude NaN) if not even one fits.
struct HarmonicFit {
  double amplitude = 0.0;  ///< same unit as y
  double phase = 0.0;      ///< rad, y ~ amplitude sin(w t + phase)
  double mean = 0.0;
  int periods = 0;
  double window_start = 0.0, window_end = 0.0;  ///< s
};
HarmonicFit firstHarmonic(const std::vector<double>& t, const std::vector<double>& y, double period, double t_start);

struct EndStopHit {
  double time = 0.0;    ///< first output time in contact, s
  bool upper = false;   ///< upper (true) or lower stop
};

struct RigRunSummary {
  HarmonicFit platform, crown;
  double efficiency = 0.0;              ///< 1 - crown / platform first-harmonic amplitude (NaN without waves)
  double stroke_min = 0.0, stroke_max = 0.0;          ///< m
  double min_gas_pressure = 0.0, max_gas_pressure = 0.0;  ///< Pa
  double min_hook_load = 0.0, max_hook_load = 0.0;    ///< N
  double max_constraint_residual = 0.0;
  std::vector<EndStopHit> end_stop_hits;
  IntegratorStats stats;
  double wall_time = 0.0;               ///< s, integration and output evaluation
  double t_end = 0.0;                   ///< last output time reached, s
  std::string error;                    ///< integration failure (results up to t_end are valid)
};

/// Integrates the rig from its initial state over [0, duration] with outputs every output_step;
/// `observe` (optional) sees every output. Integration failures are caught into summary.error.
RigRunSummary runRig(Rig& rig, const IntegratorOptions& options, double duration, double output_step,
                     double analysis_start, const std::function<void(double, const RigOutputs&)>& observe = {});

}  // namespace heavesim

// The non-mechanical part of the rig's equations, shared by its two formulations (RigOde,
// models/rig/ode.hpp, and RigDae, models/rig/dae.hpp): platform heave input
// (Data::base_acceleration), AHC controller, force inputs (RigForceInputs), rates of the extra
// states e = (z_ahc, F_ahc[, radiation states of the hydrodynamic platform][, elastic string
// states u_0, v_0, ..., u_N, v_N]); RigExtraLayout (models/rig/core.hpp) gives the offsets.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "models/rig/core.hpp"
#include "models/string/elastic_string.hpp"
#include "pneumatics/active_compensator.hpp"
#include "solver/constrained_system.hpp"

namespace heavesim {

/// The rig's extra states: see the file comment. No allocation.
class RigExtras : public ExtraStates {
 public:
  explicit RigExtras(RigCore& rig) : rig_(rig) {}
  int size() const override;
  void evaluate(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate) override;
  /// Hydrodynamic mode: releases the radiation-state binding of the platform's force element and
  /// evaluates the AHC rates with the platform's solved heave acceleration (the feed-forward).
  void finish(double t, const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& vdot, const double* e,
              double* e_rate) override;
  void jacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const override;
  std::string componentName(int k) const override;

  /// Elastic string (no-op with the rigid string): the drill line's top point (the crown block,
  /// earth frame, from its initial position), the string's rates into e_rate and the drill-line
  /// tension as the crown-block load (RigForceInputs::string_load).
  TopPoint stringTop(const ConstVecRef& q, const ConstVecRef& v, double t) const;
  /// Couplings of the elastic string (offsets oq, ov, oe of q, v, e): its band, the top node on
  /// the stroke (hydrodynamic platform: also on the platform's q and v), the rig accelerations on
  /// the top node (line tension).
  void stringJacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const;

 private:
  void stringPart(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate);
  /// Hydrodynamic mode: AHC measurements (earth-frame crown and platform heave) from the free joint.
  AhcInput hydroAhcInput(const ConstVecRef& q, const ConstVecRef& v) const;
  /// The AHC's friction estimate at the state's stroke rate (0 with the compensation off).
  double ahcFrictionEstimate(const ConstVecRef& v) const;
  RigCore& rig_;
};

}  // namespace heavesim

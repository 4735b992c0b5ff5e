// Stroke end stops of a cylinder: one-sided stiff spring-dampers at both ends of the stroke.
//
// Penetration (signed): delta = s - s_max above the upper stop, s - s_min below the lower stop,
// 0 inside [s_min, s_max]. Contact force along +s:
//   F = -sign(delta) * max(0, k |delta| + c w(|delta|) |delta|-rate),   w(z) = smoothstep(z / depth)
// where |delta|-rate = sign(delta) * sdot (> 0 while penetrating deeper). The damping weight w
// rises smoothly from 0 at first contact to 1 at `damping_depth`, so the force is continuous (C0)
// at contact and the damper acts only while in contact; the max(0, .) keeps the stop from pulling
// (no sticking on rebound). With damping_depth = 0 the full damping acts from first contact.
//
// Event reporting: endStopPenetration() is a pure function of the stroke; endStopGap() is a
// continuous function that crosses zero at every contact (for root finding). The caller records
// the hits; the force element keeps no history.
#pragma once

namespace heavesim {

struct EndStopParams {
  double lower_limit = -3.81;     ///< s_min, stroke at the lower stop, m (default: 7.62 m stroke about mid-stroke)
  double upper_limit = 3.81;      ///< s_max, stroke at the upper stop, m (> s_min)
  double stiffness = 1e9;         ///< k, contact stiffness, N/m (> 0)
  double damping = 1e7;           ///< c, contact damping, N s/m (>= 0)
  double damping_depth = 1e-3;    ///< penetration at which the full damping acts, m (>= 0)
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const EndStopParams& p);

/// Signed penetration at stroke s (m): > 0 beyond the upper stop, < 0 beyond the lower stop, else 0.
double endStopPenetration(const EndStopParams& p, double stroke);

/// Distance to the nearest stop, min(s - s_min, s_max - s), m: > 0 inside, 0 at contact, < 0 in contact.
double endStopGap(const EndStopParams& p, double stroke);

struct EndStopState {
  double force = 0.0;        ///< contact force along +stroke, N (pushes back into the stroke range)
  double penetration = 0.0;  ///< signed penetration as endStopPenetration(), m
};

/// Contact force at stroke s (m) and stroke rate sdot (m/s).
EndStopState endStop(const EndStopParams& p, double stroke, double stroke_rate);

}  // namespace heavesim

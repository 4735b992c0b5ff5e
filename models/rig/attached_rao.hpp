// Frequency-domain reference for the rig on the hydrodynamic platform (validation/README.md,
// "Rig on the hydrodynamic platform").
#pragma once

#include "models/rig/rig.hpp"
#include "solver/spatial.hpp"

namespace heavesim {

/// Frequency-domain reference for the coupled rig (per unit wave amplitude, WAMIT order, m/m and
/// rad/m, solveRao): the hydrodynamic platform with all of the rig's bodies rigidly attached at
/// the initial state (rigid-body mass matrix of all bodies about the reference point), restoring
/// C_buoyancy + the gravity terms of the total mass + the string's earth-fixed mud buoyancy at
/// the hook + station keeping, the drilling variant's damping. `rig` must be hydrodynamic.
Vec6c attachedRigRao(Rig& rig, double omega, double heading);

}  // namespace heavesim

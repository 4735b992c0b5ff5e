// The rig's mechanism (heave_rig.md): its multibody tree, loop closures and the elastic drill
// string component, built from RigParams.
//
// Frame: the root ("world") frame of the tree is the PLATFORM frame (derrick fixed to it), x
// horizontal in the plane of the mechanism, y out of plane (all revolute axes), z up. Its origin
// is the crown-block reference point at mid-stroke. The platform translates in heave with the
// prescribed z_p(t); the kernel sees it as pseudo-gravity (Data::base_acceleration = z_p'' e_z).
//
// Tree (bodies, joints) and closures:
//   derrick                fixed to the platform
//   ahc_tube               fixed to the derrick (vertical hydraulic cylinder)
//   ahc_rod                prismatic along z in the tube: q = s, the crown block's heave relative
//                          to the derrick from mid-stroke = the compensator STROKE (m)
//   crown_block            fixed to the AHC rod (the AHC guides the crown block vertically)
//   travelling_block, top_drive, drill_string   fixed below the crown block (rigid string, the
//                          rocker arms keep the drill-line length constant); absent with the
//                          elastic string (drill_string.model: elastic, see DrillStringModel)
//   cylinder_tube_{l,r}    revolute (y) to the derrick at (+-(c + d), -y_ref)
//   cylinder_rod_{l,r}     prismatic along the tube axis: q = extension x from mid-stroke (m)
//   rocker_lower_{l,r}     revolute (y) to the derrick at (+-a_x, a_z)
//   rocker_upper_{l,r}     revolute (y) to the lower link at the elbow
//   closures (revolute, y): rod end <-> crown-block pin (+-c, 0); upper link end <-> crown-block
//                          pin (+-b_x, b_z). In 3D each gives 5 rows of which 3 are redundant for
//                          the planar mechanism; the constraint machinery removes them.
// The mechanism has one degree of freedom (the stroke s).
//
// Hydrodynamic platform (RigParams::hydrodynamic.enabled; models/rig/vessel_coupling.hpp): the
// platform is body 1 with a free joint from the EARTH frame, the derrick is fixed to it at the
// crown-block reference height, there is no pseudo-gravity. The rigid drill string is then not
// part of the derrick: it hangs in the well, guided by the riser, and moves axially with the
// hook's vertical motion only (not as a rigid 800 m pendulum, nor carried around by the derrick
// top when the platform pitches):
//   drill_string           prismatic along the EARTH z axis from the earth, at the hook's rest
//                          height on the vertical through the platform's reference point (its
//                          mass there; the last body of the tree)
//   closure (in-plane, 1 row): the hook point (kStringTopDrop below the crown block) in the
//                          string's horizontal plane, i.e. z_string = z_hook
// so the string's weight, inertia and buoyancy load the hook along the earth vertical only, and
// the hook's horizontal motion (surge, the derrick top's pitch and roll motion) moves no string
// mass. In pure heave this is the prescribed mode's dynamics. Prescribed 6-DOF motion
// (platform.rao_file): the string's mass fixed at the hook.
#pragma once

#include <memory>
#include <vector>

#include "models/rig/params.hpp"
#include "models/rig/vessel_coupling.hpp"
#include "models/string/drill_string.hpp"
#include "models/string/elastic_string.hpp"
#include "solver/constraints.hpp"
#include "solver/model.hpp"

namespace heavesim {

/// Indices of the rig's bodies and coordinates.
struct RigLayout {
  int platform = 0;                  ///< hydrodynamic mode: the platform body (free joint, v indices 0..5), else 0
  int crown = 0, string = 0, ahc_rod = 0;
  int tube[2]{}, rod[2]{}, lower[2]{}, upper[2]{};
  int v_stroke = 0, v_rod[2]{};      ///< velocity indices
  int q_stroke = 0, q_rod[2]{};      ///< configuration indices (= the velocity indices without the platform)
};

/// The rig's tree, closures and layout (the tree above), not yet assembled.
struct RigTree {
  Model model;
  std::vector<LoopClosure> closures;
  RigLayout layout;
  Vec3 string_com;  ///< rigid string: its centre of mass in its body's frame (the crown block's, or its own), m
};

/// The rig's tree; with `platform`, body 1 is the floating platform and the derrick is fixed to it.
RigTree buildRigTree(const RigParams& p, const DrillStringLoad& load, const RigPlatform* platform);

/// The rig's elastic string (sections etc. from p.drill_string, drill-line top); p validated.
std::unique_ptr<ElasticString> makeElasticString(const RigParams& p);

}  // namespace heavesim

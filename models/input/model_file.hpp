// Multibody model files (YAML): bodies, joints, gravity. The kernel itself knows no YAML.
//
//   gravity: [0, 0, -9.80665]          # m/s^2, world frame (optional, this default)
//   bodies:                            # in topological order: a parent before its children
//     - name: link1
//       parent: world                  # 'world' or the name of a body above
//       joint:
//         type: revolute               # fixed | revolute | prismatic | spherical | free
//         axis: [0, 0, 1]              # revolute/prismatic, joint frame (normalised)
//         position: [0, 0, 0]          # joint frame origin in the parent body frame, m
//         rpy: [0, 0, 0]               # joint frame orientation, rad: R = Rz(y) Ry(p) Rx(r)
//         stiffness: 0                 # N m/rad or N/m (1-DOF joints)
//         damping: 0                   # N m s/rad or N s/m (1-DOF joints)
//         rest: 0                      # spring rest position, rad or m
//       mass: 1.0                      # kg (> 0; >= 0 on a fixed joint)
//       com: [0, 0, -0.5]              # centre of mass in the body frame, m
//       inertia: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]   # about the COM, body axes, kg m^2
//       added_inertia: [36 numbers]    # optional 6x6 non-gravitating inertia, row-major,
//                                      # angular first (e.g. hydrodynamic added mass)
#pragma once

#include <string>

#include "models/input/yaml_input.hpp"
#include "solver/model.hpp"

namespace heavesim {

Model loadModelFile(const std::string& path);
Model loadModelString(const std::string& yaml, const std::string& name = "<string>");
Model parseModel(const InputNode& root);

}  // namespace heavesim

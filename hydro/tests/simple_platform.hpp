// A simple platform for unit tests: 1e6 kg, centre of mass 5 m below the reference point.
#pragma once

#include "hydro/platform.hpp"

namespace heavesim::test {

inline PlatformParams simplePlatform() {
  PlatformParams p;
  p.mass = 1e6;
  p.com = Vec3(0, 0, -5);
  p.inertia_com = Vec3(1e8, 1e8, 2e8).asDiagonal();
  return p;
}

}  // namespace heavesim::test

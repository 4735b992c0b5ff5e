#include "models/vessel/volturnus.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace heavesim {

namespace {

constexpr double kPi = std::numbers::pi;

// Natural frequency of one DOF with frequency-dependent added mass: w = sqrt(C / (M + A(w))).
double naturalFrequency(const HydroDatabase& db, int i, double M, double C) {
  double w = std::sqrt(C / (M + db.A_inf(i, i)));
  for (int it = 0; it < 50; ++it) w = std::sqrt(C / (M + db.addedMass(w)(i, i)));
  return w;
}

}  // namespace

std::string bundledVolturnusDirectory() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return std::string(s ? s : HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/";
}

std::string bundledHydroDatabase() { return bundledVolturnusDirectory() + "IEA-15-240-RWT-UMaineSemi.1"; }

std::string bundledHullMesh() { return bundledVolturnusDirectory() + "IEA-15-240-RWT.gdf"; }

PlatformParams volturnusDrillingPlatform(const HydroDatabase& db) {
  PlatformParams p;
  const double V = 20132.0;  // WAMIT VOLZ, m^3
  const double m_hull = kVolturnusHullMass, z_hull = -14.4;
  const Mat3 I_hull = Vec3(1.2507e10, 1.2507e10, 2.3667e10).asDiagonal();
  const double m_eq = db.rho * V - m_hull, z_eq = kVolturnusEquipmentHeight;  // drilling equipment as a point mass
  p.mass = m_hull + m_eq;
  p.com = Vec3(0, 0, (m_hull * z_hull + m_eq * z_eq) / p.mass);
  const double dh = z_hull - p.com.z(), de = z_eq - p.com.z();
  p.inertia_com = I_hull;
  p.inertia_com(0, 0) += m_hull * dh * dh + m_eq * de * de;
  p.inertia_com(1, 1) += m_hull * dh * dh + m_eq * de * de;
  p.displaced_volume = V;
  // 5 % of critical (viscous) damping in heave, roll and pitch
  const Mat6 C = totalRestoring(db, p);
  const double M_dof[6] = {p.mass, p.mass, p.mass, p.inertia_com(0, 0) + p.mass * p.com.z() * p.com.z(),
                           p.inertia_com(1, 1) + p.mass * p.com.z() * p.com.z(), p.inertia_com(2, 2)};
  for (int i : {2, 3, 4}) {
    const double wn = naturalFrequency(db, i, M_dof[i], C(i, i));
    p.B_linear(i, i) = 2.0 * 0.05 * (M_dof[i] + db.addedMass(wn)(i, i)) * wn;
  }
  // station keeping: 120 s surge/sway, 80 s yaw, 10 % of critical
  auto spring = [&](int i, double M, double T, double& k, double& c) {
    const double w = 2.0 * kPi / T;
    const double Mt = M + db.addedMass(w)(i, i);
    k = Mt * w * w;
    c = 2.0 * 0.1 * Mt * w;
  };
  spring(0, p.mass, 120.0, p.k_surge, p.c_surge);
  spring(1, p.mass, 120.0, p.k_sway, p.c_sway);
  spring(5, p.inertia_com(2, 2), 80.0, p.k_yaw, p.c_yaw);
  validatePlatformParams(p);
  return p;
}

}  // namespace heavesim

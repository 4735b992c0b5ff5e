#include "models/rig/topology.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/spatial.hpp"

namespace heavesim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Mat3 rotY(double a) { return axisAngle(Vec3::UnitY(), a); }
Mat3 rotX(double a) { return axisAngle(Vec3::UnitX(), a); }

/// Slender body along its local z: centre of mass at (0, 0, c), length l.
Mat6 slender(double m, double c, double l) {
  const double r = 0.1;  // radius for the (small) axial inertia, m
  const Mat3 I = Vec3(m * l * l / 12.0, m * l * l / 12.0, 0.5 * m * r * r).asDiagonal();
  return rigidInertia(m, Vec3(0, 0, c), I);
}

/// Compact block (1 m radius of gyration) with centre of mass at c.
Mat6 block(double m, const Vec3& c) { return rigidInertia(m, c, (m * Mat3::Identity()).eval()); }

/// Elbow of a two-link arm from pivot a to end b (x-z plane), elbow on the upper side.
Vec3 elbow(const Vec3& a, const Vec3& b, double l1, double l2) {
  const Vec3 e = b - a;
  const double D = e.norm();
  const Vec3 u = e / D;
  const double along = (l1 * l1 - l2 * l2 + D * D) / (2.0 * D);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  Vec3 n(-u.z(), 0.0, u.x());
  if (n.z() < 0.0 || (n.z() == 0.0 && n.x() * a.x() < 0.0)) n = -n;
  return a + along * u + h * n;
}

}  // namespace

/// The rig's tree; with `platform`, body 1 is the floating platform and the derrick is fixed to it.
RigTree buildRigTree(const RigParams& p, const DrillStringLoad& load, const RigPlatform* platform) {
  RigTree b;
  Model& m = b.model;
  RigLayout& L = b.layout;
  m.gravity = Vec3(0.0, 0.0, -p.drill_string.gravity);
  const RigGeometry& g = p.geometry;
  const RigMasses& ms = p.masses;
  if (platform) L.platform = platform->addBody(m);
  const int derrick = m.addBody(L.platform, Joint::fixed(platform ? platform->derrickPlacement() : SE3::Identity()),
                                block(1000.0, Vec3::Zero()), "derrick");
  const int ahc_tube = m.addBody(derrick, Joint::fixed(), block(1000.0, Vec3(0, 0, -2.0)), "ahc_tube");
  L.ahc_rod = m.addBody(ahc_tube, Joint::prismatic(Vec3::UnitZ()), block(ms.ahc_rod, Vec3(0, 0, -2.0)), "ahc_rod");
  L.crown = m.addBody(L.ahc_rod, Joint::fixed(), block(ms.crown_block, Vec3::Zero()), "crown_block");
  L.string = -1;
  if (p.string_model == DrillStringModel::Rigid) {  // elastic: blocks and string are the ElasticString
    m.addBody(L.crown, Joint::fixed(), block(p.drill_string.travelling_block_mass, Vec3(0, 0, -kTravellingBlockDrop)),
              "travelling_block");
    m.addBody(L.crown, Joint::fixed(), block(p.drill_string.top_drive_mass, Vec3(0, 0, -kTopDriveDrop)), "top_drive");
    // prescribed heave: fixed below the crown block at its own centre; prescribed 6-DOF motion
    // (platform.rao_file): the string's mass at the hook; hydrodynamic platform: its own body,
    // moving along the earth vertical with the hook (below, after the mechanism)
    if (!platform) {
      b.string_com = Vec3(0, 0, -kStringTopDrop - (p.platform.rao_table ? 0.0 : 0.5 * load.string_length));
      L.string = m.addBody(L.crown, Joint::fixed(),
                           rigidInertia(load.string_mass, b.string_com, (load.string_mass * Mat3::Identity()).eval()),
                           "drill_string");
    }
  }
  L.v_stroke = m.idx_v[L.ahc_rod];
  L.q_stroke = m.idx_q[L.ahc_rod];

  const Mat3 to_y = rotX(-0.5 * kPi);  // closure frames: z along the world y axis (revolute axis)
  for (int k = 0; k < 2; ++k) {
    const double sx = k == 0 ? -1.0 : 1.0;
    const char* side = k == 0 ? "_l" : "_r";
    // cylinder: tube pinned to the derrick, rod sliding along the tube axis, rod end pinned to the crown block
    const Vec3 pd(sx * (g.cylinder_crown_pin_x + g.cylinder_offset), 0.0, -g.cylinder_height);
    const Vec3 pc(sx * g.cylinder_crown_pin_x, 0.0, 0.0);
    const double lref = (pc - pd).norm();
    const double th = std::atan2(pc.x() - pd.x(), pc.z() - pd.z());
    L.tube[k] = m.addBody(derrick, Joint::revolute(Vec3::UnitY(), SE3(rotY(th), pd)),
                          slender(ms.cylinder_tube, 0.25 * lref, 0.5 * lref), std::string("cylinder_tube") + side);
    L.rod[k] = m.addBody(L.tube[k], Joint::prismatic(Vec3::UnitZ()), slender(ms.cylinder_rod, 0.75 * lref, 0.5 * lref),
                         std::string("cylinder_rod") + side);
    L.v_rod[k] = m.idx_v[L.rod[k]];
    L.q_rod[k] = m.idx_q[L.rod[k]];
    b.closures.push_back({std::string("cylinder") + side + "_crown", ClosureType::Revolute, L.rod[k],
                          SE3(to_y, Vec3(0, 0, lref)), L.crown, SE3(to_y, pc)});
    // rocker arm: lower link pinned to the derrick, upper link to the lower link and to the crown block
    const Vec3 pa(sx * g.rocker_derrick_pin_x, 0.0, g.rocker_derrick_pin_z);
    const Vec3 pb(sx * g.rocker_crown_pin_x, 0.0, g.rocker_crown_pin_z);
    const double l1 = g.rocker_lower_length, l2 = g.rocker_upper_length;
    const Vec3 e = elbow(pa, pb, l1, l2);
    const double th1 = std::atan2(e.x() - pa.x(), e.z() - pa.z());
    const double th2 = std::atan2(pb.x() - e.x(), pb.z() - e.z());
    L.lower[k] = m.addBody(derrick, Joint::revolute(Vec3::UnitY(), SE3(rotY(th1), pa)),
                           slender(ms.rocker_link, 0.5 * l1, l1), std::string("rocker_lower") + side);
    L.upper[k] = m.addBody(L.lower[k], Joint::revolute(Vec3::UnitY(), SE3(rotY(th2 - th1), Vec3(0, 0, l1))),
                           slender(ms.rocker_link, 0.5 * l2, l2), std::string("rocker_upper") + side);
    b.closures.push_back({std::string("rocker") + side + "_crown", ClosureType::Revolute, L.upper[k],
                          SE3(to_y, Vec3(0, 0, l2)), L.crown, SE3(to_y, pb)});
  }
  if (platform && p.string_model == DrillStringModel::Rigid) {
    // the hanging string: prismatic along the earth z axis from the earth, its origin (and centre
    // of mass) at the hook's rest height on the vertical through the platform's reference point,
    // tied to the hook by one row, z_string = z_hook (in-plane closure: the hook stays in the
    // string's horizontal plane and slides freely in it). Its weight, inertia and mud buoyancy act
    // along the earth vertical only; the horizontal reaction goes to the earth (the well).
    const double z_hook = platform->derrickPlacement().p.z() - kStringTopDrop;
    b.string_com = Vec3::Zero();
    L.string = m.addBody(0, Joint::prismatic(Vec3::UnitZ(), SE3(Mat3::Identity(), Vec3(0, 0, z_hook))),
                         rigidInertia(load.string_mass, b.string_com, (load.string_mass * Mat3::Identity()).eval()),
                         "drill_string");
    b.closures.push_back({"drill_string_hook", ClosureType::InPlane, L.string, SE3::Identity(), L.crown,
                          SE3(Mat3::Identity(), Vec3(0, 0, -kStringTopDrop))});
  }
  return b;
}

std::unique_ptr<ElasticString> makeElasticString(const RigParams& p) {
  ElasticStringParams e = p.elastic_string;
  e.string = p.drill_string;
  e.top = StringTop::DrillLine;
  return std::make_unique<ElasticString>(e);
}

}  // namespace heavesim

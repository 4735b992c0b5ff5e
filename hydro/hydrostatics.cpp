#include "hydro/hydrostatics.hpp"

#include "hydro/database.hpp"

namespace heavesim {

Vec6 linearHydrostatics(const Mat6& C_buoyancy, double displaced_volume, double rho, double g, const Vec6& eta) {
  Vec6 f = -C_buoyancy * eta;
  f(2) += rho * g * displaced_volume;
  return f;
}

namespace {

struct Vert {
  Vec3 r;    // world position relative to the body origin (world axes)
  double d;  // depth below the surface zeta - z (m)
};

inline void accumulate(const Vert& p0, const Vert& p1, const Vert& p2, double rho_g, HydrostaticLoad& out) {
  const Vec3 an = 0.5 * (p1.r - p0.r).cross(p2.r - p0.r);
  const double pc = rho_g * (p0.d + p1.d + p2.d) / 3.0;
  out.force -= pc * an;
  // int p r dA, exact (p and r linear) by the edge-midpoint rule
  const Vec3 pr = (rho_g / 3.0) * (0.25 * (p0.d + p1.d) * (p0.r + p1.r) + 0.25 * (p1.d + p2.d) * (p1.r + p2.r) +
                                   0.25 * (p2.d + p0.d) * (p2.r + p0.r));
  out.moment -= pr.cross(an);
  out.wetted_area += an.norm();
}

}  // namespace

HydrostaticLoad nonlinearHydrostatics(const TriMesh& mesh_body, const SE3& X_world_body, double rho, double g,
                                      const WaveField* waves, double t) {
  HydrostaticLoad out;
  const double rho_g = rho * g;
  const Mat3& R = X_world_body.R;
  const Vec3& o = X_world_body.p;
  for (const Triangle& tri : mesh_body.tri) {
    Vert v[3];
    const Vec3* pb[3] = {&tri.a, &tri.b, &tri.c};
    int wet = 0;
    for (int k = 0; k < 3; ++k) {
      v[k].r.noalias() = R * (*pb[k]);
      const Vec3 pw = v[k].r + o;
      const double zeta = waves ? waves->elevation(t, pw.x(), pw.y()) : 0.0;
      v[k].d = zeta - pw.z();
      wet += v[k].d > 0.0 ? 1 : 0;
    }
    if (wet == 0) continue;
    if (wet == 3) {
      accumulate(v[0], v[1], v[2], rho_g, out);
      continue;
    }
    // Sutherland-Hodgman against d > 0, orientation preserved; at most 4 vertices
    Vert poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Vert& a = v[k];
      const Vert& b = v[(k + 1) % 3];
      const bool ina = a.d > 0.0, inb = b.d > 0.0;
      if (ina) poly[n++] = a;
      if (ina != inb) {
        const double s = a.d / (a.d - b.d);
        poly[n++] = Vert{a.r + s * (b.r - a.r), 0.0};
      }
    }
    for (int k = 1; k + 1 < n; ++k) accumulate(poly[0], poly[k], poly[k + 1], rho_g, out);
  }
  return out;
}

MeshHydrostatics meshHydrostatics(const TriMesh& wetted, double rho, double g, double mass, const Vec3& r_G) {
  MeshHydrostatics h;
  const SurfaceIntegrals& s = h.integrals = surfaceIntegrals(wetted);
  h.volume = s.vol.z();
  if (h.volume != 0.0) h.centre_of_buoyancy = s.moment / h.volume;
  const Vec3& b = h.centre_of_buoyancy;
  const double rg = rho * g, V = h.volume;
  Mat6& C = h.C;
  C(2, 2) = rg * s.wp_area;
  C(2, 3) = C(3, 2) = rg * s.wp_y;
  C(2, 4) = C(4, 2) = -rg * s.wp_x;
  C(3, 3) = rg * (s.wp_yy + V * b.z());
  C(4, 4) = rg * (s.wp_xx + V * b.z());
  C(3, 4) = C(4, 3) = -rg * s.wp_xy;
  C(3, 5) = -rg * V * b.x();
  C(4, 5) = -rg * V * b.y();
  C += gravityRestoring(mass, r_G, g);
  return h;
}

}  // namespace heavesim

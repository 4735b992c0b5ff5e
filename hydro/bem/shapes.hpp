// Simple analytic panel meshes for tests and validation of the panel solver (hydro/bem).
#pragma once

#include <cmath>

#include "hydro/bem/panel_mesh.hpp"

namespace heavesim::bem {

/// A floating hemisphere of radius a (m), centre at the origin, z <= 0: nt panels from the waterline
/// to the bottom pole (equal polar angles), nphi over the azimuth of the stored part; quarter:
/// the part x >= 0, y >= 0 with isx = isy = true, else the whole body. With lid, the interior
/// waterplane disc as (nt / 2 rings of) lid panels (normal +z).
inline PanelMesh hemisphereMesh(double a, int nt, int nphi, bool quarter, bool lid) {
  PanelMesh mesh;
  mesh.isx = mesh.isy = quarter;
  const double pi = 3.14159265358979323846;
  const double span = quarter ? 0.5 * pi : 2.0 * pi;
  auto pt = [&](double th, double ph) {  // th: polar angle from the bottom pole
    return Vec3(a * std::sin(th) * std::cos(ph), a * std::sin(th) * std::sin(ph), -a * std::cos(th));
  };
  auto add = [&](Panel p, const Vec3& out, bool is_lid) {
    finishPanel(p);
    if (p.normal.dot(out) < 0.0) {  // orient the normal out of the body
      if (p.nvert == 4) std::swap(p.v[1], p.v[3]);
      else std::swap(p.v[1], p.v[2]);
      finishPanel(p);
    }
    p.lid = is_lid;
    mesh.panels.push_back(p);
  };
  for (int i = 0; i < nt; ++i) {
    const double t0 = 0.5 * pi * i / nt, t1 = 0.5 * pi * (i + 1) / nt;
    for (int j = 0; j < nphi; ++j) {
      const double p0 = span * j / nphi, p1 = span * (j + 1) / nphi;
      Panel p;
      if (i == 0) {
        p.nvert = 3;
        p.v = {pt(0.0, 0.0), pt(t1, p0), pt(t1, p1), pt(t1, p1)};
      } else {
        p.v = {pt(t0, p0), pt(t1, p0), pt(t1, p1), pt(t0, p1)};
      }
      Panel q = p;
      finishPanel(q);
      add(p, q.centroid, false);
    }
  }
  if (lid) {
    const int nr = std::max(1, nt / 2);
    for (int i = 0; i < nr; ++i) {
      const double r0 = a * i / nr, r1 = a * (i + 1) / nr;
      for (int j = 0; j < nphi; ++j) {
        const double p0 = span * j / nphi, p1 = span * (j + 1) / nphi;
        Panel p;
        auto q = [&](double r, double ph) { return Vec3(r * std::cos(ph), r * std::sin(ph), 0.0); };
        if (i == 0) {
          p.nvert = 3;
          p.v = {q(0.0, 0.0), q(r1, p0), q(r1, p1), q(r1, p1)};
        } else {
          p.v = {q(r0, p0), q(r1, p0), q(r1, p1), q(r0, p1)};
        }
        add(p, Vec3::UnitZ(), true);
      }
    }
  }
  return mesh;
}

}  // namespace heavesim::bem

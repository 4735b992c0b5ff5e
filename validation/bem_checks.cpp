#include "validation/bem_checks.hpp"

#include <cmath>
#include <string>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/io/wamit.hpp"
#include "validation/hulme1982.hpp"

namespace heavesim::validation {

CheckRows bemHemisphereHulme() {
  bem::BemOptions o;
  o.formulation = bem::BemOptions::Formulation::Potential;
  o.rho = 1000.0;
  o.g = 9.81;
  const bem::PanelMesh m = bem::hemisphereMesh(1.0, 16, 16, true, true);
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846;  // the displaced mass, kg
  const HulmeRow heave[] = {kHulmeHeave[5], kHulmeHeave[10]};     // K a = 0.5, 1.0
  const HulmeRow surge[] = {kHulmeSurge[4], kHulmeSurge[9]};
  const auto res = bem::solveFrequencies(m, {std::sqrt(0.5 * o.g), std::sqrt(1.0 * o.g)}, {}, o);
  const char* src = "Hulme (1982), floating hemisphere";
  CheckRows rows;
  for (int k = 0; k < 2; ++k) {
    const double w = res[k].omega;
    const std::string at = " at K a = " + std::string(k == 0 ? "0.5" : "1") + " (16 x 16 per quarter, lid)";
    rows.push_back({"bem", "hemisphere heave added mass / (rho 2/3 pi a^3)" + at, "-", heave[k].A,
                    res[k].A(2, 2) / unit, 0.02, true, src});
    rows.push_back({"bem", "hemisphere heave damping / (rho 2/3 pi a^3 w)" + at, "-", heave[k].B,
                    res[k].B(2, 2) / unit / w, 0.02, true, src});
    rows.push_back({"bem", "hemisphere surge added mass / (rho 2/3 pi a^3)" + at, "-", surge[k].A,
                    res[k].A(0, 0) / unit, 0.02, true, src});
    rows.push_back({"bem", "hemisphere surge damping / (rho 2/3 pi a^3 w)" + at, "-", surge[k].B,
                    res[k].B(0, 0) / unit / w, 0.02, true, src});
  }
  return rows;
}

CheckRows bemVolturnusLimits() {
  const std::string dir = sourceRoot() + "/hydro/data/volturnus_s/";
  const bem::PanelMesh mesh = readGdfPanels(dir + "IEA-15-240-RWT.gdf").mesh;
  const WamitRadiation w = readWamit1(dir + "IEA-15-240-RWT-UMaineSemi.1");
  bem::BemOptions o;
  o.formulation = bem::BemOptions::Formulation::Potential;
  const Mat6 a0 = bem::limitAddedMass(mesh, false, o), ainf = bem::limitAddedMass(mesh, true, o);
  const char* src = "the shipped WAMIT .1 (IEA-15-240-RWT-UMaineSemi, PER = -1 / 0 rows)";
  const char* name[3] = {"A11", "A33", "A55"};
  const char* unit[3] = {"kg", "kg", "kg m^2"};
  const int idx[3] = {0, 2, 4};
  CheckRows rows;
  for (int q = 0; q < 3; ++q) {
    const int i = idx[q];
    rows.push_back({"bem", std::string("VolturnUS-S ") + name[q] + "(0), deep water", unit[q], w.A0(i, i), a0(i, i), 0.01,
                    true, src});
    rows.push_back({"bem", std::string("VolturnUS-S ") + name[q] + "(inf), deep water", unit[q], w.A_inf(i, i),
                    ainf(i, i), 0.01, true, src});
  }
  return rows;
}

}  // namespace heavesim::validation

// heavesim hydro hull HULL.yaml --out HULL.gdf   parametric semi-submersible panel mesh
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/lid.hpp"
#include "hydro/panel_check.hpp"
#include "models/input/hull_file.hpp"

namespace heavesim::app {

namespace po = boost::program_options;

int hydroHull(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim hydro hull HULL.yaml --out HULL.gdf [options]\n"
      "Meshes the semi-submersible described in HULL.yaml (examples/semi_hull.yaml) into a WAMIT low-order .gdf:\n"
      "the wetted surface cut at z = 0 (ULEN = 1 m; one half or quarter with ISY/ISX when symmetric) followed by the\n"
      "interior free-surface lid panels\n"
      "in z = 0 (WAMIT's IRR = 1 convention: lid and body in one file), checked as `hydro bem` checks its input.\n"
      "Prints the panel counts and the mesh hydrostatics against the closed forms of the primitives.\n"
      "Options");
  opts.add_options()("help,h", "this help")("out", po::value<std::string>(), "output .gdf path")(
      "panel-size", po::value<double>(), "target panel size, m (default: the file's panel_size)")(
      "lid", po::value<std::string>()->default_value("auto"), "auto: write the lid panels; none: the body only")(
      "symmetry", po::value<std::string>()->default_value("auto"),
      "auto: write one half (quarter) with ISY (ISX) when the description is mirror-symmetric about y = 0 (x = 0); none: the full body")(
      "rho", po::value<double>()->default_value(1025.0), "water density for the printed restoring, kg/m^3")(
      "g", po::value<double>()->default_value(9.80665), "gravity, m/s^2 (also written as GRAV)");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "hull", 1, vm)) return kOk;
  if (!vm.count("hull")) throw UsageError("missing HULL.yaml");
  if (!vm.count("out")) throw UsageError("missing --out HULL.gdf");
  const std::string lid_mode = vm["lid"].as<std::string>();
  if (lid_mode != "auto" && lid_mode != "none") throw UsageError("--lid: expected auto or none, got '" + lid_mode + "'");
  const std::string sym_mode = vm["symmetry"].as<std::string>();
  if (sym_mode != "auto" && sym_mode != "none") throw UsageError("--symmetry: expected auto or none, got '" + sym_mode + "'");
  const double rho = vm["rho"].as<double>(), g = vm["g"].as<double>();
  if (!(rho > 0.0) || !(g > 0.0)) throw UsageError("--rho and --g must be positive");
  const std::string path = vm["hull"].as<std::string>();
  const HullFile f = loadHullFile(path);
  double h = f.panel_size;
  if (vm.count("panel-size")) {
    h = vm["panel-size"].as<double>();
    if (!(h > 0.0)) throw UsageError("--panel-size must be positive (m)");
  }
  if (!(h > 0.0)) throw UsageError("no panel size: give panel_size in " + path + " or --panel-size");
  bem::PanelMesh mesh = buildSemiHull(f.hull, h, sym_mode == "auto");
  if (lid_mode == "auto") mesh = withLid(mesh);
  const MeshCheckReport rep = checkPanelMesh(mesh, path);
  const MeshHydrostatics hs = meshHydrostatics(toTriMesh(mesh), rho, g);
  const std::string out = vm["out"].as<std::string>();
  writeGdf(out, mesh, "heavesim hydro hull " + path + ", panel size " + std::to_string(h) + " m", g);
  const double V = semiHullVolume(f.hull), A = semiHullWaterplaneArea(f.hull);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "hydro hull: %d body panels, %d lid panels (ISX %d, ISY %d), panel size %.4g m\n"
                "  volume %.6g m^3 (primitives %.6g, %+.2e)  VOLX VOLY VOLZ %.6g %.6g %.6g m^3\n"
                "  waterplane %.6g m^2 (primitives %.6g, %+.2e)  centre of buoyancy (%.4g, %.4g, %.4g) m\n"
                "  C33 %.6g N/m  C44 %.6g  C55 %.6g N m/rad (buoyancy and waterplane, CG at the origin)\n",
                rep.body_panels, rep.lid_panels, mesh.isx ? 1 : 0, mesh.isy ? 1 : 0, h, hs.volume, V, hs.volume / V - 1.0, hs.integrals.vol.x(),
                hs.integrals.vol.y(), hs.integrals.vol.z(), hs.integrals.wp_area, A, hs.integrals.wp_area / A - 1.0,
                hs.centre_of_buoyancy.x(), hs.centre_of_buoyancy.y(), hs.centre_of_buoyancy.z(), hs.C(2, 2), hs.C(3, 3),
                hs.C(4, 4));
  std::cout << buf << "wrote " << out << "\n";
  return kOk;
}

}  // namespace heavesim::app

// heavesim hydro bem MESH.gdf --out DIR [...]: hydrodynamic database from a hull mesh with the
// built-in panel solver (hydro/bem, issue 13). Writes DIR/<stem>.1, .3, .hst (WAMIT format), the
// mesh with the lid it used (DIR/<stem>.gdf) and DIR/bem.log.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include <boost/program_options.hpp>

#include "app/common.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/errors.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/lid.hpp"
#include "hydro/mesh.hpp"
#include "hydro/panel_check.hpp"

namespace po = boost::program_options;

namespace heavesim::app {

namespace {

/// "START:STOP:STEP" (stop included) or "V1,V2,...".
std::vector<double> parseGrid(const std::string& text, const std::string& option) {
  if (text.find(':') != std::string::npos) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, ':')) {
      try {
        size_t used = 0;
        v.push_back(std::stod(part, &used));
        if (used != part.size()) throw std::invalid_argument(part);
      } catch (const std::exception&) {
        throw UsageError(option + ": '" + part + "' is not a number");
      }
    }
    if (v.size() != 3 || !(v[2] > 0.0) || v[1] < v[0])
      throw UsageError(option + ": expected START:STOP:STEP with STEP > 0 and STOP >= START");
    std::vector<double> out;
    const int n = static_cast<int>(std::floor((v[1] - v[0]) / v[2] + 1e-9));
    for (int k = 0; k <= n; ++k) out.push_back(v[0] + k * v[2]);
    return out;
  }
  const Eigen::VectorXd l = parseNumberList(text, option);
  return std::vector<double>(l.data(), l.data() + l.size());
}

double maxAsymmetry(const Mat6& M) {  // max |M_ij - M_ji| / max |M_ij|
  const double s = M.cwiseAbs().maxCoeff();
  return s > 0 ? (M - M.transpose()).cwiseAbs().maxCoeff() / s : 0.0;
}

}  // namespace

int hydroBem(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim hydro bem MESH.gdf --out DIR [options]\n"
      "Linear potential flow by the built-in panel solver (constant sources, infinite or finite depth): radiation in six\n"
      "modes about the origin, diffraction for the headings, zero- and infinite-frequency added mass, the mesh\n"
      "hydrostatics. Writes DIR/<stem>.1, .3, .hst (WAMIT nondimensional format, readable by hydro fit, hydro rao,\n"
      "platform and run), DIR/<stem>.gdf (the mesh with the lid used) and DIR/bem.log.\n"
      "Options");
  addHydroOptions(opts, false);
  opts.add_options()("omega", po::value<std::string>()->default_value("0.1:2.0:0.1"), "frequencies, rad/s: LIST or START:STOP:STEP")
      ("headings", po::value<std::string>()->default_value("0"), "wave headings (propagation direction), deg: LIST or START:STOP:STEP")
      ("depth", po::value<std::string>()->default_value("inf"), "water depth, m, or inf (deep water)")
      ("lid", po::value<std::string>()->default_value("auto"),
       "irregular-frequency lid: auto (the mesh's, else built) or none")
      ("formulation", po::value<std::string>()->default_value("potential"),
       "source (source distribution) or potential (Green's theorem for the potential, as WAMIT's low-order method; the lid by the extended equation, as its IRR = 1)")
      ("jobs", po::value<int>()->default_value(1), "frequencies solved at once (threads; with 2 or more, the zero- and infinite-frequency limits at once too)");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "mesh", 1, vm)) return kOk;
  if (!vm.count("mesh")) throw UsageError("missing MESH (a WAMIT low-order .gdf file)");
  if (!vm.count("out")) throw UsageError("missing --out DIR");
  const std::vector<double> omegas = parseGrid(vm["omega"].as<std::string>(), "--omega");
  for (double w : omegas)
    if (!(w > 0.0)) throw UsageError("--omega: frequencies must be > 0 rad/s");
  const std::vector<double> headings_deg = parseGrid(vm["headings"].as<std::string>(), "--headings");
  const std::string depth = vm["depth"].as<std::string>(), formulation = vm["formulation"].as<std::string>();
  std::string lid = vm["lid"].as<std::string>();
  double depth_m = std::numeric_limits<double>::infinity();
  if (depth != "inf") {
    double h = 0.0;
    try {
      size_t used = 0;
      h = std::stod(depth, &used);
      if (used != depth.size()) throw std::invalid_argument(depth);
    } catch (const std::exception&) {
      throw UsageError("--depth: expected a depth in m or inf, got '" + depth + "'");
    }
    if (!(h > 0.0) || !std::isfinite(h)) throw UsageError("--depth: must be > 0 m or inf");
    depth_m = h;
  }
  if (lid != "auto" && lid != "none") throw UsageError("--lid: expected auto or none, got '" + lid + "'");
  const std::optional<bem::BemOptions::Formulation> form = bem::parseFormulation(formulation);
  if (!form) throw UsageError("--formulation: expected source or potential, got '" + formulation + "'");
  const int jobs = vm["jobs"].as<int>();
  if (jobs < 1) throw UsageError("--jobs: must be >= 1");
  const HydroConstants c = hydroConstants(vm);
  bem::BemOptions o;
  o.rho = c.rho;
  o.g = c.g;
  o.jobs = jobs;
  o.depth = depth_m;
  o.formulation = *form;

  const std::string mesh_path = vm["mesh"].as<std::string>();
  GdfMesh gdf = readGdfPanels(mesh_path);
  const MeshCheckReport check = checkPanelMesh(gdf.mesh, mesh_path, gdf.file_panel, gdf.file_line);
  bem::PanelMesh mesh = gdf.mesh;
  if (lid == "none") {
    o.use_lid = false;
  } else if (mesh.bodyCount() == mesh.size()) {
    mesh = withLid(mesh);
  }
  if (std::isfinite(o.depth)) {
    double zmin = 0.0;
    int worst = 0;
    for (int i = 0; i < mesh.size(); ++i)
      for (int k = 0; k < mesh.panels[i].nvert; ++k)
        if (mesh.panels[i].v[k].z() < zmin) {
          zmin = mesh.panels[i].v[k].z();
          worst = i;
        }
    if (!(zmin > -o.depth))
      throw UsageError("--depth " + depth + ": " + mesh_path +
                       (worst < static_cast<int>(gdf.file_panel.size())
                            ? ":" + std::to_string(gdf.file_line[worst]) + ": panel " + std::to_string(gdf.file_panel[worst])
                            : std::string(": a lid panel")) +
                       " reaches z = " + std::to_string(zmin) + " m, at or below the sea bed");
  }
  const int nlid = o.use_lid ? mesh.size() - mesh.bodyCount() : 0;
  const MeshHydrostatics hs = meshHydrostatics(toTriMesh(mesh), o.rho, o.g);

  const std::filesystem::path dir = vm["out"].as<std::string>();
  makeOutputDirectory(dir);
  const std::string stem = std::filesystem::path(mesh_path).stem().string();
  std::ostringstream log;
  char buf[256];
  std::snprintf(buf, sizeof buf, "mesh %s: %d body panels, %d lid panels%s, ISX %d ISY %d (%d independent systems of %d)\n",
                mesh_path.c_str(), mesh.bodyCount(), nlid, lid == "none" ? " (lid off)" : "", mesh.isx, mesh.isy,
                (mesh.isx ? 2 : 1) * (mesh.isy ? 2 : 1), mesh.bodyCount() + nlid);
  log << buf;
  log << "formulation: " << formulation
      << (*form == bem::BemOptions::Formulation::Potential ? " (Green's theorem for the potential on the panels, total diffraction potential)\n"
                                     : " (source distribution)\n");
  if (std::isfinite(o.depth))
    std::snprintf(buf, sizeof buf,
                  "water depth: %.6g m (finite-depth Green function; wavenumber from k tanh kh = w^2/g; the limits with the "
                  "sea bed's images, the zero-frequency heave entries as the finite part of their log divergence, "
                  "hydro/bem/README.md)\n",
                  o.depth);
  else
    std::snprintf(buf, sizeof buf, "water depth: infinite\n");
  log << buf;
  std::snprintf(buf, sizeof buf, "hydrostatics: V = %.6g m^3, centre of buoyancy z = %.5g m, C33 = %.6g N/m\n", hs.volume,
                hs.centre_of_buoyancy.z(), hs.C(2, 2));
  log << buf;
  std::cout << log.str();

  std::vector<double> headings;
  for (double d : headings_deg) headings.push_back(d * std::numbers::pi / 180.0);
  const bool bar = isatty(2) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0;
  // the two limits (one system each, no lid) at once when two or more jobs are allowed
  auto inf = std::async(jobs >= 2 ? std::launch::async : std::launch::deferred, [&] { return bem::limitAddedMass(mesh, true, o); });
  const Mat6 A0 = bem::limitAddedMass(mesh, false, o);
  const Mat6 Ainf = inf.get();
  const auto res = bem::solveFrequencies(mesh, omegas, headings, o, [&](int, const bem::BemFrequencyResult& r) {
    ++done;
    double hask = 0.0;
    for (size_t b = 0; b < r.X.size(); ++b)
      hask = std::max(hask, (r.X[b] - r.X_haskind[b]).cwiseAbs().maxCoeff() / std::max(1e-300, r.X[b].cwiseAbs().maxCoeff()));
    std::snprintf(buf, sizeof buf,
                  "omega %.4f rad/s: assembly %.2f s, solve %.2f s wall (CPU %.2f s, %.2f s; %d GMRES products, %d LU solves); asymmetry A %.2e B %.2e; "
                  "Haskind vs diffraction %.2e\n",
                  r.omega, r.seconds_assembly, r.seconds_solve, r.cpu_seconds_assembly, r.cpu_seconds_solve, r.gmres_products, r.lu_columns, maxAsymmetry(r.A),
                  maxAsymmetry(r.B), hask);
    log << buf;
    if (bar) {
      const int w = 30, f = static_cast<int>(w * done / static_cast<double>(omegas.size()));
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r[%s%s] %d/%zu frequencies, %.0f s, ETA %.0f s ", std::string(f, '#').c_str(),
                   std::string(w - f, ' ').c_str(), done, omegas.size(), el, el / done * (omegas.size() - done));
    } else {
      std::cout << buf << std::flush;
    }
  });
  if (bar) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::snprintf(buf, sizeof buf, "%zu frequencies, %zu headings in %.1f s wall (%d jobs)\n", omegas.size(), headings.size(), wall, jobs);
  log << buf;

  WamitRadiation rad;
  rad.A0 = A0;
  rad.A_inf = Ainf;
  rad.has_A0 = rad.has_A_inf = true;
  WamitExcitation exc;
  exc.heading = headings;
  // WAMIT files list frequencies by period; the readers return increasing omega
  std::vector<size_t> order(res.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return res[a].omega < res[b].omega; });
  for (size_t k : order) {
    rad.omega.push_back(res[k].omega);
    rad.A.push_back(res[k].A);
    rad.B.push_back(res[k].B);
    exc.omega.push_back(res[k].omega);
    for (size_t b = 0; b < headings.size(); ++b) exc.X.push_back(res[k].X[b]);
  }
  const WamitUnits units{o.rho, o.g, 1.0};
  writeWamit1((dir / (stem + ".1")).string(), rad, units);
  writeWamit3((dir / (stem + ".3")).string(), exc, units);
  writeWamitHst((dir / (stem + ".hst")).string(), hs.C, units);
  writeGdf((dir / (stem + ".gdf")).string(), mesh, gdf.title, o.g);
  AtomicFile lf(dir / "bem.log");
  lf.stream() << log.str();
  lf.commit();
  std::cout << "wrote " << (dir / (stem + ".1")).string() << ", .3, .hst, .gdf, bem.log; " << buf;
  (void)check;
  return kOk;
}

}  // namespace heavesim::app

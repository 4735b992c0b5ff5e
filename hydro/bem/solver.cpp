// Panel solver: assembly of the influence matrices per symmetry class, LU, forces (solver.hpp).
#include "hydro/bem/solver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <limits>
#include <cstdlib>
#include <memory>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "hydro/bem/green.hpp"
#include "hydro/bem/green_finite.hpp"
#include "hydro/bem/rankine.hpp"

namespace heavesim::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
using CMat = Eigen::Matrix<cdouble, Eigen::Dynamic, Eigen::Dynamic>;
using CVec = Eigen::Matrix<cdouble, Eigen::Dynamic, 1>;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpuNow() {  // CPU time of the calling thread (a frequency runs on one thread)
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// The images of the stored panels under the mesh's symmetries: image m maps (x, y, z) to
/// (sx x, sy y, z); the classes c are the parity choices (ex, ey); eps[c][m] the sign of image m
/// in class c.
struct Symmetry {
  std::vector<std::array<int, 2>> images;   // (sx, sy)
  std::vector<std::array<int, 2>> classes;  // (ex, ey)
  std::vector<std::vector<double>> eps;     // [class][image]
  explicit Symmetry(const PanelMesh& mesh) {
    std::vector<int> sxs{1}, sys{1};
    if (mesh.isx) sxs.push_back(-1);
    if (mesh.isy) sys.push_back(-1);
    for (int sy : sys)
      for (int sx : sxs) {
        images.push_back({sx, sy});
        classes.push_back({sx, sy});  // same index set: class (ex, ey)
      }
    eps.assign(classes.size(), std::vector<double>(images.size(), 1.0));
    for (size_t c = 0; c < classes.size(); ++c)
      for (size_t m = 0; m < images.size(); ++m)
        eps[c][m] = (images[m][0] < 0 ? classes[c][0] : 1) * (images[m][1] < 0 ? classes[c][1] : 1);
  }
  int n() const { return static_cast<int>(images.size()); }
};

Panel mirrored(const Panel& p, int sx, int sy) {
  Panel q = p;
  for (int k = 0; k < 4; ++k) q.v[k] = Vec3(sx * p.v[k].x(), sy * p.v[k].y(), p.v[k].z());
  if (sx * sy < 0) {  // a reflection reverses the orientation: restore the normal's side
    if (p.nvert == 4) {
      std::swap(q.v[1], q.v[3]);
    } else {
      std::swap(q.v[1], q.v[2]);
      q.v[3] = q.v[2];
    }
  }
  finishPanel(q);
  return q;
}

/// Generalised normal (n, (x - ref) x n) at a panel.
Vec6 modeNormal(const Panel& p, const Vec3& ref) {
  Vec6 n;
  n.head<3>() = p.normal;
  n.tail<3>() = (p.centroid - ref).cross(p.normal);
  return n;
}

/// Quadrature points of a panel: centroid, or 4 (quad: 2x2 Gauss on the bilinear map) / 3 (triangle).
int quadPoints(const Panel& p, Vec3* x, double* w) {
  if (p.nvert == 3) {
    const double a = 2.0 / 3.0, b = 1.0 / 6.0;
    x[0] = a * p.v[0] + b * p.v[1] + b * p.v[2];
    x[1] = b * p.v[0] + a * p.v[1] + b * p.v[2];
    x[2] = b * p.v[0] + b * p.v[1] + a * p.v[2];
    w[0] = w[1] = w[2] = p.area / 3.0;
    return 3;
  }
  const double g = 1.0 / std::sqrt(3.0);
  int k = 0;
  double wsum = 0.0;
  for (double u : {-g, g})
    for (double v : {-g, g}) {
      const double n0 = 0.25 * (1 - u) * (1 - v), n1 = 0.25 * (1 + u) * (1 - v), n2 = 0.25 * (1 + u) * (1 + v),
                   n3 = 0.25 * (1 - u) * (1 + v);
      x[k] = n0 * p.v[0] + n1 * p.v[1] + n2 * p.v[2] + n3 * p.v[3];
      const Vec3 xu = 0.25 * ((1 - v) * (p.v[1] - p.v[0]) + (1 + v) * (p.v[2] - p.v[3]));
      const Vec3 xv = 0.25 * ((1 - u) * (p.v[3] - p.v[0]) + (1 + u) * (p.v[2] - p.v[1]));
      w[k] = xu.cross(xv).norm();
      wsum += w[k];
      ++k;
    }
  for (int i = 0; i < 4; ++i) w[i] *= p.area / wsum;  // exact area of the flat panel
  return 4;
}

enum class Kind { Wave, Zero, Infinite };

/// int_P G(x, xi) dS, its gradient in x and (if asked for) the z-component of int_P grad_xi G dS, the
/// gradient in the source point (the potential formulation's dipoles: D = n_P . grad_xi). Every term
/// of G is a function of the horizontal offset x - xi, so the horizontal components of grad_xi are
/// exactly minus those of grad (not stored: dipole() forms them); the vertical ones differ: a
/// function of z - zeta has d/dzeta = -d/dz, one of z + zeta (the images in z = 0, the wave part, the
/// bed's images of xi') d/dzeta = +d/dz, and the finite-depth correction its own dC/dzeta.
struct Influence {
  cdouble s;
  Eigen::Matrix<cdouble, 3, 1> grad;
  cdouble gzeta = 0.0;  ///< int_P dG/dzeta dS
  /// int_P dG/dn_xi dS for the panel normal n (the dipole of Green's theorem)
  cdouble dipole(const Vec3& n) const { return -grad.x() * n.x() - grad.y() * n.y() + gzeta * n.z(); }
};

/// The sea bed in the limits (finite depth h): the images m != 0 of the layer -h < z < 0, added to out.
/// Zero frequency (dphi/dz = 0 on z = 0 and on z = -h): images of the source and of its mirror xi'
/// in z = 0 at every 2mh, all positive; the sum diverges like sum 1/|m| (the layer's log R potential),
/// so each image pair m carries -1/(h |m|):
///   G0 = 1/r + 1/r' + sum_{m != 0} [1/|x - xi - 2mh e_z| + 1/|x - xi' - 2mh e_z| - 1/(h |m|)].
/// Infinite frequency (phi = 0 on z = 0, dphi/dz = 0 on z = -h): alternating images,
///   Ginf = sum_m (-1)^m [1/|x - xi - 2mh e_z| - 1/|x - xi' - 2mh e_z|].
/// |m| <= kBedImages by the panel integrals (rankine: exact near, centroid far), the rest from the
/// centroid in closed form: Euler-Maclaurin (zero frequency: the integral of the tail, + g/2 - g'/12)
/// and Boole (infinite: (-1)^M (g/2 - g'/4)) summation, g(t) = 1/sqrt(R^2 + (2ht -+ d)^2).
constexpr int kBedImages = 8;
void addBedImages(const Panel& p, const Vec3& x, bool infinite, double h, Influence& out, bool xi) {
  for (int m = -kBedImages; m <= kBedImages; ++m) {
    if (m == 0) continue;
    const double sa = infinite ? (m % 2 == 0 ? 1.0 : -1.0) : 1.0, sb = infinite ? -sa : 1.0;
    const RankineIntegral a = rankine(p, Vec3(x.x(), x.y(), x.z() - 2.0 * m * h));
    const RankineIntegral b = rankine(p, Vec3(x.x(), x.y(), 2.0 * m * h - x.z()));
    out.s += sa * a.phi + sb * b.phi - (infinite ? 0.0 : p.area / (h * std::abs(m)));
    out.grad += (sa * a.grad + sb * Vec3(b.grad.x(), b.grad.y(), -b.grad.z())).cast<cdouble>();
    if (xi) out.gzeta -= sa * a.grad.z() + sb * b.grad.z();
  }
  // tails |m| >= M from the centroid: the vertical offsets d = z - zeta (images of xi) and z + zeta
  // (of xi'), the images at 2mh - d for m >= M and at -(2mh + d) for m <= -M
  const int M = kBedImages + 1;
  const double dx = x.x() - p.centroid.x(), dy = x.y() - p.centroid.y(), R = std::hypot(dx, dy);
  double s = 0.0, sR = 0.0, sz = 0.0;  // the tail and its derivatives in R and z (per unit area)
  double szeta = 0.0;                   // and in zeta: family 0 (z - zeta) -d/dz, family 1 (z + zeta) +d/dz
  for (int fam = 0; fam < 2; ++fam) {
    const double d = fam == 0 ? x.z() - p.centroid.z() : x.z() + p.centroid.z();
    const double sgn = infinite ? (fam == 0 ? 1.0 : -1.0) * (M % 2 == 0 ? 1.0 : -1.0) : 1.0;
    for (int side = 0; side < 2; ++side) {  // m >= M: u = 2Mh - d; m <= -M: u = 2Mh + d (du/dz = -+1)
      const double du = side == 0 ? -1.0 : 1.0, u = 2.0 * M * h + du * d;
      const double q = std::sqrt(u * u + R * R), g = 1.0 / q, gp = -2.0 * h * u / (q * q * q);  // g, dg/dt at t = M
      const double g_u = -u / (q * q * q), g_R = -R / (q * q * q);
      const double fz = fam == 0 ? -1.0 : 1.0;
      if (infinite) {
        s += sgn * (0.5 * g - 0.25 * gp);
        sR += sgn * 0.5 * g_R;
        sz += sgn * 0.5 * g_u * du;
        szeta += fz * sgn * 0.5 * g_u * du;
      } else {
        // int_M^inf [g(t) - 1/(2ht)] dt = (ln(4hM) - ln(u + q)) / (2h), then + g_M/2 - g'_M/12 of the
        // summand g(t) - 1/(2ht) (its 1/(2ht) part: 1/(4hM) and +1/(24 h M^2))
        s += (std::log(4.0 * h * M) - std::log(u + q)) / (2.0 * h) + 0.5 * (g - 1.0 / (2.0 * h * M)) -
             (gp + 1.0 / (2.0 * h * M * M)) / 12.0;
        const double l_u = -1.0 / (2.0 * h * q), l_R = -R / (2.0 * h * q * (u + q));  // d/du, d/dR of the log term
        sR += l_R + 0.5 * g_R;
        sz += (l_u + 0.5 * g_u) * du;
        szeta += fz * (l_u + 0.5 * g_u) * du;
      }
    }
  }
  out.s += p.area * s;
  if (R > 0.0) {
    out.grad.x() += p.area * sR * dx / R;
    out.grad.y() += p.area * sR * dy / R;
  }
  out.grad.z() += p.area * sz;
  if (xi) out.gzeta += p.area * szeta;
}

Influence influence(const Panel& p, const Vec3& x, Kind kind, double K, const FiniteDepthGreen* fd,
                    double depth = std::numeric_limits<double>::infinity(), bool xi = false) {
  Influence out;
  const RankineIntegral r1 = rankine(p, x);
  const Vec3 xr(x.x(), x.y(), -x.z());
  const RankineIntegral r2 = rankine(p, xr);
  const double si = kind == Kind::Infinite ? -1.0 : 1.0;
  const Vec3 g2(r2.grad.x(), r2.grad.y(), -r2.grad.z());
  out.s = r1.phi + si * r2.phi;
  out.grad = (r1.grad + si * g2).cast<cdouble>();
  if (xi) out.gzeta = -(r1.grad.z() + si * r2.grad.z());
  if (kind != Kind::Wave) {
    if (std::isfinite(depth)) addBedImages(p, x, kind == Kind::Infinite, depth, out, xi);
    return out;
  }
  Vec3 qx[4];
  double qw[4];
  int nq = 1;
  const bool near = (xr - p.centroid).squaredNorm() < 16.0 * p.radius * p.radius || K * p.radius > 0.5;
  if (near) {
    nq = quadPoints(p, qx, qw);
  } else {
    qx[0] = p.centroid;
    qw[0] = p.area;
  }
  const double K2 = K * K;
  for (int q = 0; q < nq; ++q) {
    const double dx = x.x() - qx[q].x(), dy = x.y() - qx[q].y();
    const double R = std::sqrt(dx * dx + dy * dy);
    const double Y = std::min(K * (x.z() + qx[q].z()), 0.0);
    const WaveGreen w = waveGreen(K * R, Y);
    out.s += K * qw[q] * w.g;
    if (R > 0.0) {
      const cdouble gr = K2 * qw[q] * w.g_x / R;
      out.grad.x() += gr * dx;
      out.grad.y() += gr * dy;
    }
    out.grad.z() += K2 * qw[q] * w.g;  // dGw/dY = Gw + 2/rho: the 2/rho part below, exactly
    if (xi) out.gzeta += K2 * qw[q] * w.g;  // a function of z + zeta
    if (fd) {  // finite depth: G = G_inf + C, C regular
      const FiniteDepthCorrection c = fd->eval(R, x.z(), qx[q].z());
      out.s += qw[q] * c.c;
      if (R > 0.0) {
        const cdouble gr = qw[q] * c.c_R / R;
        out.grad.x() += gr * dx;
        out.grad.y() += gr * dy;
      }
      out.grad.z() += qw[q] * c.c_z;
      if (xi) out.gzeta += qw[q] * c.c_zeta;  // C is symmetric in (z, zeta): dC/dzeta (R, z, zeta) = dC/dz (R, zeta, z)
    }
  }
  out.grad.z() += 2.0 * K * r2.phi;  // K^2 (2 / (K r')) integrated exactly
  if (xi) out.gzeta += 2.0 * K * r2.phi;
  return out;
}

/// The potential formulation's lid rows are stored times this factor (System::assemble).
constexpr double kLidRowScale = -0.5;

/// Matrices reused from one problem to the next on one thread (solveFrequencies): a dense system of
/// VolturnUS-S is 122 MB per class, and a fresh allocation per frequency costs its page faults again.
struct Workspace {
  std::vector<CMat> S, M;  // per class
};

/// Parity of mode k under x -> -x (px) and y -> -y (py).
constexpr int kPx[6] = {-1, 1, 1, 1, -1, -1};
constexpr int kPy[6] = {1, -1, 1, -1, 1, -1};

/// The assembled and factorised system of one problem (frequency or limit).
struct System {
  const PanelMesh& mesh;
  Symmetry sym;
  std::vector<std::vector<Panel>> img;  // [image][panel]
  std::vector<int> rows;                // panels used (body, plus lid if used)
  int nb = 0;                           // body panels among rows (first)
  std::vector<CMat>& S;                 // per class: int G dS (sources only: the potential formulation
                                        // needs S only times the normal velocities, radT below)
  std::vector<CMat>& M;                 // per class: the system matrix
  std::vector<std::vector<int>> modes;  // per class: the radiation modes of the class
  std::vector<CMat> radT;               // potential: per class -(S V_n)^T, (modes x rows), in assemble
  std::vector<Eigen::PartialPivLU<CMat>> lu;  // per class, factorised on first solve
  std::vector<bool> factored;
  int rhs_per_class = 6;  // right-hand sides expected per class: LU pays off beyond ~n / 120
  BemOptions::LinearSolver linear_solver = BemOptions::LinearSolver::Auto;
  int gmres_restart = BemOptions{}.gmres_restart, gmres_cycles = BemOptions{}.gmres_cycles;
  bool potential = false;  // Green's theorem (M = 2 pi I - D, unknown phi) instead of sources
  double depth = std::numeric_limits<double>::infinity();  // the limits' sea bed (the wave kind: in fd)
  Vec3 ref = Vec3::Zero();  // reference point of the rotational modes
  double t_assembly = 0.0, t_solve = 0.0, c_assembly = 0.0, c_solve = 0.0;  // wall, thread CPU
  int gmres_products = 0;  // matrix-vector products of GMRES (all right-hand sides)
  int lu_columns = 0;        // right-hand sides solved by the dense LU (GMRES not used or not converged)

  System(const PanelMesh& m, bool lid, const Vec3& ref_point, Workspace& ws) : mesh(m), sym(m), S(ws.S), M(ws.M), ref(ref_point) {
    for (int i = 0; i < m.size(); ++i)
      if (!m.panels[i].lid) rows.push_back(i);
    nb = static_cast<int>(rows.size());
    if (lid)
      for (int i = 0; i < m.size(); ++i)
        if (m.panels[i].lid) rows.push_back(i);
    img.resize(sym.n());
    for (int k = 0; k < sym.n(); ++k)
      for (int i : rows) img[k].push_back(mirrored(m.panels[i], sym.images[k][0], sym.images[k][1]));
    modes.resize(sym.classes.size());
    for (size_t c = 0; c < sym.classes.size(); ++c)
      for (int k = 0; k < 6; ++k)
        if ((!m.isx || kPx[k] == sym.classes[c][0]) && (!m.isy || kPy[k] == sym.classes[c][1])) modes[c].push_back(k);
  }

  void assemble(Kind kind, double K, const FiniteDepthGreen* fd = nullptr) {
    const double t0 = now(), c0 = cpuNow();
    const int n = static_cast<int>(rows.size()), nc = static_cast<int>(sym.classes.size());
    S.resize(nc);
    M.resize(nc);
    for (int c = 0; c < nc; ++c) {  // resize keeps the storage of an equal size (no copy, no new pages)
      M[c].resize(n, n);
      if (!potential) S[c].resize(n, n);
    }
    lu.assign(nc, Eigen::PartialPivLU<CMat>());
    factored.assign(nc, false);
    // potential formulation: the radiation right-hand sides -sum_j S_ij V_n,j summed here, column by
    // column, instead of storing S (vnT: the body panels' mode normals of each class, modes x nb)
    std::vector<Eigen::MatrixXd> vnT(nc);
    radT.assign(nc, CMat());
    if (potential)
      for (int c = 0; c < nc; ++c) {
        const int nm = static_cast<int>(modes[c].size());
        vnT[c].resize(nm, nb);
        for (int j = 0; j < nb; ++j) {
          const Vec6 nn = modeNormal(img[0][j], ref);
          for (int q = 0; q < nm; ++q) vnT[c](q, j) = nn(modes[c][q]);
        }
        radT[c] = CMat::Zero(nm, n);
      }
    for (int j = 0; j < n; ++j)  // column-major fill
      for (int i = 0; i < n; ++i) {
        const Panel& pi = img[0][i];
        cdouble s[4], d[4];
        for (int m = 0; m < sym.n(); ++m) {
          const Panel& pj = img[m][j];
          const Influence f = influence(pj, pi.centroid, kind, K, fd, depth, potential);
          s[m] = f.s;
          d[m] = potential ? f.dipole(pj.normal)
                           : f.grad.x() * pi.normal.x() + f.grad.y() * pi.normal.y() + f.grad.z() * pi.normal.z();
        }
        for (int c = 0; c < nc; ++c) {
          cdouble sc = 0.0, dc = 0.0;
          for (int m = 0; m < sym.n(); ++m) {
            sc += sym.eps[c][m] * s[m];
            dc += sym.eps[c][m] * d[m];
          }
          if (potential) {  // body rows: 2 pi phi_i - sum_j D_ij phi_j (D_ii: the flat panel's own solid
            // angle is 0); lid rows (extended equation, Lee, Newman & Zhu 1996): -4 pi phi'_i - sum_j D_ij phi_j,
            // phi' the dipole density on the lid (normal +z), whose D_ij = K S_ij (G_zeta = K G on zeta = 0)
            // The lid rows are stored times -1/2 (kLidRowScale; their right-hand sides too), so that every
            // row has 2 pi on the diagonal: GMRES then sees one cluster of eigenvalues instead of two.
            const double rs = i < nb ? 1.0 : kLidRowScale;
            M[c](i, j) = rs * ((i == j ? (i < nb ? 2.0 * kPi : -4.0 * kPi) : 0.0) - dc);
            if (j < nb) {
              const int nm = static_cast<int>(vnT[c].rows());
              cdouble* r = radT[c].data() + static_cast<size_t>(i) * nm;
              const double* v = vnT[c].data() + static_cast<size_t>(j) * nm;
              const cdouble ssc = rs * sc;
              for (int q = 0; q < nm; ++q) r[q] -= ssc * v[q];
            }
            continue;
          }
          S[c](i, j) = sc;
          // body rows: the fluid-side limit (-2 pi sigma); lid rows: dphi/dz = 0 approached from
          // inside the body, where the source sheet and its image on z = 0 give +4 pi sigma
          M[c](i, j) = dc + (i == j ? (i < nb ? -2.0 * kPi : 4.0 * kPi) : 0.0);
        }
      }
    t_assembly += now() - t0;
    c_assembly += cpuNow() - c0;
  }

  /// Solves for every right-hand side of class c (columns of rhs); returns phi on the body rows
  /// (potential formulation: the solution itself; sources: S sigma).
  /// Restarted GMRES on the dense matrix (second-kind equations: a few tens of iterations) when
  /// the right-hand sides are few, as radiation plus a few headings, all right-hand sides at once
  /// (one pass over the matrix per iteration serves all: the product is memory-bound); dense LU
  /// (factorised once) when many, or for the right-hand sides where GMRES does not converge.
  CMat solve(int c, const CMat& rhs) {
    const double t0 = now(), c0 = cpuNow();
    const int n = static_cast<int>(rhs.rows());
    CMat sigma = CMat::Zero(n, rhs.cols());
    const bool iterative =
        !factored[c] && (linear_solver == BemOptions::LinearSolver::GMRES ||
                         (linear_solver == BemOptions::LinearSolver::Auto && 40.0 * 8.0 * rhs_per_class < 8.0 / 3.0 * n));
    std::vector<bool> done(rhs.cols(), false);
    if (iterative) done = gmres(M[c], rhs, sigma, gmres_products, 1e-10, gmres_restart, gmres_cycles);
    for (int q = 0; q < rhs.cols(); ++q)
      if (!done[q]) {
        if (!factored[c]) {
          lu[c].compute(M[c]);
          factored[c] = true;
        }
        sigma.col(q) = lu[c].solve(rhs.col(q));
        ++lu_columns;
      }
    // a singular or non-finite influence matrix: no silent NaN in A, B, X
    if (!sigma.allFinite())
      throw std::runtime_error("bem: the panel equations have no finite solution (symmetry class " + std::to_string(c) +
                               "; a singular or non-finite influence matrix: check the mesh)");
    CMat phi = potential ? CMat(sigma.topRows(nb)) : CMat(S[c].topRows(nb) * sigma);
    t_solve += now() - t0;
    c_solve += cpuNow() - c0;
    return phi;
  }

  /// W = A V for a few columns V: one sequential pass over A (column by column, W's columns in cache) per
  /// group of up to 8 columns of V, where a product per column reads A once per column. Eigen's general
  /// product packs A anew per call; row blocks of 256 (4 KB pieces of each column, a page apart) ran 1.7x
  /// slower than this streaming order (VolturnUS-S: 1.1 -> 0.63 s of solve per frequency).
  static void multiply(const CMat& A, const CMat& V, CMat& W) {
    const int n = static_cast<int>(A.rows()), p = static_cast<int>(V.cols());
    if (p == 1) {
      W.col(0).noalias() = A * V.col(0);
      return;
    }
    W.setZero(n, p);
    constexpr int kGroup = 8;  // 8 columns of W: 354 KB for n = 2766, in L2
    for (int t0 = 0; t0 < p; t0 += kGroup) {
      const int t1 = std::min(p, t0 + kGroup);
      for (int j = 0; j < static_cast<int>(A.cols()); ++j) {
        const auto a = A.col(j);
        for (int t = t0; t < t1; ++t) W.col(t).noalias() += V(j, t) * a;
      }
    }
  }

  /// GMRES(m) with Givens rotations, zero initial guess, for every column of B at once (independent
  /// Krylov spaces; the products with A batched over the columns still iterating); done[q] if
  /// |r_q| <= tol |b_q|. `products` counts the matrix-vector products.
  static std::vector<bool> gmres(const CMat& A, const CMat& B, CMat& X, int& products, double tol, int m, int restarts) {
    const int n = static_cast<int>(B.rows()), p = static_cast<int>(B.cols());
    X.setZero(n, p);
    std::vector<bool> done(p, false);
    std::vector<double> bn(p);
    std::vector<int> active;  // columns not known to have converged
    for (int q = 0; q < p; ++q) {
      bn[q] = B.col(q).norm();
      if (bn[q] == 0.0) done[q] = true;
      else active.push_back(q);
    }
    std::vector<CMat> V(p), H(p);
    std::vector<CVec> g(p), cs(p), sn(p);
    std::vector<int> kq(p, 0);
    // the explicit residuals B - A X of the given columns (X = 0 on the first cycle: B itself)
    auto residuals = [&](const std::vector<int>& cols, bool zero) {
      CMat R(n, cols.size());
      if (zero) {
        for (size_t t = 0; t < cols.size(); ++t) R.col(t) = B.col(cols[t]);
        return R;
      }
      CMat Xa(n, cols.size());
      for (size_t t = 0; t < cols.size(); ++t) Xa.col(t) = X.col(cols[t]);
      multiply(A, Xa, R);
      products += static_cast<int>(cols.size());
      for (size_t t = 0; t < cols.size(); ++t) R.col(t) = B.col(cols[t]) - R.col(t);
      return R;
    };
    for (int r = 0; r < restarts && !active.empty(); ++r) {
      const CMat R = residuals(active, r == 0);
      std::vector<int> cyc;  // columns in this cycle's Arnoldi process
      for (size_t t = 0; t < active.size(); ++t) {
        const int q = active[t];
        const double beta = R.col(t).norm();
        if (beta <= tol * bn[q]) {
          done[q] = true;
          continue;
        }
        V[q].resize(n, m + 1);
        H[q] = CMat::Zero(m + 1, m);
        g[q] = CVec::Zero(m + 1);
        cs[q].resize(m);
        sn[q].resize(m);
        V[q].col(0) = R.col(t) / beta;
        g[q](0) = beta;
        kq[q] = 0;
        cyc.push_back(q);
      }
      active = cyc;  // the columns this cycle runs (cyc shrinks as they converge); updated after it
      for (int k = 0; k < m && !cyc.empty(); ++k) {
        CMat Vb(n, cyc.size()), W(n, cyc.size());
        for (size_t t = 0; t < cyc.size(); ++t) Vb.col(t) = V[cyc[t]].col(k);
        multiply(A, Vb, W);
        products += static_cast<int>(cyc.size());
        std::vector<int> next;
        for (size_t t = 0; t < cyc.size(); ++t) {
          const int q = cyc[t];
          CMat& Hq = H[q];
          CVec w = W.col(t);
          for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
            Hq(i, k) = V[q].col(i).dot(w);
            w -= Hq(i, k) * V[q].col(i);
          }
          Hq(k + 1, k) = w.norm();
          if (std::abs(Hq(k + 1, k)) > 0.0) V[q].col(k + 1) = w / Hq(k + 1, k);
          for (int i = 0; i < k; ++i) {  // apply the previous rotations
            const cdouble tt = std::conj(cs[q](i)) * Hq(i, k) + std::conj(sn[q](i)) * Hq(i + 1, k);
            Hq(i + 1, k) = -sn[q](i) * Hq(i, k) + cs[q](i) * Hq(i + 1, k);
            Hq(i, k) = tt;
          }
          const double den = std::sqrt(std::norm(Hq(k, k)) + std::norm(Hq(k + 1, k)));
          cs[q](k) = Hq(k, k) / den;
          sn[q](k) = Hq(k + 1, k) / den;
          Hq(k, k) = den;
          Hq(k + 1, k) = 0.0;
          g[q](k + 1) = -sn[q](k) * g[q](k);
          g[q](k) = std::conj(cs[q](k)) * g[q](k);
          kq[q] = k + 1;
          if (!(std::abs(g[q](k + 1)) <= tol * bn[q])) next.push_back(q);
        }
        cyc = next;
      }
      for (int q : active) {
        const int k = kq[q];
        const CVec y = H[q].topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g[q].head(k));
        X.col(q) += V[q].leftCols(k) * y;
      }
    }
    if (!active.empty()) {  // after the last cycle: the explicit residuals
      const CMat R = residuals(active, false);
      for (size_t t = 0; t < active.size(); ++t) done[active[t]] = R.col(t).norm() <= tol * bn[active[t]];
    }
    return done;
  }
};

void checkRef(const PanelMesh& mesh, const BemOptions& o) {
  if ((mesh.isx && std::abs(o.ref.x()) > 1e-12) || (mesh.isy && std::abs(o.ref.y()) > 1e-12))
    throw std::invalid_argument("bem: the reference point must lie on the mesh's symmetry planes");
  if (!(o.depth > 0.0)) throw std::invalid_argument("bem: the water depth must be > 0 m (or infinite)");
  if (std::isfinite(o.depth))
    for (const Panel& p : mesh.panels)
      for (int k = 0; k < p.nvert; ++k)
        if (!(p.v[k].z() > -o.depth))
          throw std::invalid_argument("bem: the mesh reaches the sea bed (z <= -depth)");
}

/// Radiation: phi_k on every image of every body panel, [image][k](panel). With `extra` (per class,
/// further right-hand sides: the diffraction problems), those are solved in the same call (one GMRES
/// pass over the matrix serves all), their solutions on the body rows in (*extra_phi)[class].
std::vector<std::array<CVec, 6>> radiation(System& sys, const std::vector<CMat>* extra = nullptr,
                                           std::vector<CMat>* extra_phi = nullptr) {
  const int nc = static_cast<int>(sys.sym.classes.size()), n = static_cast<int>(sys.rows.size());
  std::vector<std::array<CVec, 6>> phi(sys.sym.n());
  if (extra_phi) extra_phi->assign(nc, CMat());
  for (int c = 0; c < nc; ++c) {
    const std::vector<int>& modes = sys.modes[c];
    const int nm = static_cast<int>(modes.size()), ne = extra ? static_cast<int>((*extra)[c].cols()) : 0;
    if (nm + ne == 0) continue;
    CMat rhs = CMat::Zero(n, nm + ne);
    if (sys.potential) {
      rhs.leftCols(nm) = sys.radT[c].transpose();  // -sum_j S_ij (dphi/dn)_j, summed in assemble
    } else {
      for (int i = 0; i < sys.nb; ++i) {
        const Vec6 nn = modeNormal(sys.img[0][i], sys.ref);
        for (int q = 0; q < nm; ++q) rhs(i, q) = nn(modes[q]);
      }
    }
    if (ne > 0) rhs.rightCols(ne) = (*extra)[c];
    const CMat p = sys.solve(c, rhs);
    for (int m = 0; m < sys.sym.n(); ++m)
      for (int q = 0; q < nm; ++q) phi[m][modes[q]] = sys.sym.eps[c][m] * p.col(q);
    if (extra_phi) (*extra_phi)[c] = p.rightCols(ne);
  }
  return phi;
}

/// F_k(mode j) = int phi_j n_k dS over the whole body: [k][j].
Eigen::Matrix<cdouble, 6, 6> radiationIntegrals(const System& sys, const std::vector<std::array<CVec, 6>>& phi,
                                                const Vec3& ref) {
  Eigen::Matrix<cdouble, 6, 6> F = Eigen::Matrix<cdouble, 6, 6>::Zero();
  for (int m = 0; m < sys.sym.n(); ++m)
    for (int i = 0; i < sys.nb; ++i) {
      const Panel& p = sys.img[m][i];
      const Vec6 nn = modeNormal(p, ref) * p.area;
      for (int j = 0; j < 6; ++j)
        if (phi[m][j].size() > 0)
          for (int k = 0; k < 6; ++k) F(k, j) += phi[m][j](i) * nn(k);
    }
  return F;
}

/// The incident wave's potential at x (exp(-i w t), unit amplitude, heading (cos beta, sin beta) = (cb, sb),
/// wavenumber k, depth opts.depth): -i g / w cosh k(z + h) / cosh kh e^{i k (x cb + y sb)} (deep water
/// e^{kz}), and, if dn is given, its derivative along the normal n.
cdouble incidentWave(const Vec3& x, double omega, double k, const BemOptions& opts, double cb, double sb,
                     cdouble* dn = nullptr, const Vec3* n = nullptr) {
  const cdouble I(0.0, 1.0);
  // cosh k(z + h) / cosh kh and its z-derivative / k, overflow-free (deep water: e^{kz})
  double ch = std::exp(k * x.z()), sh = ch;
  if (std::isfinite(opts.depth)) {
    const double eb = std::exp(-k * (x.z() + 2.0 * opts.depth)), e2 = 1.0 + std::exp(-2.0 * k * opts.depth);
    ch = (ch + eb) / e2;
    sh = (sh - eb) / e2;
  }
  const cdouble e = std::exp(I * k * (x.x() * cb + x.y() * sb));
  const cdouble ph = -I * opts.g / omega * ch * e;
  if (dn) *dn = ph * (I * k * cb * n->x() + I * k * sb * n->y()) + (-I * opts.g / omega * sh * e) * k * n->z();
  return ph;
}

/// solveFrequency with the matrices of ws (reused between frequencies on one thread).
BemFrequencyResult solveFrequencyIn(Workspace& ws, const PanelMesh& mesh, double omega, const std::vector<double>& headings,
                                    const BemOptions& opts) {
  checkRef(mesh, opts);
  if (!(omega > 0.0)) throw std::invalid_argument("bem: omega must be > 0");
  const double K = omega * omega / opts.g;
  System sys(mesh, opts.use_lid, opts.ref, ws);
  sys.potential = opts.formulation == BemOptions::Formulation::Potential;
  sys.rhs_per_class = 3 + static_cast<int>(headings.size());
  sys.linear_solver = opts.linear_solver;
  sys.gmres_restart = opts.gmres_restart;
  sys.gmres_cycles = opts.gmres_cycles;
  const bool finite = std::isfinite(opts.depth);
  const double k = finite ? waveNumber(K, opts.depth) : K;  // wavenumber of the incident wave, 1/m
  std::unique_ptr<FiniteDepthGreen> fd;
  if (finite) {  // the correction's tables over the body's (R, z) range, all images
    const double t0 = now(), c0 = cpuNow();
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const auto& im : sys.img)
      for (const Panel& p : im)
        for (int v = 0; v < p.nvert; ++v) {
          lo = lo.cwiseMin(p.v[v]);
          hi = hi.cwiseMax(p.v[v]);
        }
    fd = std::make_unique<FiniteDepthGreen>(K, opts.depth, 1.001 * std::hypot(hi.x() - lo.x(), hi.y() - lo.y()), lo.z());
    sys.t_assembly += now() - t0;
    sys.c_assembly += cpuNow() - c0;
  }
  sys.assemble(Kind::Wave, K, fd.get());
  BemFrequencyResult res;
  res.omega = omega;

  // the diffraction problems' right-hand sides, per heading and class, solved with the radiation
  const int nc = static_cast<int>(sys.sym.classes.size()), n = static_cast<int>(sys.rows.size()), ni = sys.sym.n();
  const int nh = static_cast<int>(headings.size());
  const cdouble I(0.0, 1.0);
  // incident potential and its normal derivative on every image of every body panel, [heading][image]
  std::vector<std::vector<CVec>> pI(nh, std::vector<CVec>(ni, CVec(sys.nb))), dI = pI;
  std::vector<CMat> diffRhs(nc, CMat::Zero(n, nh));
  for (int h = 0; h < nh; ++h) {
    const double cb = std::cos(headings[h]), sb = std::sin(headings[h]);
    for (int m = 0; m < ni; ++m)
      for (int i = 0; i < sys.nb; ++i) {
        const Panel& p = sys.img[m][i];
        pI[h][m](i) = incidentWave(p.centroid, omega, k, opts, cb, sb, &dI[h][m](i), &p.normal);
      }
    // potential formulation with lid: the incident potential at the lid centroids too (z = 0: the depth
    // factor is 1)
    std::vector<CVec> pL(ni, CVec(n - sys.nb));
    if (sys.potential)
      for (int m = 0; m < ni; ++m)
        for (int i = sys.nb; i < n; ++i) pL[m](i - sys.nb) = incidentWave(sys.img[m][i].centroid, omega, k, opts, cb, sb);
    for (int c = 0; c < nc; ++c) {
      for (int i = 0; i < sys.nb; ++i) {
        cdouble v = 0.0;  // sources: the normal velocity -dphi_I/dn; potential: 4 pi phi_I (total potential)
        for (int m = 0; m < ni; ++m) v += sys.sym.eps[c][m] * (sys.potential ? 4.0 * kPi * pI[h][m](i) : -dI[h][m](i));
        diffRhs[c](i, h) = v / static_cast<double>(ni);
      }
      if (sys.potential)  // lid rows: the interior representation -4 pi phi_I, negated as the rows (assemble)
        for (int i = sys.nb; i < n; ++i) {
          cdouble v = 0.0;
          for (int m = 0; m < ni; ++m) v += sys.sym.eps[c][m] * 4.0 * kPi * pL[m](i - sys.nb);
          diffRhs[c](i, h) = kLidRowScale * v / static_cast<double>(ni);
        }
    }
  }
  std::vector<CMat> diffPhi;
  const auto phi = radiation(sys, &diffRhs, &diffPhi);
  const auto F = radiationIntegrals(sys, phi, opts.ref);
  // F = -i w rho int phi_j n_k = i w A - B (exp(-i w t)): A = -rho Re, B = -w rho Im
  res.A = -opts.rho * F.real();
  res.B = -omega * opts.rho * F.imag();

  // excitation from diffraction and by Haskind, per heading
  for (int h = 0; h < nh; ++h) {
    std::vector<CVec> phiD(ni, CVec::Zero(sys.nb));  // the diffraction potential (potential formulation: total, below)
    for (int c = 0; c < nc; ++c)
      for (int m = 0; m < ni; ++m) phiD[m] += sys.sym.eps[c][m] * diffPhi[c].col(h);
    if (sys.potential)
      for (int m = 0; m < ni; ++m) phiD[m] -= pI[h][m];
    CVec6 X = CVec6::Zero(), XH = CVec6::Zero();
    for (int m = 0; m < ni; ++m)
      for (int i = 0; i < sys.nb; ++i) {
        const Panel& p = sys.img[m][i];
        const Vec6 nn = modeNormal(p, opts.ref);
        for (int q = 0; q < 6; ++q) {
          X(q) += (pI[h][m](i) + phiD[m](i)) * nn(q) * p.area;
          XH(q) += (pI[h][m](i) * nn(q) - phi[m][q](i) * dI[h][m](i)) * p.area;
        }
      }
    // exp(-i w t): F = -i w rho int phi n; WAMIT's exp(+i w t) amplitude is the conjugate
    res.X.push_back((-I * omega * opts.rho * X).conjugate());
    res.X_haskind.push_back((-I * omega * opts.rho * XH).conjugate());
  }
  res.seconds_assembly = sys.t_assembly;
  res.seconds_solve = sys.t_solve;
  res.cpu_seconds_assembly = sys.c_assembly;
  res.cpu_seconds_solve = sys.c_solve;
  res.gmres_products = sys.gmres_products;
  res.lu_columns = sys.lu_columns;
  return res;
}

}  // namespace

BemFrequencyResult solveFrequency(const PanelMesh& mesh, double omega, const std::vector<double>& headings,
                                  const BemOptions& opts) {
  Workspace ws;
  return solveFrequencyIn(ws, mesh, omega, headings, opts);
}

Mat6 limitAddedMass(const PanelMesh& mesh, bool infinite, const BemOptions& opts) {
  checkRef(mesh, opts);
  Workspace ws;
  System sys(mesh, false, opts.ref, ws);
  sys.potential = opts.formulation == BemOptions::Formulation::Potential;
  sys.depth = opts.depth;
  sys.assemble(infinite ? Kind::Infinite : Kind::Zero, 0.0);
  const auto phi = radiation(sys);
  // with exp(-i w t) and a real potential: F = i w A  => A = -rho int phi n
  return -opts.rho * radiationIntegrals(sys, phi, opts.ref).real();
}

std::vector<BemFrequencyResult> solveFrequencies(const PanelMesh& mesh, const std::vector<double>& omegas,
                                                 const std::vector<double>& headings, const BemOptions& opts,
                                                 const BemProgress& progress) {
  std::vector<BemFrequencyResult> out(omegas.size());
  // the highest frequencies first: they cost the most (4-point wave quadrature on more pairs, more GMRES
  // iterations), so the last frequency a thread picks up is a cheap one (less idle time at the end)
  std::vector<size_t> order(omegas.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return omegas[a] > omegas[b]; });
  std::atomic<size_t> next{0};
  std::mutex mu;
  std::exception_ptr error;
  auto work = [&] {
    Workspace ws;  // this thread's matrices, reused from one frequency to the next
    for (;;) {
      const size_t q = next++;
      if (q >= omegas.size()) return;
      const size_t k = order[q];
      try {
        BemFrequencyResult r = solveFrequencyIn(ws, mesh, omegas[k], headings, opts);
        std::lock_guard<std::mutex> lock(mu);
        out[k] = std::move(r);
        if (progress) progress(static_cast<int>(k), out[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = omegas.size();
      }
    }
  };
  const int nt = std::max(1, std::min<int>(opts.jobs, static_cast<int>(omegas.size())));
  std::vector<std::thread> th;
  for (int t = 1; t < nt; ++t) th.emplace_back(work);
  work();
  for (auto& t : th) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace heavesim::bem

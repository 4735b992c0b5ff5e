#include "hydro/semi_hull.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hydro/errors.hpp"
#include "hydro/lid.hpp"

namespace heavesim {

namespace {

constexpr double kPi = std::numbers::pi;

using Vec2 = Eigen::Vector2d;

std::string col(int i) { return "columns[" + std::to_string(i) + "]"; }
std::string pon(int i) { return "pontoons[" + std::to_string(i) + "]"; }

[[noreturn]] void bad(const std::string& field, const std::string& msg) { throw HydroInputError("hull", 0, field, msg); }

// signed distance from the column's outline (negative inside), p relative to the axis
double sdf(const SemiColumn& c, const Vec2& p) {
  if (c.shape == SemiColumn::Shape::circle) return p.norm() - c.radius;
  const double h = 0.5 * c.width - c.corner_radius;
  const Vec2 q(std::abs(p.x()) - h, std::abs(p.y()) - h);
  return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0) - c.corner_radius;
}
double inradius(const SemiColumn& c) { return c.shape == SemiColumn::Shape::circle ? c.radius : 0.5 * c.width; }
double circumradius(const SemiColumn& c) {
  if (c.shape == SemiColumn::Shape::circle) return c.radius;
  const double h = 0.5 * c.width - c.corner_radius;
  return std::sqrt(2.0) * h + c.corner_radius;
}
double outlineArea(const SemiColumn& c) {
  if (c.shape == SemiColumn::Shape::circle) return kPi * c.radius * c.radius;
  return c.width * c.width - (4.0 - kPi) * c.corner_radius * c.corner_radius;
}

// The outline point from p0 (inside) along direction d (bisection on the signed distance).
Vec2 toOutline(const SemiColumn& c, const Vec2& p0, const Vec2& d) {
  double lo = 0.0, hi = 2.0 * circumradius(c) + p0.norm();
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sdf(c, p0 + mid * d) < 0.0 ? lo : hi) = mid;
  }
  return p0 + 0.5 * (lo + hi) * d;
}

// Outline points at polar angles a0 + (a1 - a0) k / n, k = 0 .. n, and their cumulative length.
constexpr int kFine = 512;
std::vector<double> cumulativeLength(const SemiColumn& c, double a0, double a1) {
  std::vector<double> len{0.0};
  Vec2 prev = toOutline(c, Vec2::Zero(), Vec2(std::cos(a0), std::sin(a0)));
  for (int k = 1; k <= kFine; ++k) {
    const double a = a0 + (a1 - a0) * k / kFine;
    const Vec2 p = toOutline(c, Vec2::Zero(), Vec2(std::cos(a), std::sin(a)));
    len.push_back(len.back() + (p - prev).norm());
    prev = p;
  }
  return len;
}

// The polar angle at arc-length fraction f of [a0, a1] (linear in the fine polyline).
double angleAtFraction(const std::vector<double>& len, double a0, double a1, double f) {
  const double target = f * len.back();
  const auto it = std::lower_bound(len.begin(), len.end(), target);
  const int k = std::max(1, static_cast<int>(it - len.begin()));
  const double s = (target - len[k - 1]) / std::max(len[k] - len[k - 1], 1e-300);
  return a0 + (a1 - a0) * (k - 1 + std::clamp(s, 0.0, 1.0)) / kFine;
}

int pieces(double length, double h) { return std::max(1, static_cast<int>(std::ceil(length / h - 1e-9))); }

// Where a pontoon meets a column: the outline points at the pontoon's lateral offsets t_j
// (relative to the column axis), anticlockwise around the column.
struct Window {
  int pontoon = 0;
  std::vector<Vec2> nodes;
  double a_start = 0.0, a_end = 0.0;  // polar angles of the first and last node
};

double angleOf(const Vec2& p) { return std::atan2(p.y(), p.x()); }

void addQuad(bem::PanelMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  bem::Panel p;
  p.v = {a, b, c, d};
  p.nvert = 4;
  bem::finishPanel(p);
  m.panels.push_back(p);
}

// Closed-form integral of sqrt(r^2 - t^2) over [-w/2, w/2].
double circleSegment(double r, double w) {
  const double t = 0.5 * w;
  return t * std::sqrt(r * r - t * t) + r * r * std::asin(t / r);
}
// Same for a column's outline: int s(t) dt, s the distance from the axis to the outline along u
// at lateral offset t (rounded squares: numerically, Simpson on a fine grid — the closed form of
// the primitives includes this integral).
double endIntegral(const SemiColumn& c, const Vec2& u, double w) {
  if (c.shape == SemiColumn::Shape::circle) return circleSegment(c.radius, w);
  const Vec2 n(-u.y(), u.x());
  const int N = 2000;
  double sum = 0.0;
  for (int k = 0; k <= N; ++k) {
    const double t = -0.5 * w + w * k / N;
    const double s = toOutline(c, t * n, u).dot(u);
    sum += s * (k == 0 || k == N ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return sum * w / N / 3.0;
}

Vec2 axisOf(const SemiColumn& c) { return Vec2(c.x, c.y); }

}  // namespace

void validateSemiHull(const SemiHull& hull) {
  if (!(hull.draft > 0.0)) bad("draft", "must be positive");
  if (!(hull.pontoon_height >= 0.0)) bad("pontoon_height", "must not be negative");
  if (!hull.pontoons.empty() && !(hull.pontoon_height > 0.0)) bad("pontoon_height", "must be positive with pontoons");
  if (!(hull.pontoon_height < hull.draft)) bad("pontoon_height", "must be less than the draft (pontoons submerged)");
  if (hull.columns.empty()) bad("columns", "need at least one column");
  const int nc = static_cast<int>(hull.columns.size());
  for (int i = 0; i < nc; ++i) {
    const SemiColumn& c = hull.columns[i];
    if (c.shape == SemiColumn::Shape::circle) {
      if (!(c.radius > 0.0)) bad(col(i) + ".radius", "must be positive");
    } else {
      if (!(c.width > 0.0)) bad(col(i) + ".width", "must be positive");
      if (!(c.corner_radius >= 0.0 && c.corner_radius <= 0.5 * c.width))
        bad(col(i) + ".corner_radius", "must be in 0 .. width / 2");
    }
    if (!(c.z_top > 0.0)) bad(col(i) + ".z_top", "must be above the waterline (> 0)");
    for (int j = 0; j < i; ++j)
      if ((axisOf(c) - axisOf(hull.columns[j])).norm() <= circumradius(c) + circumradius(hull.columns[j]))
        bad(col(i), "overlaps " + col(j));
  }
  for (int k = 0; k < static_cast<int>(hull.pontoons.size()); ++k) {
    const SemiPontoon& p = hull.pontoons[k];
    if (p.from < 0 || p.from >= nc) bad(pon(k) + ".from", "no column " + std::to_string(p.from));
    if (p.to < 0 || p.to >= nc) bad(pon(k) + ".to", "no column " + std::to_string(p.to));
    if (p.from == p.to) bad(pon(k) + ".to", "a pontoon joins two different columns");
    if (!(p.width > 0.0)) bad(pon(k) + ".width", "must be positive");
    for (int e : {p.from, p.to})
      if (!(0.5 * p.width < inradius(hull.columns[e])))
        bad(pon(k) + ".width", "must be less than the width of " + col(e));
  }
}

bool mirrorSymmetric(const SemiHull& hull, int axis) {
  const double tol = 1e-9 * (1.0 + hull.draft);
  auto mirrorOf = [&](int i) {
    const SemiColumn& a = hull.columns[i];
    Vec2 m = axisOf(a);
    m(axis) = -m(axis);
    for (std::size_t j = 0; j < hull.columns.size(); ++j) {
      const SemiColumn& b = hull.columns[j];
      if ((axisOf(b) - m).norm() <= tol && b.shape == a.shape && b.radius == a.radius && b.width == a.width &&
          b.corner_radius == a.corner_radius && b.z_top == a.z_top)
        return static_cast<int>(j);
    }
    return -1;
  };
  std::vector<int> mirror;
  for (std::size_t i = 0; i < hull.columns.size(); ++i) {
    mirror.push_back(mirrorOf(static_cast<int>(i)));
    if (mirror.back() < 0) return false;
  }
  for (const SemiPontoon& p : hull.pontoons) {
    bool found = false;
    for (const SemiPontoon& q : hull.pontoons)
      found = found || (q.width == p.width && ((q.from == mirror[p.from] && q.to == mirror[p.to]) ||
                                               (q.from == mirror[p.to] && q.to == mirror[p.from])));
    if (!found) return false;
  }
  return true;
}

bem::PanelMesh buildSemiHull(const SemiHull& hull_in, double h, bool use_symmetry) {
  validateSemiHull(hull_in);
  if (!(h > 0.0)) bad("panel_size", "must be positive");
  // symmetry planes of the description (x = 0: axis 0, y = 0: axis 1); coordinates snapped so that
  // columns on a plane are exactly on it and mirror pairs are exact mirror images
  SemiHull hull = hull_in;
  bool sym[2] = {false, false};
  for (int axis : {0, 1}) {
    if (!mirrorSymmetric(hull, axis)) continue;  // nodes on the planes whether cut or not: one body
    sym[axis] = true;
    const double tol = 1e-9 * (1.0 + hull.draft);
    for (std::size_t i = 0; i < hull.columns.size(); ++i) {
      double& ci = axis == 0 ? hull.columns[i].x : hull.columns[i].y;
      if (std::abs(ci) <= tol) ci = 0.0;
      for (std::size_t j = 0; j < i; ++j) {
        const double cj = axis == 0 ? hull.columns[j].x : hull.columns[j].y;
        const double oi = axis == 0 ? hull.columns[i].y : hull.columns[i].x;
        const double oj = axis == 0 ? hull.columns[j].y : hull.columns[j].x;
        if (std::abs(ci + cj) <= tol && std::abs(oi - oj) <= tol) {
          ci = -cj;
          (axis == 0 ? hull.columns[i].y : hull.columns[i].x) = oj;
        }
      }
    }
  }
  auto onPlane = [&](const SemiColumn& c, int axis) { return sym[axis] && (axis == 0 ? c.x : c.y) == 0.0; };
  const int nc = static_cast<int>(hull.columns.size());
  const double zk = -hull.draft, zp = -hull.draft + hull.pontoon_height;
  // z nodes of the walls: keel .. pontoon top .. waterline
  std::vector<double> zs{zk};
  if (hull.pontoon_height > 0.0) {
    const int n1 = pieces(hull.pontoon_height, h);
    for (int l = 1; l <= n1; ++l) zs.push_back(zk + hull.pontoon_height * l / n1);
  }
  const int n2 = pieces(-zp, h);
  for (int l = 1; l <= n2; ++l) zs.push_back(zp - zp * l / n2);
  zs.back() = 0.0;
  const int n_pontoon_layers = hull.pontoon_height > 0.0 ? pieces(hull.pontoon_height, h) : 0;

  // windows: per pontoon end, the outline nodes at the lateral offsets t_j
  std::vector<std::vector<Window>> windows(nc);
  struct End {
    std::vector<Vec2> a, b;  // world xy of the nodes at the from / to ends, by t_j increasing (pontoon frame)
  };
  std::vector<End> ends(hull.pontoons.size());
  for (int k = 0; k < static_cast<int>(hull.pontoons.size()); ++k) {
    const SemiPontoon& p = hull.pontoons[k];
    const SemiColumn& A = hull.columns[p.from];
    const SemiColumn& B = hull.columns[p.to];
    const Vec2 u = (axisOf(B) - axisOf(A)).normalized(), n(-u.y(), u.x());
    // lateral offsets: uniform, then intervals halved until the chords on both outlines are <= h
    // (the outline turns away from the pontoon near the window's edges)
    // (a pontoon lying in a symmetry plane: the half [0, w/2] refined and mirrored, so t = 0 is a node)
    const bool in_plane = (onPlane(A, 0) && onPlane(B, 0)) || (onPlane(A, 1) && onPlane(B, 1));
    std::vector<double> ts;
    const int n0 = pieces(in_plane ? 0.5 * p.width : p.width, h);
    for (int j = 0; j <= n0; ++j) ts.push_back(in_plane ? 0.5 * p.width * j / n0 : -0.5 * p.width + p.width * j / n0);
    auto at = [&](const SemiColumn& c, const Vec2& dir, double t) { return toOutline(c, t * n, dir); };
    for (std::size_t j = 0; j + 1 < ts.size();) {
      const double chord = std::max((at(A, u, ts[j + 1]) - at(A, u, ts[j])).norm(), (at(B, -u, ts[j + 1]) - at(B, -u, ts[j])).norm());
      if (chord > h * (1.0 + 1e-9) && ts[j + 1] - ts[j] > 1e-6 * p.width)
        ts.insert(ts.begin() + j + 1, 0.5 * (ts[j] + ts[j + 1]));
      else
        ++j;
    }
    if (in_plane) {
      std::vector<double> full;
      for (std::size_t j = ts.size() - 1; j > 0; --j) full.push_back(-ts[j]);
      full.insert(full.end(), ts.begin(), ts.end());
      ts = full;
    }
    const int nt = static_cast<int>(ts.size()) - 1;
    for (double t : ts) {
      ends[k].a.push_back(axisOf(A) + at(A, u, t));
      ends[k].b.push_back(axisOf(B) + at(B, -u, t));
    }
    // anticlockwise around A: t increasing along n (n is u turned +90 deg); around B: decreasing
    Window wa{k, {}, 0, 0}, wb{k, {}, 0, 0};
    for (int j = 0; j <= nt; ++j) {
      wa.nodes.push_back(ends[k].a[j] - axisOf(A));
      wb.nodes.push_back(ends[k].b[nt - j] - axisOf(B));
    }
    for (Window* w : {&wa, &wb}) {
      w->a_start = angleOf(w->nodes.front());
      w->a_end = angleOf(w->nodes.back());
      if (w->a_end < w->a_start) w->a_end += 2 * kPi;
    }
    windows[p.from].push_back(wa);
    windows[p.to].push_back(wb);
  }

  bem::PanelMesh mesh;
  for (int i = 0; i < nc; ++i) {
    const SemiColumn& c = hull.columns[i];
    const Vec2 o = axisOf(c);
    auto& win = windows[i];
    std::sort(win.begin(), win.end(), [](const Window& a, const Window& b) { return a.a_start < b.a_start; });
    for (std::size_t w = 0; w < win.size(); ++w) {
      const Window& nx = win[(w + 1) % win.size()];
      const double next_start = nx.a_start + (w + 1 == win.size() ? 2 * kPi : 0.0);
      if (win.size() > 1 && !(win[w].a_end < next_start))
        bad(pon(win[w].pontoon), "meets " + col(i) + " where " + pon(nx.pontoon) + " does");
    }
    // outline nodes anticlockwise; in_window[k]: segment k -> k+1 is covered by a pontoon end
    std::vector<Vec2> pts;
    std::vector<char> in_window;
    // nodes strictly between polar angles a0 and a1, equally spaced in arc length (m pieces)
    auto arcNodes = [&](double a0, double a1, int min_pieces) {
      const std::vector<double> len = cumulativeLength(c, a0, a1);
      const int m = std::max(min_pieces, pieces(len.back(), h));
      for (int k = 1; k < m; ++k) {
        const double a = angleAtFraction(len, a0, a1, static_cast<double>(k) / m);
        pts.push_back(toOutline(c, Vec2::Zero(), Vec2(std::cos(a), std::sin(a))));
        in_window.push_back(0);
      }
    };
    // where the outline crosses a symmetry plane through the column's axis: a node exactly there
    std::vector<double> forced;
    if (onPlane(c, 1)) forced.insert(forced.end(), {0.0, kPi});
    if (onPlane(c, 0)) forced.insert(forced.end(), {0.5 * kPi, 1.5 * kPi});
    auto forcedNode = [&](double a) {
      Vec2 q = toOutline(c, Vec2::Zero(), Vec2(std::cos(a), std::sin(a)));
      if (std::abs(std::sin(a)) < 0.5) q.y() = 0.0; else q.x() = 0.0;
      pts.push_back(q);
      in_window.push_back(0);
    };
    auto arcWithBreaks = [&](double a0, double a1, int min_pieces) {
      std::vector<double> br;
      for (double f : forced)
        for (double g : {f - 2 * kPi, f, f + 2 * kPi, f + 4 * kPi})
          if (g > a0 + 1e-12 && g < a1 - 1e-12) br.push_back(g);
      std::sort(br.begin(), br.end());
      double from = a0;
      for (double g : br) {
        arcNodes(from, g, 1);
        forcedNode(g);
        from = g;
      }
      arcNodes(from, a1, br.empty() ? min_pieces : 1);
    };
    if (win.empty()) {
      pts.push_back(toOutline(c, Vec2::Zero(), Vec2(1.0, 0.0)));
      if (onPlane(c, 1)) pts.back().y() = 0.0;
      in_window.push_back(0);
      arcWithBreaks(0.0, 2 * kPi, 8);
    } else {
      for (std::size_t w = 0; w < win.size(); ++w) {
        for (std::size_t j = 0; j < win[w].nodes.size(); ++j) {
          pts.push_back(win[w].nodes[j]);
          in_window.push_back(j + 1 < win[w].nodes.size());
        }
        const double next = win[(w + 1) % win.size()].a_start + (w + 1 == win.size() ? 2 * kPi : 0.0);
        arcWithBreaks(win[w].a_end, next, 1);
      }
    }
    const int m = static_cast<int>(pts.size());
    // walls
    for (int k = 0; k < m; ++k) {
      const Vec2 a = o + pts[k], b = o + pts[(k + 1) % m];
      for (std::size_t l = 0; l + 1 < zs.size(); ++l) {
        if (in_window[k] && static_cast<int>(l) < n_pontoon_layers) continue;
        addQuad(mesh, Vec3(a.x(), a.y(), zs[l]), Vec3(b.x(), b.y(), zs[l]), Vec3(b.x(), b.y(), zs[l + 1]),
                Vec3(a.x(), a.y(), zs[l + 1]));
      }
    }
    // bottom cap: rings, normal down
    std::vector<Vec3> loop;
    for (const Vec2& p : pts) loop.push_back(Vec3(o.x() + p.x(), o.y() + p.y(), zk));
    double reach = 0.0;
    for (const Vec2& p : pts) reach = std::max(reach, p.norm());
    const int nr = pieces(reach, h);
    for (bem::Panel p : ringPanels(loop, Vec3(o.x(), o.y(), zk), nr)) {
      std::reverse(p.v.begin(), p.v.begin() + p.nvert);
      bem::finishPanel(p);
      mesh.panels.push_back(p);
    }
  }
  // pontoons: a mapped grid between the two ends' node rows
  for (int k = 0; k < static_cast<int>(hull.pontoons.size()); ++k) {
    const End& e = ends[k];
    const int nt = static_cast<int>(e.a.size()) - 1;
    double len = 0.0;
    for (int j = 0; j <= nt; ++j) len = std::max(len, (e.b[j] - e.a[j]).norm());
    int ns = pieces(len, h);
    const SemiColumn& A = hull.columns[hull.pontoons[k].from];
    const SemiColumn& B = hull.columns[hull.pontoons[k].to];
    const bool crosses = (sym[0] && A.x == -B.x && A.x != 0.0) || (sym[1] && A.y == -B.y && A.y != 0.0);
    if (crosses) ns += ns % 2;  // a station in the plane
    auto P = [&](int i, int j, double z) {
      const Vec2 q = e.a[j] + (e.b[j] - e.a[j]) * (static_cast<double>(i) / ns);
      return Vec3(q.x(), q.y(), z);
    };
    for (int i = 0; i < ns; ++i) {
      for (int j = 0; j < nt; ++j) {
        addQuad(mesh, P(i, j, zp), P(i + 1, j, zp), P(i + 1, j + 1, zp), P(i, j + 1, zp));  // top, +z
        addQuad(mesh, P(i, j, zk), P(i, j + 1, zk), P(i + 1, j + 1, zk), P(i + 1, j, zk));  // bottom, -z
      }
      for (int l = 0; l < n_pontoon_layers; ++l) {
        const double z0 = zs[l], z1 = zs[l + 1];
        addQuad(mesh, P(i, 0, z0), P(i + 1, 0, z0), P(i + 1, 0, z1), P(i, 0, z1));      // side t = -w/2
        addQuad(mesh, P(i, nt, z0), P(i, nt, z1), P(i + 1, nt, z1), P(i + 1, nt, z0));  // side t = +w/2
      }
    }
  }
  if (use_symmetry && (sym[0] || sym[1])) {
    bem::PanelMesh half;
    half.isx = sym[0];
    half.isy = sym[1];
    const double tol = 1e-9 * (1.0 + hull.draft);
    for (const bem::Panel& p : mesh.panels) {
      bool keep = true;
      for (int axis : {0, 1}) {
        if (!sym[axis]) continue;
        double lo = 0.0, hi = 0.0;
        for (int v = 0; v < p.nvert; ++v) lo = std::min(lo, p.v[v](axis)), hi = std::max(hi, p.v[v](axis));
        if (lo < -tol && hi > tol) throw std::logic_error("buildSemiHull: a panel straddles a symmetry plane");
        keep = keep && p.centroid(axis) > 0.0;
      }
      if (keep) half.panels.push_back(p);
    }
    return half;
  }
  return mesh;
}

double semiHullWaterplaneArea(const SemiHull& hull) {
  double a = 0.0;
  for (const SemiColumn& c : hull.columns) a += outlineArea(c);
  return a;
}

double semiHullVolume(const SemiHull& hull) {
  validateSemiHull(hull);
  double v = semiHullWaterplaneArea(hull) * hull.draft;
  for (const SemiPontoon& p : hull.pontoons) {
    const SemiColumn& A = hull.columns[p.from];
    const SemiColumn& B = hull.columns[p.to];
    const Vec2 d = axisOf(B) - axisOf(A);
    const Vec2 u = d.normalized();
    v += hull.pontoon_height * (p.width * d.norm() - endIntegral(A, u, p.width) - endIntegral(B, -u, p.width));
  }
  return v;
}

TriMesh semiHullClosedMesh(const SemiHull& hull, double panel_size) {
  const bem::PanelMesh m = buildSemiHull(hull, panel_size);
  const double top = hull.columns.front().z_top;
  for (std::size_t i = 0; i < hull.columns.size(); ++i)
    if (hull.columns[i].z_top != top)
      bad(col(static_cast<int>(i)) + ".z_top", "the closed hull needs one common column top (freeboard)");
  return closeAboveWaterline(toTriMesh(m), top);
}

}  // namespace heavesim

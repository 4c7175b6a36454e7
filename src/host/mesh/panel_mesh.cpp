#include "host/mesh/panel_mesh.hpp"

#include "host/io/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace shipslosh::mesh {

namespace {

Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point add(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Point scale(double s, const Point& a) { return {s * a[0], s * a[1], s * a[2]}; }
Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point& a) { return std::sqrt(dot(a, a)); }

int add_vertex(PanelMesh& m, const Point& p) {
  m.vertices.push_back(p);
  return int(m.vertices.size()) - 1;
}

// Adds the polygon (3 or 4 points) as a panel whose normal points along `outward`.
void add_oriented(PanelMesh& m, std::vector<Point> pts, const Point& outward) {
  const bool triangle = pts.size() == 3;
  const Point n = triangle ? cross(sub(pts[1], pts[0]), sub(pts[2], pts[0]))
                           : cross(sub(pts[2], pts[0]), sub(pts[3], pts[1]));
  if (dot(n, outward) < 0) {
    if (triangle)
      std::swap(pts[1], pts[2]);
    else
      std::reverse(pts.begin(), pts.end());
  }
  Panel p;
  for (std::size_t k = 0; k < pts.size(); ++k)
    p[k] = add_vertex(m, pts[k]);
  if (triangle)
    p[3] = p[2];
  m.panels.push_back(p);
}

// A grid of nu x nv quadrilaterals on origin + s u + t v, normal along u x v.
void add_rectangle(PanelMesh& m, const Point& origin, const Point& u, const Point& v, int nu,
                   int nv) {
  const Point outward = cross(u, v);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      auto at = [&](int a, int b) {
        return add(origin, add(scale(double(a) / nu, u), scale(double(b) / nv, v)));
      };
      add_oriented(m, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, outward);
    }
}

} // namespace

PanelGeometry panel_geometry(const PanelMesh& mesh, std::size_t index) {
  const Panel& p = mesh.panels.at(index);
  const Point& a = mesh.vertices[p[0]];
  const Point& b = mesh.vertices[p[1]];
  const Point& c = mesh.vertices[p[2]];
  const Point& d = mesh.vertices[p[3]];
  PanelGeometry g;
  // Exact for flat panels: the cross product of the diagonals is twice the area vector.
  const Point n = cross(sub(c, a), sub(d, b));
  const double twice = norm(n);
  g.area = 0.5 * twice;
  g.normal = twice > 0 ? scale(1 / twice, n) : Point{0, 0, 0};
  // Area-weighted centroid of the two triangles either diagonal splits the quad into, the two
  // splits averaged: exact for a flat panel, and for a warped one the same whichever vertex comes
  // first (a mirrored or relabelled panel keeps its centroid, so symmetric meshes stay symmetric).
  auto split_centroid = [](const Point& p, const Point& q, const Point& r, const Point& s,
                           Point& out) {
    const double a1 = 0.5 * norm(cross(sub(q, p), sub(r, p)));
    const double a2 = 0.5 * norm(cross(sub(r, p), sub(s, p)));
    const Point c1 = scale(1.0 / 3, add(add(p, q), r)), c2 = scale(1.0 / 3, add(add(p, r), s));
    if (!(a1 + a2 > 0))
      return false;
    out = scale(1 / (a1 + a2), add(scale(a1, c1), scale(a2, c2)));
    return true;
  };
  Point first, second;
  const bool triangle = p[3] == p[2];
  const bool ok_first = split_centroid(a, b, c, d, first);
  const bool ok_second = triangle ? false : split_centroid(b, c, d, a, second);
  g.centroid = ok_first && ok_second ? scale(0.5, add(first, second))
               : ok_first            ? first
               : ok_second           ? second
                                     : scale(0.25, add(add(a, b), add(c, d)));
  return g;
}

PanelMesh box(double L, double B, double T, int nx, int ny, int nz) {
  PanelMesh m;
  add_rectangle(m, {-L / 2, -B / 2, -T}, {0, B, 0}, {L, 0, 0}, ny, nx); // bottom, -z
  add_rectangle(m, {L / 2, -B / 2, -T}, {0, B, 0}, {0, 0, T}, ny, nz);  // +x
  add_rectangle(m, {-L / 2, -B / 2, -T}, {0, 0, T}, {0, B, 0}, nz, ny); // -x
  add_rectangle(m, {-L / 2, B / 2, -T}, {0, 0, T}, {L, 0, 0}, nz, nx);  // +y
  add_rectangle(m, {-L / 2, -B / 2, -T}, {L, 0, 0}, {0, 0, T}, nx, nz); // -y
  return m;
}

double superellipse_exponent(double fraction) {
  if (!(fraction > 0.5 && fraction < 1))
    throw MeshError("a superellipse's area fraction must lie in (0.5, 1), got " +
                    std::to_string(fraction));
  // Area fraction Gamma(1 + 1/n)^2 / Gamma(1 + 2/n), increasing in n from 1/2 (n = 1) to 1.
  auto area = [](double n) {
    return std::exp(2 * std::lgamma(1 + 1 / n) - std::lgamma(1 + 2 / n));
  };
  double lo = 1, hi = 2;
  while (area(hi) < fraction)
    hi *= 2;
  for (int k = 0; k < 200 && hi - lo > 1e-13 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (area(mid) < fraction ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PanelMesh ship_hull(double L, double B, double T, double Cb, double Cm, int nx, int ns) {
  if (nx < 2 || ns < 2)
    throw MeshError("ship hull: need at least 2 panels along the length and round the section");
  if (!(Cm > 0.5 && Cm < 1))
    throw MeshError("ship hull: the midship coefficient must lie in (0.5, 1)");
  const double Cp = Cb / Cm;
  if (!(Cp > 0.5 && Cp < 1))
    throw MeshError("ship hull: the prismatic coefficient Cb / Cm = " + std::to_string(Cp) +
                    " must lie in (0.5, 1)");
  const double n = superellipse_exponent(Cm), p = superellipse_exponent(Cp);
  auto half_breadth = [&](double x) {
    const double r = std::min(1.0, std::abs(2 * x / L));
    return 0.5 * B * std::pow(std::max(0.0, 1 - std::pow(r, p)), 1 / p);
  };
  // The unit quarter section from the waterline (1, 0) to the keel (0, -1), sampled densely and
  // cut at equal arc length; stations scale its y by b(x), so every station has the same shape.
  const int dense = 4000;
  std::vector<std::array<double, 2>> curve(dense + 1);
  std::vector<double> arc(dense + 1, 0.0);
  for (int k = 0; k <= dense; ++k) {
    const double t = 0.5 * M_PI * k / dense;
    curve[k] = {std::pow(std::cos(t), 2 / n), -std::pow(std::sin(t), 2 / n)};
    if (k > 0)
      arc[k] = arc[k - 1] + std::hypot(0.5 * B * (curve[k][0] - curve[k - 1][0]),
                                       T * (curve[k][1] - curve[k - 1][1]));
  }
  std::vector<std::array<double, 2>> section(ns + 1);
  for (int j = 0; j <= ns; ++j) {
    const double s = arc.back() * j / ns;
    const auto it = std::lower_bound(arc.begin(), arc.end(), s);
    const std::size_t k = std::clamp<std::size_t>(std::size_t(it - arc.begin()), 1, dense);
    const double w = (s - arc[k - 1]) / std::max(1e-300, arc[k] - arc[k - 1]);
    section[j] = {(1 - w) * curve[k - 1][0] + w * curve[k][0],
                  (1 - w) * curve[k - 1][1] + w * curve[k][1]};
  }
  section.front() = {1, 0};
  section.back() = {0, -1};
  PanelMesh m;
  auto at = [&](int i, int j, double side) {
    const double x = -0.5 * L * std::cos(M_PI * i / nx); // cosine spacing: finer at the ends
    return Point{x, side * half_breadth(x) * section[j][0], T * section[j][1]};
  };
  for (int side : {1, -1})
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ns; ++j) {
        const Point a = at(i, j, side), b = at(i + 1, j, side), c = at(i + 1, j + 1, side),
                    d = at(i, j + 1, side);
        const Point mid = scale(0.25, add(add(a, b), add(c, d)));
        // Outward for a convex body: the gradient of the ellipsoid through the hull's extremes.
        const Point out{mid[0] / (0.25 * L * L), mid[1] / (0.25 * B * B),
                        (mid[2] + 0.5 * T) / (0.25 * T * T)};
        const bool collapsed_ab = norm(sub(a, b)) < 1e-12 * L,
                   collapsed_cd = norm(sub(c, d)) < 1e-12 * L;
        if (collapsed_ab && collapsed_cd)
          continue;
        if (collapsed_ab)
          add_oriented(m, {a, c, d}, out);
        else if (collapsed_cd)
          add_oriented(m, {a, b, c}, out);
        else
          add_oriented(m, {a, b, c, d}, out);
      }
  return m;
}

PanelMesh vertical_cylinder(double R, double T, int n_theta, int n_z, int n_r, bool graded) {
  PanelMesh m;
  // Graded: cosine spacing down the side (fine at the waterline and at the corner) and sine
  // spacing across the bottom (fine at the rim), where the potential's gradient is singular.
  auto depth_at = [&](int j) {
    return graded ? -T * 0.5 * (1 - std::cos(M_PI * j / n_z)) : -T * j / n_z;
  };
  auto radius_at = [&](int k) { return graded ? R * std::sin(0.5 * M_PI * k / n_r) : R * k / n_r; };
  auto ring = [&](double r, int i, double z) {
    const double th = 2 * M_PI * i / n_theta;
    return Point{r * std::cos(th), r * std::sin(th), z};
  };
  for (int i = 0; i < n_theta; ++i) {
    const double th = 2 * M_PI * (i + 0.5) / n_theta;
    const Point out{std::cos(th), std::sin(th), 0};
    for (int j = 0; j < n_z; ++j) {
      const double z0 = depth_at(j), z1 = depth_at(j + 1);
      add_oriented(m, {ring(R, i, z0), ring(R, i + 1, z0), ring(R, i + 1, z1), ring(R, i, z1)},
                   out);
    }
    for (int k = 0; k < n_r; ++k) {
      const double r0 = radius_at(k), r1 = radius_at(k + 1);
      if (k == 0)
        add_oriented(m, {Point{0, 0, -T}, ring(r1, i, -T), ring(r1, i + 1, -T)}, {0, 0, -1});
      else
        add_oriented(m,
                     {ring(r0, i, -T), ring(r1, i, -T), ring(r1, i + 1, -T), ring(r0, i + 1, -T)},
                     {0, 0, -1});
    }
  }
  return m;
}

PanelMesh hemisphere(double R, int n_theta, int n_phi) {
  PanelMesh m;
  // phi from the bottom pole (0) to the waterline (pi/2).
  auto at = [&](int i, int j) {
    const double th = 2 * M_PI * i / n_theta, ph = 0.5 * M_PI * j / n_phi;
    return Point{R * std::sin(ph) * std::cos(th), R * std::sin(ph) * std::sin(th),
                 -R * std::cos(ph)};
  };
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double th = 2 * M_PI * (i + 0.5) / n_theta, ph = 0.5 * M_PI * (j + 0.5) / n_phi;
      const Point out{std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), -std::cos(ph)};
      if (j == 0)
        add_oriented(m, {at(i, 0), at(i, 1), at(i + 1, 1)}, out);
      else
        add_oriented(m, {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)}, out);
    }
  return m;
}

PanelMesh sphere(double R, int m) {
  // Cubed sphere: each face of the cube split by equal angles and projected radially, so the
  // panels are near-square everywhere and there are no poles.
  PanelMesh out;
  const double q = 0.25 * M_PI;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 ? -1.0 : 1.0;
    auto point = [&](int i, int j) {
      const double a = std::tan(-q + 2 * q * i / m), b = std::tan(-q + 2 * q * j / m);
      Point c{};
      c[axis] = sign;
      c[(axis + 1) % 3] = a;
      c[(axis + 2) % 3] = b;
      return scale(R / norm(c), c);
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        std::vector<Point> pts{point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)};
        const Point centre = scale(0.25, add(add(pts[0], pts[1]), add(pts[2], pts[3])));
        add_oriented(out, pts, centre);
      }
  }
  return out;
}

PanelMesh cubed_hemisphere(double R, int m) {
  if (m % 2)
    throw MeshError("cubed_hemisphere: m must be even");
  const PanelMesh full = sphere(R, m);
  PanelMesh half;
  for (std::size_t n = 0; n < full.panels.size(); ++n) {
    if (panel_geometry(full, n).centroid[2] >= 0)
      continue;
    Panel q;
    for (int k = 0; k < 4; ++k) {
      Point v = full.vertices[full.panels[n][k]];
      if (std::abs(v[2]) < 1e-12 * R)
        v[2] = 0; // exactly on the waterline
      q[k] = add_vertex(half, v);
    }
    half.panels.push_back(q);
  }
  return half;
}

PanelMesh symmetrize(const PanelMesh& full, bool also_x) {
  PanelMesh half;
  half.symmetric_y = true;
  half.symmetric_x = also_x;
  const double tol = 1e-9;
  for (std::size_t n = 0; n < full.panels.size(); ++n) {
    const Panel& p = full.panels[n];
    double ymin = 1e300, ymax = -1e300, xmin = 1e300, xmax = -1e300;
    for (int k = 0; k < 4; ++k) {
      ymin = std::min(ymin, full.vertices[p[k]][1]);
      ymax = std::max(ymax, full.vertices[p[k]][1]);
      xmin = std::min(xmin, full.vertices[p[k]][0]);
      xmax = std::max(xmax, full.vertices[p[k]][0]);
    }
    if ((ymin < -tol && ymax > tol) || (also_x && xmin < -tol && xmax > tol))
      throw MeshError("symmetrize: panel " + std::to_string(n) + " straddles a symmetry plane");
    if (ymin < -tol || (also_x && xmin < -tol))
      continue;
    Panel q;
    for (int k = 0; k < 4; ++k)
      q[k] = add_vertex(half, full.vertices[p[k]]);
    if (p[3] == p[2])
      q[3] = q[2];
    half.panels.push_back(q);
  }
  return half;
}

// ---- readers and writers -------------------------------------------------------------------

namespace {

// Whitespace-separated numbers with the line each came from.
struct TokenReader {
  std::string path;
  std::vector<std::pair<std::string, int>> tokens;
  std::size_t next = 0;

  TokenReader(const std::string& file, int skip_lines) : path(file) {
    std::ifstream in(file);
    if (!in)
      throw MeshError(file + ": cannot open the mesh file");
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line_no <= skip_lines)
        continue;
      std::istringstream s(line);
      std::string tok;
      while (s >> tok)
        tokens.emplace_back(tok, line_no);
    }
  }
  bool done() const { return next >= tokens.size(); }
  int line() const {
    return next < tokens.size() ? tokens[next].second : (tokens.empty() ? 1 : tokens.back().second);
  }
  double number(const char* what) {
    if (done())
      throw MeshError(path + ":" + std::to_string(line()) + ": the file ends before " + what);
    const auto& [tok, ln] = tokens[next++];
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(v))
      throw MeshError(path + ":" + std::to_string(ln) + ": '" + tok + "' is not a number (" + what +
                      ")");
    return v;
  }
};

} // namespace

PanelMesh read_gdf(const std::string& path) {
  // Line 1 is a title; then ULEN GRAV, ISX ISY, NPAN, and 12 coordinates per panel.
  TokenReader r(path, 1);
  PanelMesh m;
  r.number("ULEN");
  r.number("GRAV");
  m.symmetric_x = r.number("ISX") != 0;
  m.symmetric_y = r.number("ISY") != 0;
  const int line_npan = r.line();
  const double npan = r.number("NPAN");
  if (npan < 1 || npan != std::floor(npan) || npan > 1e8)
    throw MeshError(path + ":" + std::to_string(line_npan) + ": NPAN must be a positive integer");
  for (long n = 0; n < long(npan); ++n) {
    std::vector<Point> pts(4);
    for (auto& p : pts)
      for (int c = 0; c < 3; ++c)
        p[c] = r.number(("panel " + std::to_string(n + 1)).c_str());
    Panel q;
    for (int k = 0; k < 4; ++k)
      q[k] = add_vertex(m, pts[k]);
    if (pts[3] == pts[2])
      q[3] = q[2];
    m.panels.push_back(q);
  }
  if (!r.done())
    throw MeshError(path + ":" + std::to_string(r.line()) +
                    ": more numbers than NPAN = " + std::to_string(long(npan)) + " panels");
  return m;
}

void write_gdf(const PanelMesh& m, const std::string& path) {
  std::ostringstream out;
  out.precision(17);
  out << "shipslosh panel mesh\n1.0 9.81\n"
      << (m.symmetric_x ? 1 : 0) << " " << (m.symmetric_y ? 1 : 0) << "\n"
      << m.panels.size() << "\n";
  for (const Panel& p : m.panels) {
    for (int k = 0; k < 4; ++k) {
      const Point& v = m.vertices[p[k]];
      out << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
  }
  io::write_text_file(path, out.str());
}

PanelMesh read_nemoh(const std::string& path) {
  // "2 ISYM", then "id x y z" lines ended by "0 0 0 0", then "n1 n2 n3 n4" ended by "0 0 0 0".
  TokenReader r(path, 0);
  PanelMesh m;
  r.number("the format number");
  m.symmetric_y = r.number("ISYM") != 0;
  std::map<long, int> index_of;
  while (true) {
    const int ln = r.line();
    const double id = r.number("a node");
    const Point p{r.number("a node"), r.number("a node"), r.number("a node")};
    if (id == 0)
      break;
    if (index_of.count(long(id)))
      throw MeshError(path + ":" + std::to_string(ln) + ": node " + std::to_string(long(id)) +
                      " defined twice");
    index_of[long(id)] = add_vertex(m, p);
  }
  while (true) {
    const int ln = r.line();
    long ids[4];
    for (auto& id : ids)
      id = long(r.number("a panel"));
    if (ids[0] == 0)
      break;
    Panel q;
    for (int k = 0; k < 4; ++k) {
      const auto it = index_of.find(ids[k]);
      if (it == index_of.end())
        throw MeshError(path + ":" + std::to_string(ln) + ": panel refers to node " +
                        std::to_string(ids[k]) + ", which is not defined");
      q[k] = it->second;
    }
    m.panels.push_back(q);
  }
  return m;
}

PanelMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw MeshError(path + ": cannot open the mesh file");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PanelMesh m;
  auto add_triangle = [&](const Point& a, const Point& b, const Point& c) {
    Panel q{add_vertex(m, a), add_vertex(m, b), add_vertex(m, c), 0};
    q[3] = q[2];
    m.panels.push_back(q);
  };
  const bool ascii = data.compare(0, 5, "solid") == 0 && data.find("facet") != std::string::npos;
  if (ascii) {
    std::istringstream s(data);
    std::string tok;
    std::vector<Point> pts;
    int line = 1;
    std::string rest;
    while (s >> tok) {
      if (tok == "vertex") {
        Point p;
        for (auto& c : p)
          if (!(s >> c))
            throw MeshError(path + ": malformed vertex in facet " +
                            std::to_string(m.panels.size() + 1));
        pts.push_back(p);
      } else if (tok == "endfacet") {
        if (pts.size() != 3)
          throw MeshError(path + ": facet " + std::to_string(m.panels.size() + 1) +
                          " does not have 3 vertices");
        add_triangle(pts[0], pts[1], pts[2]);
        pts.clear();
      }
    }
    (void)line;
  } else {
    if (data.size() < 84)
      throw MeshError(path + ": too short for a binary STL file");
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() < 84 + std::size_t(count) * 50)
      throw MeshError(path + ": binary STL announces " + std::to_string(count) +
                      " triangles but is truncated");
    for (std::uint32_t t = 0; t < count; ++t) {
      const char* rec = data.data() + 84 + std::size_t(t) * 50 + 12;
      Point v[3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) {
          float f;
          std::memcpy(&f, rec + 4 * (3 * std::ptrdiff_t(k) + c), 4);
          v[k][c] = f;
        }
      add_triangle(v[0], v[1], v[2]);
    }
  }
  if (m.panels.empty())
    throw MeshError(path + ": no triangles");
  return m;
}

PanelMesh read_mesh(const std::string& path) {
  const auto dot_at = path.find_last_of('.');
  std::string ext = dot_at == std::string::npos ? "" : path.substr(dot_at + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == "gdf")
    return read_gdf(path);
  if (ext == "dat")
    return read_nemoh(path);
  if (ext == "stl")
    return read_stl(path);
  throw MeshError(path + ": unknown mesh format '." + ext + "' (expected .gdf, .dat or .stl)");
}

// ---- checks ---------------------------------------------------------------------------------

std::string MeshReport::summary() const {
  std::ostringstream s;
  s << panels << " panels (" << triangles << " triangles), wetted area " << wetted_area << " m^2";
  if (above_waterline)
    s << ", " << above_waterline << " above the waterline";
  if (degenerate)
    s << ", " << degenerate << " degenerate";
  if (normals_inward)
    s << ", normals were inward";
  return s.str();
}

namespace {
// Clips a panel's polygon to z <= 0 (Sutherland-Hodgman) and adds the pieces (fan of quads
// and triangles) to `out`.
void clip_below_waterline(const std::vector<Point>& poly, PanelMesh& out) {
  std::vector<Point> kept;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Point& a = poly[k];
    const Point& b = poly[(k + 1) % poly.size()];
    const bool ia = a[2] <= 0, ib = b[2] <= 0;
    if (ia)
      kept.push_back(a);
    if (ia != ib) {
      const double s = a[2] / (a[2] - b[2]);
      Point p = add(a, scale(s, sub(b, a)));
      p[2] = 0;
      kept.push_back(p);
    }
  }
  if (kept.size() < 3)
    return;
  for (std::size_t k = 1; k + 1 < kept.size(); k += 2) {
    std::vector<Point> piece{kept[0], kept[k], kept[k + 1]};
    if (k + 2 < kept.size())
      piece.push_back(kept[k + 2]);
    Panel q;
    for (std::size_t n = 0; n < 4; ++n)
      q[n] = add_vertex(out, piece[std::min(n, piece.size() - 1)]);
    if (piece.size() == 3)
      q[3] = q[2];
    out.panels.push_back(q);
  }
}
} // namespace

MeshReport check_mesh(PanelMesh& mesh, bool clip_above, bool fix_normals, double tolerance) {
  MeshReport report;
  double size = 0;
  for (const Point& v : mesh.vertices)
    size = std::max({size, std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  const double ztol = tolerance * std::max(1.0, size);
  PanelMesh kept;
  kept.symmetric_x = mesh.symmetric_x;
  kept.symmetric_y = mesh.symmetric_y;
  for (std::size_t n = 0; n < mesh.panels.size(); ++n) {
    const Panel& p = mesh.panels[n];
    const PanelGeometry g = panel_geometry(mesh, n);
    if (g.area <= tolerance * tolerance * std::max(1.0, size * size)) {
      ++report.degenerate;
      throw MeshError("panel " + std::to_string(n + 1) + " is degenerate (area " +
                      std::to_string(g.area) + " m^2)");
    }
    std::vector<Point> poly;
    double zmax = -1e300;
    for (int k = 0; k < 4; ++k) {
      if (k == 3 && p[3] == p[2])
        break;
      poly.push_back(mesh.vertices[p[k]]);
      zmax = std::max(zmax, mesh.vertices[p[k]][2]);
    }
    if (zmax > ztol) {
      ++report.above_waterline;
      if (!clip_above)
        throw MeshError("panel " + std::to_string(n + 1) + " reaches z = " + std::to_string(zmax) +
                        " m, above the waterline (clip it, or mesh the wetted surface only)");
      clip_below_waterline(poly, kept);
      continue;
    }
    Panel q;
    for (int k = 0; k < 4; ++k)
      q[k] = add_vertex(kept, mesh.vertices[p[k]]);
    if (p[3] == p[2])
      q[3] = q[2];
    kept.panels.push_back(q);
  }
  // Orientation: the enclosed volume, integral of z n_z over the wetted surface, must be positive.
  double volume = 0;
  for (std::size_t n = 0; n < kept.panels.size(); ++n) {
    const PanelGeometry g = panel_geometry(kept, n);
    volume += g.centroid[2] * g.normal[2] * g.area;
    report.wetted_area += g.area;
    if (kept.panels[n][3] == kept.panels[n][2])
      ++report.triangles;
  }
  if (volume < 0) {
    report.normals_inward = true;
    if (!fix_normals)
      throw MeshError("the panel normals point into the body (enclosed volume " +
                      std::to_string(volume) +
                      " m^3); reverse the vertex order, or fix them on request");
    for (Panel& p : kept.panels) {
      if (p[3] == p[2]) {
        std::swap(p[1], p[2]);
        p[3] = p[2];
      } else {
        std::reverse(p.begin(), p.end());
      }
    }
  }
  report.panels = kept.panels.size();
  mesh = std::move(kept);
  return report;
}

} // namespace shipslosh::mesh

namespace shipslosh::mesh {

bool mirror_symmetric_y(const PanelMesh& mesh) { return mirror_symmetric(mesh, 1); }

double draft(const PanelMesh& mesh) {
  double deepest = 0;
  for (const auto& v : mesh.vertices)
    deepest = std::max(deepest, -v[2]);
  return deepest;
}

bool mirror_symmetric(const PanelMesh& mesh, int axis) {
  if (axis == 1 ? mesh.symmetric_y : mesh.symmetric_x)
    return true;
  if (mesh.panels.empty())
    return false;
  double size = 0;
  for (const auto& v : mesh.vertices)
    for (double c : v)
      size = std::max(size, std::abs(c));
  const double tol = 1e-6 * std::max(size, 1e-300);
  // Panels by the mean of their corners (independent of how a warped quad would be split),
  // quantised; each must find a panel whose corners are its own mirrored.
  auto corners = [&](std::size_t p, double sign) {
    std::vector<Point> c;
    const Panel& q = mesh.panels[p];
    for (int k = 0; k < 4; ++k)
      if (k < 3 || q[3] != q[2]) {
        Point v = mesh.vertices[std::size_t(q[k])];
        v[std::size_t(axis)] *= sign;
        c.push_back(v);
      }
    return c;
  };
  auto key = [&](const std::vector<Point>& c) {
    Point m{};
    for (const auto& v : c)
      for (int d = 0; d < 3; ++d)
        m[d] += v[d] / double(c.size());
    return std::array<long long, 3>{std::llround(m[0] / tol), std::llround(m[1] / tol),
                                    std::llround(m[2] / tol)};
  };
  auto same_corners = [&](const std::vector<Point>& a, const std::vector<Point>& b) {
    if (a.size() != b.size())
      return false;
    for (const auto& v : a) {
      bool hit = false;
      for (const auto& w : b)
        hit = hit || (std::abs(v[0] - w[0]) <= tol && std::abs(v[1] - w[1]) <= tol &&
                      std::abs(v[2] - w[2]) <= tol);
      if (!hit)
        return false;
    }
    return true;
  };
  std::multimap<std::array<long long, 3>, std::size_t> by_centre;
  for (std::size_t p = 0; p < mesh.size(); ++p)
    by_centre.emplace(key(corners(p, 1.0)), p);
  for (std::size_t p = 0; p < mesh.size(); ++p) {
    const std::vector<Point> mirrored = corners(p, -1.0);
    const auto k = key(mirrored);
    bool found = false;
    for (long long dx = -1; dx <= 1 && !found; ++dx)
      for (long long dy = -1; dy <= 1 && !found; ++dy)
        for (long long dz = -1; dz <= 1 && !found; ++dz) {
          const auto range = by_centre.equal_range({k[0] + dx, k[1] + dy, k[2] + dz});
          for (auto it = range.first; it != range.second && !found; ++it)
            found = same_corners(mirrored, corners(it->second, 1.0));
        }
    if (!found)
      return false;
  }
  return true;
}

} // namespace shipslosh::mesh

namespace shipslosh::mesh {

PanelMesh waterplane_lid(const PanelMesh& body, double panel_size) {
  if (!(panel_size > 0))
    throw MeshError("waterplane lid: the panel size must be positive");
  if (body.symmetric_y || body.symmetric_x)
    throw MeshError("waterplane lid: needs the full body, not a symmetric part");
  double extent = 0;
  for (const auto& v : body.vertices)
    for (double c : v)
      extent = std::max(extent, std::abs(c));
  const double tol = 1e-7 * std::max(extent, 1.0);
  // The waterline: edges at z = 0 that bound one panel only.
  std::map<std::pair<int, int>, int> edge_use;
  for (const auto& p : body.panels) {
    const int nv = p[3] == p[2] ? 3 : 4;
    for (int k = 0; k < nv; ++k) {
      const int a = p[k], b = p[(k + 1) % nv];
      if (a == b)
        continue;
      ++edge_use[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<std::array<Point, 2>> waterline;
  for (const auto& [e, uses] : edge_use) {
    const Point &a = body.vertices[std::size_t(e.first)], &b = body.vertices[std::size_t(e.second)];
    if (uses == 1 && std::abs(a[2]) <= tol && std::abs(b[2]) <= tol)
      waterline.push_back({a, b});
  }
  if (waterline.empty())
    throw MeshError("waterplane lid: the body has no waterline (no open edges at z = 0)");
  double x0 = 1e300, x1 = -1e300;
  for (const auto& e : waterline)
    for (const auto& v : e)
      x0 = std::min(x0, v[0]), x1 = std::max(x1, v[0]);
  // The interval the waterline cuts at station x.
  auto section = [&](double x, double& y0, double& y1) {
    y0 = 1e300, y1 = -1e300;
    for (const auto& e : waterline) {
      const Point &a = e[0], &b = e[1];
      const double lo = std::min(a[0], b[0]), hi = std::max(a[0], b[0]);
      if (x < lo - tol || x > hi + tol)
        continue;
      if (hi - lo <= tol) { // an edge across, at this station
        y0 = std::min({y0, a[1], b[1]}), y1 = std::max({y1, a[1], b[1]});
        continue;
      }
      const double t = std::clamp((x - a[0]) / (b[0] - a[0]), 0.0, 1.0);
      const double y = a[1] + t * (b[1] - a[1]);
      y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    if (y0 > y1)
      y0 = y1 = 0;
  };
  const int nx = std::max(2, int(std::lround((x1 - x0) / panel_size)));
  double widest = 0;
  std::vector<double> xs, lo, hi;
  for (int k = 0; k <= nx; ++k) {
    // Stations clustered towards the ends (cosine spacing), where a rounded waterline's
    // half-breadth changes fastest.
    const double x = x0 + (x1 - x0) * 0.5 * (1 - std::cos(M_PI * k / nx));
    double a, b;
    section(x, a, b);
    xs.push_back(x), lo.push_back(a), hi.push_back(b);
    widest = std::max(widest, b - a);
  }
  // One interval per station: the midpoints of the cut must lie inside the waterplane, checked
  // by the crossing count of a ray along +y from each strip's centre line.
  for (int k = 0; k < nx; ++k) {
    const double x = 0.5 * (xs[k] + xs[k + 1]);
    double a, b;
    section(x, a, b);
    int crossings = 0;
    for (const auto& e : waterline) {
      const Point &p = e[0], &q = e[1];
      if ((p[0] > x) != (q[0] > x))
        ++crossings;
    }
    if (crossings > 2)
      throw MeshError("waterplane lid: the waterline crosses x = " + std::to_string(x) + " " +
                      std::to_string(crossings) +
                      " times; only waterplanes of one interval across are supported");
  }
  const int ny = std::max(1, int(std::lround(widest / panel_size)));
  PanelMesh lid;
  auto add = [&](const Point& p) {
    lid.vertices.push_back(p);
    return int(lid.vertices.size()) - 1;
  };
  auto same = [&](const Point& a, const Point& b) {
    return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol;
  };
  for (int k = 0; k < nx; ++k)
    for (int j = 0; j < ny; ++j) {
      auto at = [&](int s, int m) {
        return Point{xs[std::size_t(s)],
                     lo[std::size_t(s)] + (hi[std::size_t(s)] - lo[std::size_t(s)]) * m / ny, 0.0};
      };
      // Counter-clockwise seen from above: +x, then +y.
      const Point corner[4] = {at(k, j), at(k + 1, j), at(k + 1, j + 1), at(k, j + 1)};
      std::vector<Point> kept;
      for (int c = 0; c < 4; ++c)
        if (kept.empty() || !same(kept.back(), corner[c]))
          kept.push_back(corner[c]);
      if (kept.size() > 1 && same(kept.front(), kept.back()))
        kept.pop_back();
      if (kept.size() < 3)
        continue;
      Panel p;
      for (std::size_t c = 0; c < 4; ++c)
        p[c] = add(kept[std::min(c, kept.size() - 1)]);
      if (kept.size() == 3)
        p[3] = p[2];
      lid.panels.push_back(p);
    }
  if (lid.panels.empty())
    throw MeshError("waterplane lid: the waterplane has no area");
  return lid;
}

} // namespace shipslosh::mesh

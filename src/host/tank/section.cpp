#include "host/tank/section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipslosh::tank {

namespace {

double cross(Point2 a, Point2 b) { return a.y * b.z - a.z * b.y; }
Point2 minus(Point2 a, Point2 b) { return {a.y - b.y, a.z - b.z}; }

// The sums over a fan of triangles (o, a, b) from the first vertex o, a and b relative to it
// (the terms stay of the polygon's size, not of its distance from 0), c = a x b: twice the area
// sum c, the first moments sum c (a + b) (three times the area's about o), and the second
// moments sum c (a.y^2 + a.y b.y + b.y^2) (12 int y^2 dA about o), likewise z^2, and
// sum c (2 a.y a.z + a.y b.z + b.y a.z + 2 b.y b.z) (24 int y z dA about o).
struct FanSums {
  Point2 o;
  double twice = 0, my = 0, mz = 0, yy = 0, zz = 0, yz = 0;
};
FanSums fan_sums(const Polygon& p) {
  FanSums s;
  s.o = p.front();
  for (std::size_t n = 1; n + 1 < p.size(); ++n) {
    const Point2 a = minus(p[n], s.o), b = minus(p[n + 1], s.o);
    const double c = cross(a, b);
    s.twice += c;
    s.my += c * (a.y + b.y);
    s.mz += c * (a.z + b.z);
    s.yy += c * (a.y * a.y + a.y * b.y + b.y * b.y);
    s.zz += c * (a.z * a.z + a.z * b.z + b.z * b.z);
    s.yz += c * (2 * a.y * a.z + a.y * b.z + b.y * a.z + 2 * b.y * b.z);
  }
  return s;
}

// Fractions within round-off of 0 or 1 are exactly 0 or 1, so that a cell or face the cut does
// not touch is an ordinary one.
double snapped(double fraction) {
  constexpr double round_off = 1e-12;
  if (fraction < round_off)
    return 0;
  if (fraction > 1 - round_off)
    return 1;
  return fraction;
}

} // namespace

void check_section(const TankSection& s) {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  auto finite_positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!finite_positive(s.breadth) || !finite_positive(s.height))
    fail("the section's breadth and height must be finite and positive");
  const std::pair<const char*, Chamfer> chamfers[2] = {{"lower", s.lower}, {"upper", s.upper}};
  for (const auto& [name, c] : chamfers) {
    if (!std::isfinite(c.width) || !std::isfinite(c.height) || c.width < 0 || c.height < 0)
      fail(std::string("the ") + name + " chamfer's width and height must be finite and >= 0");
    if ((c.width == 0) != (c.height == 0))
      fail(std::string("the ") + name +
           " chamfer needs both its width and its height (or neither)");
    if (c.width > s.breadth / 2) {
      std::ostringstream m;
      m << "the " << name << " chamfer's width " << c.width << " m exceeds half the breadth ("
        << s.breadth / 2 << " m)";
      fail(m.str());
    }
  }
  if (s.lower.height + s.upper.height > s.height) {
    std::ostringstream m;
    m << "the chamfers' heights " << s.lower.height << " + " << s.upper.height
      << " m exceed the tank's height " << s.height << " m";
    fail(m.str());
  }
}

Polygon outline(const TankSection& s) {
  const double b = s.breadth / 2, h = s.height;
  const Chamfer lo = s.lower, up = s.upper;
  Polygon p;
  auto add = [&p](double y, double z) {
    const Point2 q{y, z};
    if (p.empty() || q.y != p.back().y || q.z != p.back().z)
      p.push_back(q);
  };
  add(-b + lo.width, 0);
  add(b - lo.width, 0);
  add(b, lo.height);
  add(b, h - up.height);
  add(b - up.width, h);
  add(-b + up.width, h);
  add(-b, h - up.height);
  add(-b, lo.height);
  if (p.size() > 1 && p.front().y == p.back().y && p.front().z == p.back().z)
    p.pop_back();
  return p;
}

std::vector<ChamferWall> chamfer_walls(const TankSection& s) {
  const double b = s.breadth / 2, h = s.height;
  std::vector<ChamferWall> walls;
  if (s.lower.width > 0)
    walls.push_back({"lower port", {b - s.lower.width, 0}, {b, s.lower.height}});
  if (s.upper.width > 0) {
    walls.push_back({"upper port", {b, h - s.upper.height}, {b - s.upper.width, h}});
    walls.push_back({"upper starboard", {-b + s.upper.width, h}, {-b, h - s.upper.height}});
  }
  if (s.lower.width > 0)
    walls.push_back({"lower starboard", {-b, s.lower.height}, {-b + s.lower.width, 0}});
  return walls;
}

double area(const Polygon& p) {
  double twice = 0;
  for (std::size_t n = 0; n < p.size(); ++n)
    twice += cross(p[n], p[(n + 1) % p.size()]);
  return twice / 2;
}

Point2 centroid(const Polygon& p) {
  if (p.empty())
    return {};
  const FanSums s = fan_sums(p);
  if (s.twice == 0)
    return s.o;
  return {s.o.y + s.my / (3 * s.twice), s.o.z + s.mz / (3 * s.twice)};
}

AreaMoments second_moments(const Polygon& p) {
  if (p.size() < 3)
    return {};
  // About o, then moved to the centroid (parallel axes).
  const FanSums s = fan_sums(p);
  const double A = s.twice / 2;
  if (A == 0)
    return {};
  const double dy = s.my / (3 * s.twice), dz = s.mz / (3 * s.twice);
  return {s.yy / 12 - A * dy * dy, s.zz / 12 - A * dz * dz, s.yz / 24 - A * dy * dz};
}

Polygon clip(const Polygon& p, Point2 normal, double offset) {
  Polygon out;
  const std::size_t n = p.size();
  for (std::size_t m = 0; m < n; ++m) {
    const Point2 a = p[m], b = p[(m + 1) % n];
    const double da = normal.y * a.y + normal.z * a.z - offset;
    const double db = normal.y * b.y + normal.z * b.z - offset;
    if (da <= 0)
      out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double t = da / (da - db);
      out.push_back({a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
    }
  }
  return out;
}

Polygon clip_to_box(const Polygon& p, double y0, double y1, double z0, double z1) {
  Polygon q = clip(p, {1, 0}, y1);
  q = clip(q, {-1, 0}, -y0);
  q = clip(q, {0, 1}, z1);
  return clip(q, {0, -1}, -z0);
}

double length_inside(const Polygon& p, Point2 a, Point2 b) {
  // Cyrus-Beck: inside a counter-clockwise convex polygon is left of every edge.
  const Point2 d = minus(b, a);
  double t0 = 0, t1 = 1;
  for (std::size_t m = 0; m < p.size() && t0 < t1; ++m) {
    const Point2 e = minus(p[(m + 1) % p.size()], p[m]);
    const double start = cross(e, minus(a, p[m])), rate = cross(e, d);
    if (rate == 0) {
      if (start < 0)
        return 0;
      continue;
    }
    const double t = -start / rate;
    if (rate > 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return t1 > t0 ? (t1 - t0) * std::hypot(d.y, d.z) : 0;
}

StillLiquid still_liquid(const TankSection& s, double depth, double gravity_y, double gravity_z) {
  check_section(s);
  if (!(depth > 0 && depth <= s.height))
    throw std::invalid_argument("the still-liquid depth must lie in (0, height]");
  const double g = std::hypot(gravity_y, gravity_z);
  if (!(g > 0) || !std::isfinite(g))
    throw std::invalid_argument("the apparent gravity must be finite and non-zero");
  const Polygon section = outline(s);
  const double target = area(clip(section, {0, 1}, depth));
  const Point2 up{-gravity_y / g, -gravity_z / g};
  double lo = INFINITY, hi = -INFINITY;
  for (const Point2& v : section) {
    lo = std::min(lo, up.y * v.y + up.z * v.z);
    hi = std::max(hi, up.y * v.y + up.z * v.z);
  }
  // The area below the plane grows monotonically with its offset: bisection to round-off.
  for (int n = 0; n < 200 && hi - lo > 1e-15 * (1 + std::abs(hi)); ++n) {
    const double mid = (lo + hi) / 2;
    (area(clip(section, up, mid)) < target ? lo : hi) = mid;
  }
  StillLiquid liquid;
  liquid.surface_offset = (lo + hi) / 2;
  liquid.shape = clip(section, up, liquid.surface_offset);
  liquid.area = area(liquid.shape);
  liquid.centroid = centroid(liquid.shape);
  return liquid;
}

CutCells cut_cells(const TankSection& s, int ny, int nz) {
  check_section(s);
  if (ny < 1 || nz < 1)
    throw std::invalid_argument("a grid needs at least one cell per axis");
  const Polygon section = outline(s);
  const double dy = s.breadth / ny, dz = s.height / nz;
  auto yf = [&](int j) { return j == ny ? s.breadth / 2 : -s.breadth / 2 + j * dy; };
  auto zf = [&](int k) { return k == nz ? s.height : k * dz; };
  CutCells c;
  c.ny = ny;
  c.nz = nz;
  c.cell.assign(std::size_t(ny) * nz, 0);
  c.y_face.assign(std::size_t(ny + 1) * nz, 0);
  c.z_face.assign(std::size_t(ny) * (nz + 1), 0);
  for (int j = 1; j <= ny; ++j)
    for (int k = 1; k <= nz; ++k) {
      const double inside = area(clip_to_box(section, yf(j - 1), yf(j), zf(k - 1), zf(k)));
      c.cell[(j - 1) * nz + (k - 1)] = snapped(inside / (dy * dz));
    }
  // The faces on the bounding rectangle are walls (zero from the assignment); the interior ones
  // open by the length of them inside the section.
  for (int j = 1; j < ny; ++j)
    for (int k = 1; k <= nz; ++k)
      c.y_face[j * nz + (k - 1)] =
          snapped(length_inside(section, {yf(j), zf(k - 1)}, {yf(j), zf(k)}) / dz);
  for (int j = 1; j <= ny; ++j)
    for (int k = 1; k < nz; ++k)
      c.z_face[(j - 1) * (nz + 1) + k] =
          snapped(length_inside(section, {yf(j - 1), zf(k)}, {yf(j), zf(k)}) / dy);
  return c;
}

slosh::CutGeometry cut_geometry(const TankSection& section, int ny, int nz, int tank_index) {
  const CutCells cut = cut_cells(section, ny, nz);
  const Polygon boundary = outline(section);
  const double dy = section.breadth / ny, dz = section.height / nz;
  const double tolerance = 1e-9 * std::max(section.breadth, section.height);
  // An edge of a cell's open part is a wall where it lies along an edge of the section.
  auto on_boundary = [&](Point2 p, Point2 q) {
    for (std::size_t e = 0; e < boundary.size(); ++e) {
      const Point2 a = boundary[e], b = boundary[(e + 1) % boundary.size()];
      const double length = std::hypot(b.y - a.y, b.z - a.z);
      auto distance = [&](Point2 r) {
        return std::abs((b.y - a.y) * (r.z - a.z) - (b.z - a.z) * (r.y - a.y)) / length;
      };
      if (distance(p) <= tolerance && distance(q) <= tolerance)
        return true;
    }
    return false;
  };
  slosh::CutGeometry g;
  g.tank = tank_index;
  g.y_face = cut.y_face;
  g.z_face = cut.z_face;
  for (int j = 1; j <= ny; ++j)
    for (int k = 1; k <= nz; ++k) {
      const double open = cut.cell_at(j, k);
      if (open >= 1)
        continue;
      slosh::CutCell c;
      c.j = j;
      c.k = k;
      c.open = open;
      if (open > 0) {
        const double y0 = -0.5 * section.breadth + (j - 1) * dy, z0 = (k - 1) * dz;
        const Polygon part = clip_to_box(boundary, y0, y0 + dy, z0, z0 + dz);
        for (std::size_t v = 0; v < part.size(); ++v) {
          c.outline.push_back({part[v].y, part[v].z});
          c.wall.push_back(on_boundary(part[v], part[(v + 1) % part.size()]));
        }
      }
      g.cells.push_back(c);
    }
  return g;
}

} // namespace shipslosh::tank

// The cross-section of a prismatic tank (normal to x, the LNG-carrier shape): a breadth x height
// rectangle whose four corners are cut by lower and upper chamfers, symmetric port and starboard.
// Exact polygon geometry on it: areas, centroids, the liquid at rest under any apparent gravity,
// and the cut-cell geometry of a grid laid over it (the fraction of each cell and of each face
// that lies inside the section; docs/references.md §6).
#pragma once

#include "kernels/slosh/api.hpp"

#include <vector>

namespace shipslosh::tank {

// A point of the (y, z) plane of the tank frame: origin at the centre of the tank bottom.
struct Point2 {
  double y = 0, z = 0;
};

// A convex polygon, its vertices counter-clockwise in (y, z).
using Polygon = std::vector<Point2>;

// A corner cut: `width` along y from the side wall, `height` along z from the bottom (lower) or
// the roof (upper). Both zero: no cut.
struct Chamfer {
  double width = 0, height = 0;
};

struct TankSection {
  double breadth = 1, height = 1; // [m]
  Chamfer lower, upper;
};

// Throws std::invalid_argument saying which dimension is out of range: a chamfer with one side
// zero and the other not, chamfers wider than half the breadth, or lower and upper chamfers
// that overlap along the height.
void check_section(const TankSection& section);

// The section's outline, counter-clockwise from the starboard end of the bottom (the tank frame's
// y points to port); a chamfer of zero size adds no vertex.
Polygon outline(const TankSection& section);

// The chamfers' walls as edges of the outline, from `from` to `to` counter-clockwise (the liquid
// on their left): lower port, upper port, upper starboard, lower starboard, those of non-zero
// size only.
struct ChamferWall {
  const char* name;
  Point2 from, to;
};
std::vector<ChamferWall> chamfer_walls(const TankSection& section);

double area(const Polygon& polygon);
Point2 centroid(const Polygon& polygon); // of the area; the first vertex when the area is zero

// The second moments of a polygon's area about its centroid: yy = int (y - yc)^2 dA,
// zz = int (z - zc)^2 dA, yz = int (y - yc)(z - zc) dA [m^4]. What a prism of liquid of that
// section needs for its rotational inertia (host/ship/ship_model.hpp).
struct AreaMoments {
  double yy = 0, zz = 0, yz = 0;
};
AreaMoments second_moments(const Polygon& polygon);

// The part of a convex polygon where normal.y * y + normal.z * z <= offset.
Polygon clip(const Polygon& polygon, Point2 normal, double offset);
// The part of a convex polygon inside [y0, y1] x [z0, z1].
Polygon clip_to_box(const Polygon& polygon, double y0, double y1, double z0, double z1);
// The length of the segment from a to b that lies inside a convex polygon.
double length_inside(const Polygon& polygon, Point2 a, Point2 b);

// The liquid of a section at rest when its free surface is normal to the apparent gravity
// (gravity_y, gravity_z) (tank axes) and it holds the volume that fills the upright section to
// `depth`: its polygon, its area (per unit length), its centroid, and the surface's height
// along the upward normal, up . p = surface_offset with up = -gravity / |gravity|.
struct StillLiquid {
  Polygon shape;
  double area = 0;
  Point2 centroid;
  double surface_offset = 0;
};
StillLiquid still_liquid(const TankSection& section, double depth, double gravity_y,
                         double gravity_z);

// The cut-cell geometry of a grid of ny x nz equal cells over the section's bounding
// rectangle, cell (j, k) = (1..ny, 1..nz) as in the sloshing grid: the fraction of each cell's
// area inside the section (its volume fraction, the same for every x slice of a prismatic tank)
// and of each face's length (its aperture). Row-major, j slowest:
//   cell(j, k) at (j - 1) * nz + (k - 1),
//   y-face between cells j and j + 1 (j = 0..ny) at j * nz + (k - 1),
//   z-face between cells k and k + 1 (k = 0..nz) at (j - 1) * (nz + 1) + k.
// An x-face of a prismatic tank has the aperture of its cell: x_face == cell.
struct CutCells {
  int ny = 0, nz = 0;
  std::vector<double> cell, y_face, z_face;
  double cell_at(int j, int k) const { return cell[(j - 1) * nz + (k - 1)]; }
  double y_face_at(int j, int k) const { return y_face[j * nz + (k - 1)]; }
  double z_face_at(int j, int k) const { return z_face[(j - 1) * (nz + 1) + k]; }
};
CutCells cut_cells(const TankSection& section, int ny, int nz);

// The cut cells of a grid of ny x nz cells across the section as the sloshing core takes them
// (kernels/slosh/api.hpp), for entry `tank_index` of a batch: the apertures above, and for each
// cell not whole its open part and which of that part's edges are walls.
slosh::CutGeometry cut_geometry(const TankSection& section, int ny, int nz, int tank_index);

} // namespace shipslosh::tank

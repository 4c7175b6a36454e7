// Panel meshes of a hull's wetted surface: flat quadrilaterals and triangles, normals out of the
// body into the fluid, the calm waterline at z = 0.
// Depends on nothing else in shipslosh.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipslosh::mesh {

using Point = std::array<double, 3>;

// A panel's vertices (indices into PanelMesh::vertices), counter-clockwise seen from the fluid;
// a triangle repeats its last vertex (v[3] == v[2]).
using Panel = std::array<int, 4>;

struct PanelMesh {
  std::vector<Point> vertices;
  std::vector<Panel> panels;
  bool symmetric_y = false; // only y >= 0 is meshed; the y < 0 half is its mirror image
  bool symmetric_x = false; // only x >= 0 is meshed; likewise

  std::size_t size() const { return panels.size(); }
};

// Geometry of one flat panel.
struct PanelGeometry {
  Point centroid{};
  Point normal{}; // unit, out of the body
  double area = 0;
};

PanelGeometry panel_geometry(const PanelMesh& mesh, std::size_t panel);

// An unusable mesh: says which panel (or line of the file) and why.
class MeshError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Generators (full bodies, no symmetry; `symmetrize` below keeps one half or quarter).
// Box of length L (x), breadth B (y) and draft T, centred on the origin in x and y.
PanelMesh box(double L, double B, double T, int nx, int ny, int nz);
// Vertical circular cylinder of radius R and draft T: n_theta panels round, n_z down the side,
// n_r rings on the bottom (the centre ring of triangles); `graded` refines towards the bottom
// corner (and the waterline) by cosine spacing.
PanelMesh vertical_cylinder(double R, double T, int n_theta, int n_z, int n_r, bool graded = false);
// Floating hemisphere of radius R (the lower half of a sphere centred on the waterline).
PanelMesh hemisphere(double R, int n_theta, int n_phi);
// Sphere of radius R centred on the origin (for problems without a free surface): a cubed
// sphere of 6 m^2 near-square panels (the quads are not exactly planar; the panel method uses
// their mean plane).
PanelMesh sphere(double R, int m);
// The lower half of that cubed sphere (m even, so that panel edges lie on the waterline): a
// floating hemisphere of 3 m^2 panels without a pole.
PanelMesh cubed_hemisphere(double R, int m);
// A parametric ship hull of length L, beam B, draft T, block and midship coefficients Cb, Cm:
// superelliptic sections |y / b(x)|^n + |z / T|^n = 1 (n from Cm) under a superelliptic
// waterline |2x / L|^p + |2y / B|^p = 1 (p from the prismatic coefficient Cp = Cb / Cm), which
// gives exactly Cb and Cm; convex, with vertical knife ends. Origin at midship on the waterline.
// nx panels along the length (clustered towards the ends), ns round each half-section (equal arc
// length). Cm in (0.5, 1), Cb / Cm in (0.5, 1).
PanelMesh ship_hull(double L, double B, double T, double Cb, double Cm, int nx, int ns);
// The exponent n of a superellipse whose area is `fraction` of its bounding rectangle's.
double superellipse_exponent(double fraction);
// Keeps the panels with y >= 0 (and x >= 0 when `also_x`), marking the symmetry; the mesh must be
// symmetric and have panel edges on the symmetry planes.
PanelMesh symmetrize(const PanelMesh& full, bool also_x);
// The interior free surface of a surface-piercing body (its waterplane inside the waterline, at
// z = 0), for removing irregular frequencies: quadrilaterals in strips along x (triangles where
// a strip ends in a point), normals up (+z), panels of about `panel_size` [m]. The waterline is
// taken from the body's boundary edges at z = 0 (a full body, not a half); each station across
// must cut it in one interval (monohulls, cylinders, spheres, barges). Throws MeshError for a
// body without a waterline or with a waterline it cannot fill.
PanelMesh waterplane_lid(const PanelMesh& full_body, double panel_size);

// Whether the body is its own mirror image in y = 0 (marked so, or every panel has a mirror
// panel of the same area): then its excitation at heading -beta is that at beta with sway, roll
// and yaw reversed. Tolerance 1e-6 of the body's size.
bool mirror_symmetric_y(const PanelMesh& mesh);
// The same for the plane x = 0 (axis 0) or y = 0 (axis 1).
bool mirror_symmetric(const PanelMesh& mesh, int axis);
// The depth of the mesh's deepest vertex below z = 0 [m] (0 for a mesh above it).
double draft(const PanelMesh& mesh);

// Readers and a writer. WAMIT .gdf (ULEN GRAV / ISX ISY / NPAN / 4 vertices per panel) and
// Nemoh .dat (nodes, then panels, each list ended by a zero line); STL, ASCII or binary.
PanelMesh read_gdf(const std::string& path);
void write_gdf(const PanelMesh& mesh, const std::string& path);
PanelMesh read_nemoh(const std::string& path);
PanelMesh read_stl(const std::string& path);
// By file extension (.gdf, .dat, .stl).
PanelMesh read_mesh(const std::string& path);

// What a check found, for the summary printed after reading.
struct MeshReport {
  std::size_t panels = 0, triangles = 0;
  std::size_t above_waterline = 0; // panels with a vertex above z = tolerance
  std::size_t degenerate = 0;      // area below tolerance^2
  bool normals_inward = false;     // the enclosed volume came out negative
  double wetted_area = 0;
  std::string summary() const;
};

// Checks a wetted-surface mesh. Throws MeshError for degenerate panels, panels above the
// waterline (unless `clip_above` removes them) and inward normals (unless `fix_normals` flips
// them); returns what it found and, through `mesh`, the repaired mesh.
MeshReport check_mesh(PanelMesh& mesh, bool clip_above = false, bool fix_normals = false,
                      double tolerance = 1e-9);

} // namespace shipslosh::mesh

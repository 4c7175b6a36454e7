#include "host/hydro/hydrostatics.hpp"

#include <cmath>

namespace shipslosh::hydro {

mesh::PanelMesh unfold(const mesh::PanelMesh& m) {
  mesh::PanelMesh full = m;
  full.symmetric_x = full.symmetric_y = false;
  auto mirror = [&](int axis) {
    const std::size_t n = full.panels.size();
    for (std::size_t p = 0; p < n; ++p) {
      mesh::Panel q;
      const mesh::Panel& src = full.panels[p];
      // A mirror image reverses the orientation: reverse the vertex order to keep n outward, and
      // keep the diagonal v0-v2 (a warped quad's centroid and mean plane are taken from the two
      // triangles it splits into), so the mirror panel is exactly the image of its original.
      const bool triangle = src[3] == src[2];
      const int order_quad[4] = {2, 1, 0, 3}, order_tri[4] = {2, 1, 0, 0};
      for (int k = 0; k < 4; ++k) {
        mesh::Point v = full.vertices[src[triangle ? order_tri[k] : order_quad[k]]];
        v[axis] = -v[axis];
        full.vertices.push_back(v);
        q[k] = int(full.vertices.size()) - 1;
      }
      if (triangle)
        q[3] = q[2];
      full.panels.push_back(q);
    }
  };
  if (m.symmetric_y)
    mirror(1);
  if (m.symmetric_x)
    mirror(0);
  return full;
}

Hydrostatics compute_hydrostatics(const mesh::PanelMesh& input) {
  const mesh::PanelMesh m = unfold(input);
  Hydrostatics h;
  double vx2 = 0, vy2 = 0, vz2 = 0; // integrals of x^2 n_x / 2 etc.
  double sx = 0, sy = 0;            // waterplane first moments
  for (std::size_t p = 0; p < m.panels.size(); ++p) {
    const mesh::Panel& q = m.panels[p];
    const mesh::PanelGeometry g = mesh::panel_geometry(m, p);
    h.wetted_area += g.area;
    for (int c = 0; c < 3; ++c)
      h.normal_integral[c] += g.normal[c] * g.area;
    // Triangles (a, b, c) and (a, c, d); on each, the mean over the edge midpoints integrates
    // quadratics exactly.
    const mesh::Point& a = m.vertices[q[0]];
    const mesh::Point* tri[2][3] = {{&a, &m.vertices[q[1]], &m.vertices[q[2]]},
                                    {&a, &m.vertices[q[2]], &m.vertices[q[3]]}};
    for (auto& t : tri) {
      const mesh::Point &p0 = *t[0], &p1 = *t[1], &p2 = *t[2];
      const mesh::Point e1{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
      const mesh::Point e2{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      // Area vector of the triangle (its normal times its area), oriented like the panel.
      const mesh::Point s{0.5 * (e1[1] * e2[2] - e1[2] * e2[1]),
                          0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
                          0.5 * (e1[0] * e2[1] - e1[1] * e2[0])};
      const mesh::Point* mids_src[3][2] = {{&p0, &p1}, {&p1, &p2}, {&p2, &p0}};
      for (auto& e : mids_src) {
        const mesh::Point mid{0.5 * ((*e[0])[0] + (*e[1])[0]), 0.5 * ((*e[0])[1] + (*e[1])[1]),
                              0.5 * ((*e[0])[2] + (*e[1])[2])};
        const double w = 1.0 / 3; // each midpoint carries a third of the triangle
        const double x = mid[0], y = mid[1], z = mid[2];
        h.volume += w * z * s[2];
        vx2 += w * 0.5 * x * x * s[0];
        vy2 += w * 0.5 * y * y * s[1];
        vz2 += w * 0.5 * z * z * s[2];
        // The waterplane closes the wetted surface: its integrals are minus the wetted ones of
        // functions whose z-derivative vanishes (closed-surface integral of f n_z = int df/dz).
        h.waterplane_area -= w * s[2];
        sx -= w * x * s[2];
        sy -= w * y * s[2];
        h.waterplane_iyy -= w * x * x * s[2];
        h.waterplane_ixx -= w * y * y * s[2];
        h.waterplane_ixy -= w * x * y * s[2];
      }
    }
  }
  if (h.volume > 0) {
    h.centre_of_buoyancy = {vx2 / h.volume, vy2 / h.volume, vz2 / h.volume};
  }
  if (h.waterplane_area > 0) {
    h.centre_of_flotation = {sx / h.waterplane_area, sy / h.waterplane_area};
    const double xf = h.centre_of_flotation[0], yf = h.centre_of_flotation[1];
    if (h.volume > 0) {
      h.bm_transverse = (h.waterplane_ixx - h.waterplane_area * yf * yf) / h.volume;
      h.bm_longitudinal = (h.waterplane_iyy - h.waterplane_area * xf * xf) / h.volume;
    }
  }
  return h;
}

Eigen::Matrix<double, 6, 6> restoring_matrix(const Hydrostatics& h, const MassProperties& m,
                                             double rho, double g) {
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  const double rg = rho * g;
  const double sx = h.waterplane_area * h.centre_of_flotation[0];
  const double sy = h.waterplane_area * h.centre_of_flotation[1];
  const auto& b = h.centre_of_buoyancy;
  const auto& G = m.centre_of_gravity;
  c(2, 2) = rg * h.waterplane_area;
  c(2, 3) = c(3, 2) = rg * sy;
  c(2, 4) = c(4, 2) = -rg * sx;
  c(3, 3) = rg * (h.waterplane_ixx + h.volume * b[2]) - m.mass * g * G[2];
  c(3, 4) = c(4, 3) = -rg * h.waterplane_ixy;
  c(3, 5) = -rg * h.volume * b[0] + m.mass * g * G[0];
  c(4, 4) = rg * (h.waterplane_iyy + h.volume * b[2]) - m.mass * g * G[2];
  c(4, 5) = -rg * h.volume * b[1] + m.mass * g * G[1];
  return c;
}

std::array<double, 2> metacentric_heights(const Hydrostatics& h, double z_g) {
  const double kb = h.centre_of_buoyancy[2];
  return {h.bm_transverse + kb - z_g, h.bm_longitudinal + kb - z_g};
}

} // namespace shipslosh::hydro

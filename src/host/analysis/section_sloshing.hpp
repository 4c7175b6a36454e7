// Linear sloshing modes of the liquid in a prismatic tank's section of any chamfers (host/tank/
// section.hpp), by finite elements on the exact section (docs/references.md §6): the independent
// reference the sloshing core's chamfered tanks are checked against.
#pragma once

#include "host/tank/section.hpp"

#include <vector>

namespace shipslosh::analysis {

struct SectionMode {
  double frequency = 0;       // omega [rad/s]
  bool antisymmetric = false; // odd in y: a mode that rolls and sways the tank
  // The mode's free-surface elevation at the surface's nodes, y from starboard to port,
  // scaled to 1 at its largest (its sign: positive at the port end, or the centre if zero there).
  std::vector<double> surface_y, elevation;
  // The elevation at y, linear between the nodes (0 outside the surface).
  double elevation_at(double y) const;
};

// The element mesh: `across` elements along y (even, so that the mesh is symmetric) and `up`
// rows along z, laid on the section so that its sides follow the walls and chamfers exactly.
struct SectionMesh {
  int across = 64, up = 32;
};

// The lowest `count` sloshing modes of the upright section filled to `depth`: the eigenproblem
// of potential flow, lap(phi) = 0 in the liquid, d(phi)/dn = 0 on the walls and
// d(phi)/dz = (omega^2 / g) phi on the free surface z = depth, in linear triangles, the interior
// condensed onto the surface. The frequencies converge at second order in the element size.
//
// A prismatic tank of length L (the section uniform along x, end walls at x = 0 and L) has the
// modes phi = cos(kx x) psi(y, z), kx = m pi / L, whose psi solves the section's problem with
// lap(psi) = kx^2 psi: `wavenumber_x` = kx gives them (0: the section's own, 2-D modes). At
// kx = 0 the constant (omega = 0) is not a mode and is left out; at kx > 0 the lowest mode is
// the m-th longitudinal one, uniform across a rectangle.
std::vector<SectionMode> section_modes(const tank::TankSection& section, double depth, double g,
                                       int count, SectionMesh mesh = {}, double wavenumber_x = 0);

} // namespace shipslosh::analysis

#include "host/tank/setup.hpp"

#include "host/tank/section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipslosh::tank {

namespace {

// The cell (1-based) whose extent holds coordinate x of an axis from -length/2 to length/2.
int cell_index(double x, double length, int n) {
  const int i = int(std::floor((x + 0.5 * length) / (length / n))) + 1;
  return std::clamp(i, 1, n);
}

// A sensor's rectangle on a chamfer cut along the cells its slope crosses: each piece the part
// of the rectangle over one cut cell's wall edge, between the cell's x faces.
std::vector<slosh::SensorPiece> chamfer_sensor_pieces(const config::TankSpec& t,
                                                      const config::PressureProbeSpec& p,
                                                      int tank_index) {
  const ChamferWall wall = chamfer_walls(section_of(t)).at(std::size_t(p.chamfer));
  const double hx = t.length / t.cells[0], hy = t.breadth / t.cells[1], hz = t.height / t.cells[2];
  const double ly = wall.to.y - wall.from.y, lz = wall.to.z - wall.from.z;
  const double length = std::hypot(ly, lz), uy = ly / length, uz = lz / length;
  // The rectangle's ends along the slope, and its span along x.
  const double along = (p.position[1] - wall.from.y) * uy + (p.position[2] - wall.from.z) * uz;
  const Point2 start{wall.from.y + (along - 0.5 * p.size[1]) * uy,
                     wall.from.z + (along - 0.5 * p.size[1]) * uz};
  const double x0 = p.position[0] - 0.5 * p.size[0], x1 = p.position[0] + 0.5 * p.size[0];
  const double area = p.size[0] * p.size[1];
  std::vector<slosh::SensorPiece> pieces;
  for (int i = 1; i <= t.cells[0]; ++i) {
    const double cell_x0 = -0.5 * t.length + (i - 1) * hx;
    const double lo_x = std::max(cell_x0, x0), hi_x = std::min(cell_x0 + hx, x1);
    if (hi_x - lo_x <= 1e-12 * p.size[0])
      continue;
    for (int j = 1; j <= t.cells[1]; ++j)
      for (int k = 1; k <= t.cells[2]; ++k) {
        // The part of the slope's segment [0, size] from `start` inside the cell (slabs).
        const double y0 = -0.5 * t.breadth + (j - 1) * hy, z0 = (k - 1) * hz;
        double s0 = 0, s1 = p.size[1];
        for (const auto& [origin, direction, low, high] :
             {std::array<double, 4>{start.y, uy, y0, y0 + hy},
              std::array<double, 4>{start.z, uz, z0, z0 + hz}}) {
          const double a = (low - origin) / direction, b = (high - origin) / direction;
          s0 = std::max(s0, std::min(a, b));
          s1 = std::min(s1, std::max(a, b));
        }
        if (s1 - s0 <= 1e-12 * p.size[1])
          continue;
        slosh::SensorPiece piece;
        piece.cell = {tank_index, i, j, k};
        piece.weight = (hi_x - lo_x) * (s1 - s0) / area;
        const double mid = 0.5 * (s0 + s1);
        piece.offset = {0.5 * (lo_x + hi_x) - (cell_x0 + 0.5 * hx),
                        start.y + mid * uy - (y0 + 0.5 * hy), start.z + mid * uz - (z0 + 0.5 * hz)};
        piece.half_width = 0.5 * (s1 - s0) * uy;
        piece.half_height = 0.5 * (s1 - s0) * uz;
        piece.on_cut_cell = true;
        pieces.push_back(piece);
      }
  }
  return pieces;
}

// A sensor's rectangle cut along the faces of the wall cells it covers.
std::vector<slosh::SensorPiece> sensor_pieces(const config::TankSpec& t,
                                              const config::PressureProbeSpec& p, int tank_index) {
  if (p.chamfer >= 0)
    return chamfer_sensor_pieces(t, p, tank_index);
  const std::array<double, 3> size{t.length, t.breadth, t.height};
  const std::array<double, 3> lower{-0.5 * t.length, -0.5 * t.breadth, 0};
  std::array<double, 3> h;
  for (int a = 0; a < 3; ++a)
    h[a] = size[a] / t.cells[a];
  const int normal = p.wall_axis;
  std::array<int, 2> along{};
  for (int a = 0, n = 0; a < 3; ++a)
    if (a != normal)
      along[n++] = a;
  std::array<std::array<double, 2>, 2> span; // the rectangle along each wall axis
  for (int n = 0; n < 2; ++n)
    span[n] = {p.position[along[n]] - 0.5 * p.size[n], p.position[along[n]] + 0.5 * p.size[n]};
  const double area = p.size[0] * p.size[1];
  std::vector<slosh::SensorPiece> pieces;
  std::array<int, 3> cell{};
  cell[normal] = p.wall_side < 0 ? 1 : t.cells[normal];
  for (cell[along[0]] = 1; cell[along[0]] <= t.cells[along[0]]; ++cell[along[0]])
    for (cell[along[1]] = 1; cell[along[1]] <= t.cells[along[1]]; ++cell[along[1]]) {
      slosh::SensorPiece piece;
      double overlap_area = 1;
      for (int n = 0; n < 2; ++n) {
        const int a = along[n];
        const double cell_lo = lower[a] + (cell[a] - 1) * h[a], cell_hi = cell_lo + h[a];
        const double lo = std::max(cell_lo, span[n][0]), hi = std::min(cell_hi, span[n][1]);
        overlap_area *= std::max(0.0, hi - lo);
        piece.offset[a] = 0.5 * (lo + hi) - (cell_lo + 0.5 * h[a]);
        if (a == 2)
          piece.half_height = 0.5 * (hi - lo);
      }
      if (overlap_area <= 1e-12 * area)
        continue;
      piece.offset[normal] = p.wall_side * 0.5 * h[normal];
      piece.weight = overlap_area / area;
      piece.cell = {tank_index, cell[0], cell[1], cell[2]};
      pieces.push_back(piece);
    }
  return pieces;
}

} // namespace

slosh::GridShape grid_shape(const config::TankSpec& t, int batch) {
  slosh::GridShape shape;
  shape.nb = batch;
  shape.nx = t.cells[0];
  shape.ny = t.cells[1];
  shape.nz = t.cells[2];
  shape.lx = t.length;
  shape.ly = t.breadth;
  shape.lz = t.height;
  return shape;
}

slosh::FluidParameters fluid_parameters(const config::FluidSpec& fluid) {
  return slosh::FluidParameters{fluid.density, fluid.viscosity};
}

slosh::PressureSolverSettings pressure_settings(const config::SolverSpec& solver) {
  slosh::PressureSolverSettings p;
  p.tolerance = solver.pressure_tolerance;
  p.max_iterations = solver.pressure_max_iterations;
  p.preconditioner = solver.pressure_preconditioner == config::PressurePreconditioner::jacobi
                         ? slosh::Preconditioner::jacobi
                         : slosh::Preconditioner::multigrid;
  return p;
}

slosh::TimeStepSettings step_settings(const config::SolverSpec& solver) {
  slosh::TimeStepSettings s;
  s.cfl = solver.cfl;
  s.gravity_cfl = solver.gravity_cfl;
  s.max_dt = solver.max_dt;
  s.min_dt = solver.min_dt;
  s.advection = solver.momentum_advection == config::MomentumAdvection::upwind
                    ? slosh::Advection::upwind
                    : slosh::Advection::tvd;
  return s;
}

std::string batch_key(const config::TankSpec& t) {
  std::ostringstream key;
  key.precision(17);
  key << t.cells[0] << "x" << t.cells[1] << "x" << t.cells[2] << ":" << t.length << "," << t.breadth
      << "," << t.height;
  // Chamfered tanks batch only with tanks of the same section: a batch with cut cells takes
  // their code path for all its tanks.
  if (t.chamfered())
    key << ":chamfers " << t.lower_chamfer.width << "," << t.lower_chamfer.height << ","
        << t.upper_chamfer.width << "," << t.upper_chamfer.height;
  return key.str();
}

std::vector<slosh::FacePatch> member_patches(const config::TankSpec& t, int tank_index) {
  const std::array<double, 3> lower{-0.5 * t.length, -0.5 * t.breadth, 0};
  const std::array<double, 3> size{t.length, t.breadth, t.height};
  std::vector<slosh::FacePatch> out;
  auto patch = [&](const config::MemberSpec& m, const config::PlateRegion& r, bool open) {
    slosh::FacePatch p;
    p.tank = tank_index;
    p.axis = m.normal;
    const double h = size[m.normal] / t.cells[m.normal];
    p.face = int(std::lround((m.at - lower[m.normal]) / h));
    for (int a = 0; a < 3; ++a) {
      if (a == m.normal)
        continue;
      // Cells whose centres lie inside the interval.
      const double ha = size[a] / t.cells[a];
      p.lo[a] = int(std::ceil((r.extent[a][0] - lower[a]) / ha - 0.5)) + 1;
      p.hi[a] = int(std::floor((r.extent[a][1] - lower[a]) / ha - 0.5)) + 1;
      p.lo[a] = std::max(p.lo[a], 1);
      p.hi[a] = std::min(p.hi[a], t.cells[a]);
    }
    p.open = open;
    out.push_back(p);
  };
  for (const auto& m : t.members) {
    patch(m, m.region, false);
    for (const auto& o : m.openings)
      patch(m, o, true);
  }
  return out;
}

ProbeCells probe_cells(const config::TankSpec& t, int tank_index) {
  ProbeCells cells;
  for (const auto& p : t.wave_probes)
    cells.wave.push_back({tank_index, cell_index(p.x, t.length, t.cells[0]),
                          cell_index(p.y, t.breadth, t.cells[1]), 1});
  const double dz = t.height / t.cells[2];
  for (const auto& p : t.pressure_probes) {
    slosh::PressureProbe probe;
    probe.cell = {tank_index, cell_index(p.position[0], t.length, t.cells[0]),
                  cell_index(p.position[1], t.breadth, t.cells[1]),
                  std::clamp(int(std::floor(p.position[2] / dz)) + 1, 1, t.cells[2])};
    if (p.sensor())
      probe.pieces = sensor_pieces(t, p, tank_index);
    cells.pressure.push_back(probe);
  }
  return cells;
}

TankSection section_of(const config::TankSpec& t) {
  TankSection s;
  s.breadth = t.breadth;
  s.height = t.height;
  s.lower = {t.lower_chamfer.width, t.lower_chamfer.height};
  s.upper = {t.upper_chamfer.width, t.upper_chamfer.height};
  return s;
}

slosh::CutGeometry cut_geometry(const config::TankSpec& t, int tank_index) {
  return cut_geometry(section_of(t), t.cells[1], t.cells[2], tank_index);
}

std::unique_ptr<slosh::TankBatch>
make_tank_batch(const std::vector<const config::TankSpec*>& tanks, const config::FluidSpec& fluid,
                const config::SolverSpec& solver,
                const std::vector<slosh::TankKinematics>& initial) {
  if (tanks.empty() || initial.size() != tanks.size())
    throw std::invalid_argument(
        "make_tank_batch: one initial kinematics per tank, at least one tank");
  const std::string key = batch_key(*tanks.front());
  std::vector<double> level;
  std::vector<slosh::FacePatch> patches;
  ProbeCells probes;
  for (std::size_t b = 0; b < tanks.size(); ++b) {
    const config::TankSpec& t = *tanks[b];
    if (batch_key(t) != key)
      throw std::invalid_argument("make_tank_batch: tanks of different shapes");
    level.push_back(t.filling * t.height);
    for (const auto& p : member_patches(t, int(b)))
      patches.push_back(p);
    const ProbeCells cells = probe_cells(t, int(b));
    probes.wave.insert(probes.wave.end(), cells.wave.begin(), cells.wave.end());
    probes.pressure.insert(probes.pressure.end(), cells.pressure.begin(), cells.pressure.end());
  }
  auto batch = std::make_unique<slosh::TankBatch>(grid_shape(*tanks.front(), int(tanks.size())),
                                                  fluid_parameters(fluid),
                                                  pressure_settings(solver), step_settings(solver));
  if (tanks.front()->chamfered()) {
    std::vector<slosh::CutGeometry> cuts;
    for (std::size_t b = 0; b < tanks.size(); ++b)
      cuts.push_back(cut_geometry(*tanks[b], int(b)));
    batch->set_cut_cells(cuts);
  }
  batch->fill(level, initial);
  batch->set_face_patches(patches);
  batch->set_probes(probes.wave, probes.pressure);
  return batch;
}

} // namespace shipslosh::tank

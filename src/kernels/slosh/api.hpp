// The sloshing core as host code sees it, without Kokkos: the grid's shape, the settings, the
// state and loads exchanged with the ship, and TankBatch, a batch of tanks advanced on the
// job's execution space (kernels/common/types.hpp: ExecSpace). Kernel code uses SloshSolver<Space>
// (kernels/slosh/solver.hpp) directly; host code (src/host) only this header, so that it compiles
// with the host compiler alone where Kokkos targets CUDA (docs/architecture.md, "Two compilers").
#pragma once

#include "kernels/common/portability.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipslosh::slosh {

// The grid of a batch of same-sized rectangular tanks (kernels/slosh/grid.hpp has the fields on
// it): cells i = 1..nx (likewise j, k); the tank frame's origin is the centre of the tank bottom.
struct GridShape {
  int nb = 1;                  // tanks in the batch
  int nx = 1, ny = 1, nz = 1;  // cells per axis; an axis with one cell is a 2-D tank
  Real lx = 1, ly = 1, lz = 1; // tank length, breadth, height [m]

  SHIPSLOSH_INLINE Real dx() const { return lx / nx; }
  SHIPSLOSH_INLINE Real dy() const { return ly / ny; }
  SHIPSLOSH_INLINE Real dz() const { return lz / nz; }
  SHIPSLOSH_INLINE Real cell_volume() const { return dx() * dy() * dz(); }
  SHIPSLOSH_INLINE int cells(int axis) const { return axis == 0 ? nx : (axis == 1 ? ny : nz); }
  SHIPSLOSH_INLINE Real xc(int i) const { return (i - Real(0.5)) * dx() - Real(0.5) * lx; }
  SHIPSLOSH_INLINE Real yc(int j) const { return (j - Real(0.5)) * dy() - Real(0.5) * ly; }
  SHIPSLOSH_INLINE Real zc(int k) const { return (k - Real(0.5)) * dz(); }
  SHIPSLOSH_INLINE Real xf(int i) const { return i * dx() - Real(0.5) * lx; }
  SHIPSLOSH_INLINE Real yf(int j) const { return j * dy() - Real(0.5) * ly; }
  SHIPSLOSH_INLINE Real zf(int k) const { return k * dz(); }
  long cells_per_tank() const { return long(nx) * ny * nz; }
};

struct FluidParameters {
  Real density = 1000; // [kg/m^3]
  Real viscosity = 0;  // kinematic [m^2/s]
};

enum class Advection {
  tvd,    // MUSCL with Koren's limiter: third order where the velocity is smooth, TVD at extrema
  upwind, // first order: its numerical viscosity |u| h / 2 makes the error first order in h
};

struct MultigridSettings {
  int smoothing_sweeps = 2; // red-black pairs before and after the coarse correction
  int coarsest_sweeps = 16; // red-black pairs on the coarsest level
  // Over-correction of piecewise-constant aggregation: 2 makes the PCG iteration count flat
  // under refinement (measured: 6 iterations at 50x30 and 200x120 in 2-D, 4 at 12x12x8 to
  // 48x48x32 in 3-D, tolerance 1e-10); 1 grows from 10 to 22 over the same 2-D grids.
  Real correction_scale = 2.0;
  int max_levels = 16;
  long coarsest_cells = 16; // stop coarsening below this many cells per tank
  // Levels of at most this many cells per tank (and all below them) run their part of the
  // V-cycle in one launch, a thread per tank (mg::tail_cycle); 0 launches every operation.
  long tail_cells = 1024;
  // The coarse levels only precondition: built from the operator of an earlier solve they stay
  // symmetric positive definite (see setup), and CG still stops at its tolerance. They are
  // rebuilt every this many solves, and for the solve after one that needed more iterations
  // than the first after the last rebuild; 1 rebuilds them for every solve. Measured: 8 leaves
  // the iteration counts of the benchmark tanks unchanged (docs/benchmarks.md).
  int rebuild_every = 8;
};

enum class Preconditioner { jacobi, multigrid };

struct PressureSolverSettings {
  Real tolerance = 1e-10; // on the RMS of dt * div(u) over liquid cells [-]
  int max_iterations = 5000;
  int check_every = 2; // residual read back to the host every this many iterations
  Preconditioner preconditioner = Preconditioner::multigrid;
  MultigridSettings multigrid;
  // Multigrid PCG as one team kernel per solve, a team per tank, barriers in place of launches
  // (false: a launch per operation, with the host checking convergence every check_every; on a
  // GPU also a batch of fewer tanks than its multiprocessors, which one team per tank would
  // leave idle: pressure.hpp, one_kernel_fills).
  bool one_kernel = true;
  // Start each solve from the pressure extrapolated from the last three sub-steps (false: from
  // the last pressure alone; kept to measure the one against the other).
  bool extrapolated_start = true;
};

// Kinematics of one tank frame, in tank (= ship) axes.
struct TankKinematics {
  std::array<Real, 3> apparent_gravity{0, 0, -9.81};  // T^T g - a_ref [m/s^2]
  std::array<Real, 3> angular_velocity{0, 0, 0};      // [rad/s]
  std::array<Real, 3> angular_acceleration{0, 0, 0};  // [rad/s^2]
  std::array<Real, 3> origin_from_reference{0, 0, 0}; // tank origin minus reference point [m]
  std::array<Real, 3> moment_point{0, 0, 0};          // moment reference, tank frame [m]
};

struct TankLoads {
  std::array<Real, 3> force{};    // on the tank from the liquid, tank axes [N]
  std::array<Real, 3> moment{};   // about moment_point [N m]
  Real volume = 0;                // liquid volume [m^3]
  std::array<Real, 3> centroid{}; // liquid centre of volume, tank frame [m]
};

struct TimeStepSettings {
  Real cfl = 0.3;           // advective Courant number per direction sweep
  Real gravity_cfl = 0.5;   // dt <= gravity_cfl * sqrt(h / |g_app|)
  Real max_dt = 1e-2;       // [s]
  Real min_dt = 1e-8;       // [s]: a stable step below this stops the run (a runaway flow)
  int extension_passes = 2; // gas-face layers filled by velocity extension
  Advection advection = Advection::tvd; // momentum advection scheme
};

struct StepStatistics {
  Real dt = 0; // the longest of the last launch's sub-steps (each tank takes its own)
  int pressure_iterations = 0;
  Real pressure_residual = 0;
  Real max_speed = 0;
};

// A plate that closes cell faces: the faces normal to `axis` at face index `face` (0..n along
// that axis; interior plates lie at 1..n-1) over the cell ranges [lo, hi] (1-based, inclusive) of
// the other two axes (the entry for `axis` itself is ignored). Openings are plates with
// `open = true`, applied after the closures of the same tank.
struct FacePatch {
  int tank = 0;
  int axis = 1;
  int face = 1;
  std::array<int, 3> lo{1, 1, 1}, hi{1, 1, 1};
  bool open = false;
};

// The cut-cell geometry of one tank of a prismatic (chamfered) shape, whose section normal to x
// is the same for every i (host/tank/section.hpp computes it; docs/architecture.md, "Cut
// cells"). Fractions are of a full cell's volume or face area.
struct CutCell {
  int j = 1, k = 1;
  Real open = 1; // the fraction of the cell's volume inside the tank
  // The cell's open part, counter-clockwise in (y, z) of the tank frame, and for each edge
  // (from vertex n to n + 1) whether it lies on the tank's boundary (a wall, not a face to a
  // neighbouring cell).
  std::vector<std::array<Real, 2>> outline;
  std::vector<bool> wall;
};
struct CutGeometry {
  int tank = 0;
  // Apertures, laid out as tank::CutCells: y-face between cells j and j + 1 (j = 0..ny) at
  // j * nz + (k - 1); z-face between k and k + 1 (k = 0..nz) at (j - 1) * (nz + 1) + k. The
  // x-faces of a prismatic tank take their cell's open fraction.
  std::vector<Real> y_face, z_face;
  std::vector<CutCell> cells; // every cell whose open fraction is below 1, closed ones included
};
// The most vertices of a cut cell's open part: a rectangle clipped by a convex section.
constexpr int cut_cell_max_vertices = 10;

struct ProbeCell {
  int tank = 0, i = 1, j = 1, k = 1;
};

// One piece of a pressure sensor's rectangle on a wall: the part on the wall face of one cell,
// or, on a chamfer, the part on the wall edge of one cut cell.
struct SensorPiece {
  ProbeCell cell;
  Real weight = 0;                     // its share of the sensor's area
  std::array<Real, 3> offset{0, 0, 0}; // its centroid from the cell's centre [m]
  Real half_height = 0;                // half its extent along z (0 on the bottom and the roof) [m]
  Real half_width = 0;                 // half its extent along y, signed as half_height's [m]
  bool on_cut_cell = false;            // on a chamfer (kernels/slosh/loads.hpp, read_probes)
};

// A pressure probe: the cell-centre pressure of `cell` (no pieces), or the mean pressure over a
// sensor's rectangle on a wall (its pieces; kernels/slosh/loads.hpp, read_probes).
struct PressureProbe {
  ProbeCell cell;
  std::vector<SensorPiece> pieces;
};

// Everything needed to continue a run exactly where it stopped (host copies; checkpoints).
struct SloshState {
  std::vector<Real> u, v, w, fraction, pressure;   // whole arrays, ghosts included, row-major
  std::vector<Real> pressure_prev, pressure_prev2; // the two sub-steps before (empty: as the later)
  std::vector<Real> kinematics;                    // (nb, kin::count) of the last sub-step
  std::vector<Real> load_step, load_prev;          // (nb, load::count)
  // Per tank: its last three sub-steps (newest first, 0 before the first) and the order of its
  // next transport sweeps.
  std::vector<Real> dt_step, dt_prev, dt_prev2;
  std::vector<int> sweep_parity;
  Real time = 0;
  long total_steps = 0, total_iterations = 0;
  // The multigrid preconditioner's coarse levels and rebuild cycle (MultigridPreconditioner::
  // save; empty: rebuilt at the next solve).
  std::vector<Real> preconditioner;
};

// The device memory one tank of this shape takes in a batch, counted from the solver's fields:
// per cell with its ghost layer, 22 Real fields of the step (SloshFields), 8 of the coupling
// iterations' backup, 6/7 of one for the multigrid's coarse levels (six fields on each level of
// an eighth of the one above), 8 flag bytes, and 11 ints per column; with cut cells 5 Real
// fields and a flag byte more (GeometryFields), and the cut cells' short lists.
std::size_t device_bytes_per_tank(const GridShape& shape, bool cut_cells = false);

// Thrown when the state becomes non-finite: the message says which tank and when.
class SolverDiverged : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Kinematics of every tank at time t (evaluated at each sub-step's start, see advance()).
using KinematicsAt = std::function<void(Real t, std::vector<TankKinematics>& out)>;
// Kinematics of one tank at time t: each tank of a batch takes its own sub-steps, so each is
// asked at its own times.
using TankKinematicsAt = std::function<TankKinematics(int tank, Real t)>;

// A batch of same-sized tanks on the job's execution space: SloshSolver<ExecSpace> behind a
// Kokkos-free interface (each call is the solver's own, documented in kernels/slosh/solver.hpp).
class TankBatch {
public:
  TankBatch(const GridShape& shape, const FluidParameters& fluid,
            const PressureSolverSettings& pressure, const TimeStepSettings& stepping);
  ~TankBatch();
  TankBatch(TankBatch&&) noexcept;
  TankBatch& operator=(TankBatch&&) noexcept;
  TankBatch(const TankBatch&) = delete;
  TankBatch& operator=(const TankBatch&) = delete;

  void fill(const std::vector<Real>& level, const std::vector<TankKinematics>& kin);
  void fill_columns(const std::vector<Real>& height, const std::vector<TankKinematics>& kin);
  void advance(Real t, Real dt_outer, const TankKinematicsAt& kinematics);
  void advance(Real t, Real dt_outer, const KinematicsAt& kinematics);
  std::vector<TankLoads> loads();
  std::vector<TankLoads> substep_loads();
  void set_probes(const std::vector<ProbeCell>& wave, const std::vector<PressureProbe>& pressure);
  void set_face_patches(const std::vector<FacePatch>& patches);
  void set_cut_cells(const std::vector<CutGeometry>& geometry);
  void read_probes(std::vector<Real>& wave_height, std::vector<Real>& pressure);
  void set_probe_mean(bool mean);
  SloshState save_state() const;
  void remember();
  void rewind();
  void restore_state(const SloshState& state);
  // Tank b's volume fraction and pressure over its interior cells, (i, j, k) row-major.
  void interior_fields(int b, std::vector<Real>& fraction, std::vector<Real>& pressure) const;

  const GridShape& shape() const;
  int last_substeps() const;
  int last_tank_substeps() const;
  std::vector<Real> last_substep_lengths() const;
  StepStatistics last_step() const;
  long total_steps() const;
  long total_pressure_iterations() const;
  long preconditioner_rebuilds() const;

private:
  struct Solver;
  std::unique_ptr<Solver> solver_;
};

} // namespace shipslosh::slosh

// The staggered (MAC) grid of a batch of same-sized rectangular tanks and the fields on it.
//
// Every field is a View (batch, i, j, k) with one ghost layer: cells are i = 1..nx (likewise j, k);
// the x-face stored at index i lies between cells i and i+1, so faces 0 and nx are the walls.
// The tank frame has its origin at the centre of the tank bottom: x, y in [-L/2, L/2], z in [0, H].
#pragma once

#include "kernels/common/compat.hpp"
#include "kernels/common/types.hpp"
#include "kernels/slosh/api.hpp"

#include <string>

namespace shipslosh::slosh {

// Per-tank kinematics of the tank frame, in tank (= ship) axes, as the kernels need them:
// body force f = g_app - alpha x r - Omega x (Omega x r) - 2 Omega x u with r = r0 + x_tank,
// where g_app = T^T g - a_ref is gravity minus the reference point's acceleration, and r0 the tank
// origin relative to the reference (rotation) point.
// The column indices here are enumerators, not constexpr variables: a View's operator() takes
// its indices by reference, and a namespace-scope variable has no address in device code.
namespace kin {
enum : int { gx = 0, gy = 1, gz = 2 };    // apparent gravity at the reference point
enum : int { ox = 3, oy = 4, oz = 5 };    // angular velocity Omega [rad/s]
enum : int { ax = 6, ay = 7, az = 8 };    // angular acceleration alpha [rad/s^2]
enum : int { rx = 9, ry = 10, rz = 11 };  // tank origin relative to the reference point
enum : int { mx = 12, my = 13, mz = 14 }; // moment reference point, tank frame [m]
// The tank's own sub-step, written with its kinematics before each launch: each tank of a batch
// takes the sub-steps it needs (SloshSolver::advance). dt is the transport's step, 0 when the
// tank has finished the outer step and sits the launch out; dt_velocity the velocity's interval
// (the mean of the last sub-step and this one); potential_scale = dt_velocity / rho and
// to_pressure = rho / dt_velocity; parity the order of the split transport's sweeps (0 or 1,
// alternating with the tank's own steps).
enum : int { dt = 15, dt_velocity = 16, potential_scale = 17, to_pressure = 18, parity = 19 };
// The weights of the pressure solve's start (PressureStart), per tank.
enum : int { start_last = 20, start_before = 21, start_before2 = 22 };
enum : int { start_linear_last = 23, start_linear_before = 24 };
enum : int { count = 25 };
} // namespace kin

// Whether tank b takes a sub-step in this launch.
template <class KinView> KOKKOS_FORCEINLINE_FUNCTION bool takes_substep(const KinView& k, int b) {
  return k(b, kin::dt) > 0;
}

namespace poisson {
// Per-tank scalars kept on the device between CG iterations.
// surface_weight is 1'A1, the sum of the operator's Dirichlet weights (zero: no free surface);
// gamma the deflation's shift of the search direction; tolerance2 the launched solve's stop on
// r.r / n, (tolerance / dt)^2 with the tank's own dt.
enum : int {
  rz = 0,
  pap = 1,
  alpha = 2,
  beta = 3,
  rr = 4,
  active = 5,
  nliquid = 6,
  ndirichlet = 7, // liquid cells with a face towards the gas (none: a closed, Neumann tank)
  rhs_sum = 8,
  iterations = 9,
  surface_weight = 10,
  gamma = 11,
  tolerance2 = 12,
  count = 13
};
} // namespace poisson

// Where component `axis` keeps its run of wet faces in SloshFields::wet_band's last index.
namespace wet_run {
KOKKOS_INLINE_FUNCTION constexpr int lowest(int axis) { return 3 * axis; }
KOKKOS_INLINE_FUNCTION constexpr int highest(int axis) { return 3 * axis + 1; }
KOKKOS_INLINE_FUNCTION constexpr int unbroken(int axis) { return 3 * axis + 2; }
enum : int { count = 9 };
} // namespace wet_run

// A k range per cell column (b, i, j): index 0 the lowest k, 1 the highest.
template <class MemorySpace>
using ColumnSpans = Kokkos::View<int****, Kokkos::LayoutRight, MemorySpace>;

// The fields of a batch of tanks, grouped by purpose, so that a kernel's signature shows which
// groups it reads and writes. All are (nb, nx + 2, ny + 2, nz + 2) with one ghost layer unless
// said otherwise.

// The flow: face velocities, their predicted values, and the velocity extension's bookkeeping.
template <class MemorySpace> struct FlowFields {
  GridField<MemorySpace> u, v, w;                   // face velocities [m/s]
  GridField<MemorySpace> us, vs, ws;                // predicted velocities
  GridFlags<MemorySpace> valid_x, valid_y, valid_z; // velocity extension bookkeeping
  // Per face column (b, i, j) and component (wet_run): the lowest and highest k of a wet face
  // (the extension's passes look only within reach of them), and 1 if every face between is
  // wet. Written by the projection.
  Kokkos::View<int****, Kokkos::LayoutRight, MemorySpace> wet_band;
};

// The free surface: the volume fraction, the cells of the pressure solve, and what the
// transport's sweeps report.
template <class MemorySpace> struct SurfaceFields {
  GridField<MemorySpace> fraction;       // liquid volume fraction
  GridField<MemorySpace> fraction_start; // the other buffer of the split transport
  GridFlags<MemorySpace> liquid;         // cell belongs to the pressure solve (f >= 1/2)
  // (nb, 3): the transport's n-th sweep of a step in column n, the largest |velocity| / spacing
  // of its component in each tank, +infinity if that component or the new fraction is not
  // finite there (the next step's time-step limit and health check, without a pass of their
  // own). One allocation, one copy to the host.
  BatchArray<MemorySpace> sweep_rates;
};

// The pressure and its solve: the Poisson operator (matrix-free, 7-point, symmetric), the PCG's
// vectors and per-tank scalars. The multigrid's coarse levels live in MultigridPreconditioner.
template <class MemorySpace> struct PressureFields {
  GridField<MemorySpace> pressure;       // gauge pressure [Pa], zero in gas
  GridField<MemorySpace> pressure_prev;  // the pressures of the two sub-steps before (the next
  GridField<MemorySpace> pressure_prev2; // solve starts from their extrapolation)
  GridField<MemorySpace> phi;            // pressure potential p dt / rho [m^2/s]
  GridField<MemorySpace> diag, link_x, link_y, link_z, rhs, res, zvec, pdir, apdir;
  // A applied to the liquid indicator: the Dirichlet (free-surface) part of the diagonal, zero
  // away from the surface. The PCG deflates with it (pressure.hpp).
  GridField<MemorySpace> surface_weight;
  // Per cell column (b, i, j): the lowest and the highest k of a liquid cell (the lowest above
  // the highest if there is none). The pressure solve's loops run between them: above a gently
  // moving surface, half a column is gas. Written by the one-kernel PCG at the start of a solve.
  ColumnSpans<MemorySpace> liquid_span;
  BatchArray<MemorySpace> poisson_scalars; // (nb, poisson::count), kept between CG iterations
};

// The tank's geometry: which faces are open (walls and members close the others).
template <class MemorySpace> struct GeometryFields {
  GridFlags<MemorySpace> open_x, open_y, open_z;
  // Cut cells (a prismatic tank's chamfers; allocated only where a tank has them, `cut`): the
  // open fraction of each cell's volume and of each face's area, the cells merged for the
  // transport (merge_code), and the cut cells' open parts for the fill and the wall loads.
  // Empty otherwise: a rectangular tank's kernels take their plain path.
  bool cut = false;
  GridField<MemorySpace> open_volume, area_x, area_y, area_z;
  // Per cell: a cut cell of less than half a cell's volume moves its liquid with a neighbour,
  // its master (bits 0-2: 0 none, 1 + m towards neighbour m = -y, +y, -z, +z); a master holds in
  // bits 4-7 which of those four neighbours it carries.
  GridFlags<MemorySpace> merge_code;
  // Per (b, j, k) with ghosts: the cut cell's index in the lists below, -1 for a whole cell.
  Kokkos::View<int***, Kokkos::LayoutRight, MemorySpace> cut_index;
  // Per cut cell: its vertex count, its open part's vertices (y, z), whether the edge from
  // vertex n to n + 1 is a wall, and the open part's centroid (y, z).
  Kokkos::View<int*, MemorySpace> cut_vertices;
  Kokkos::View<Real* [cut_cell_max_vertices][2], MemorySpace> cut_outline;
  Kokkos::View<unsigned char* [cut_cell_max_vertices], MemorySpace> cut_wall;
  Kokkos::View<Real* [2], MemorySpace> cut_centroid;
  // Per cut cell: its (tank, j, k).
  Kokkos::View<int* [3], MemorySpace> cut_place;
  // Per cell, meaningful in cut cells: the level fraction, the height (in cells, above the
  // cell's bottom) of a level surface that holds the cell's liquid in its open part; 1 in the
  // closed cells below the section's middle, 0 in those above. In whole cells it is f itself.
  // Where the interface is placed and which cells are liquid read it, so that a level surface
  // is seen level across cut and whole cells alike.
  GridField<MemorySpace> level_fraction;
};

namespace merge {
KOKKOS_INLINE_FUNCTION constexpr int master_of(unsigned char code) { return (code & 7) - 1; }
KOKKOS_INLINE_FUNCTION constexpr bool carries(unsigned char code, int m) {
  return (code >> (4 + m)) & 1;
}
} // namespace merge

// Per tank: the frame's kinematics and the reductions' results, allocated once (a step
// allocates nothing).
template <class MemorySpace> struct BatchScalars {
  BatchArray<MemorySpace> kinematics; // (nb, kin::count)
  // Its host copy, written by the solver and copied to the device before each launch: the
  // pressure solve's checks read each tank's dt from it.
  typename BatchArray<MemorySpace>::HostMirror kinematics_host;
  BatchArray<MemorySpace> work_counts, work_sums, work_curvature, work_rz;
  typename BatchArray<MemorySpace>::HostMirror work_scalars_host; // host mirror of poisson_scalars
};

template <class MemorySpace> struct SloshFields {
  FlowFields<MemorySpace> flow;
  SurfaceFields<MemorySpace> surface;
  PressureFields<MemorySpace> pressure_solve;
  GeometryFields<MemorySpace> geometry;
  BatchScalars<MemorySpace> batch;

  SloshFields() = default;
  explicit SloshFields(const GridShape& g) {
    const int n0 = g.nb, n1 = g.nx + 2, n2 = g.ny + 2, n3 = g.nz + 2;
    auto field = [&](const char* name) {
      return GridField<MemorySpace>(std::string(name), n0, n1, n2, n3);
    };
    auto flags = [&](const char* name) {
      return GridFlags<MemorySpace>(std::string(name), n0, n1, n2, n3);
    };
    flow.u = field("slosh::u");
    flow.v = field("slosh::v");
    flow.w = field("slosh::w");
    flow.us = field("slosh::u_star");
    flow.vs = field("slosh::v_star");
    flow.ws = field("slosh::w_star");
    flow.valid_x = flags("slosh::valid_x");
    flow.valid_y = flags("slosh::valid_y");
    flow.valid_z = flags("slosh::valid_z");
    flow.wet_band = Kokkos::View<int****, Kokkos::LayoutRight, MemorySpace>("slosh::wet_band", n0,
                                                                            n1, n2, wet_run::count);
    surface.fraction = field("slosh::fraction");
    surface.fraction_start = field("slosh::fraction_start");
    surface.liquid = flags("slosh::liquid");
    surface.sweep_rates = BatchArray<MemorySpace>("slosh::vof::sweep_rates", n0, 3);
    auto& p = pressure_solve;
    p.pressure = field("slosh::pressure");
    p.pressure_prev = field("slosh::pressure_prev");
    p.pressure_prev2 = field("slosh::pressure_prev2");
    p.phi = field("slosh::phi");
    p.diag = field("slosh::poisson::diag");
    p.link_x = field("slosh::poisson::link_x");
    p.link_y = field("slosh::poisson::link_y");
    p.link_z = field("slosh::poisson::link_z");
    p.rhs = field("slosh::poisson::rhs");
    p.res = field("slosh::poisson::res");
    p.zvec = field("slosh::poisson::z");
    p.pdir = field("slosh::poisson::p");
    p.apdir = field("slosh::poisson::Ap");
    p.surface_weight = field("slosh::poisson::surface_weight");
    p.liquid_span = ColumnSpans<MemorySpace>("slosh::liquid_span", n0, n1, n2, 2);
    p.poisson_scalars = BatchArray<MemorySpace>("slosh::pressure::scalars", n0, poisson::count);
    geometry.open_x = flags("slosh::open_x");
    geometry.open_y = flags("slosh::open_y");
    geometry.open_z = flags("slosh::open_z");
    batch.kinematics = BatchArray<MemorySpace>("slosh::kinematics", n0, kin::count);
    batch.kinematics_host = Kokkos::create_mirror_view(batch.kinematics);
    batch.work_counts = BatchArray<MemorySpace>("slosh::work::counts", n0, 4);
    batch.work_sums = BatchArray<MemorySpace>("slosh::work::sums", n0, 3);
    batch.work_curvature = BatchArray<MemorySpace>("slosh::work::curvature", n0, 1);
    batch.work_rz = BatchArray<MemorySpace>("slosh::work::rz", n0, 2);
    batch.work_scalars_host = Kokkos::create_mirror_view(p.poisson_scalars);
  }
};

// One cell's place in every field of its batch. All fields of one grid shape have the same
// extents, so the stencils that dominate the step (smoothing, residual, operator) compute one
// offset per cell and step to neighbours by the strides, instead of each View doing its own
// four-index arithmetic. k is contiguous (LayoutRight). The kernels' raw pointers exist for this
// offset alone; it paid 2.5-3.2x per launch (docs/benchmarks.md, "One offset per cell").
struct CellOffsets {
  long tank = 0, i = 0, j = 0; // strides of b, i and j; k is contiguous (LayoutRight)

  template <class View> KOKKOS_INLINE_FUNCTION static CellOffsets of(const View& v) {
    return {long(v.stride_0()), long(v.stride_1()), long(v.stride_2())};
  }
  KOKKOS_INLINE_FUNCTION long operator()(int b, int ci, int cj, int ck) const {
    return b * tank + ci * i + cj * j + ck;
  }
};

// A field read at (b, i, j, k) through its raw pointer: cheap to copy into a kernel's locals,
// where a View's copy would touch its reference count.
struct FieldReader {
  const Real* data = nullptr;
  CellOffsets at;

  template <class View> static FieldReader of(const View& v) {
    return {v.data(), CellOffsets::of(v)};
  }
  KOKKOS_FORCEINLINE_FUNCTION Real operator()(int b, int i, int j, int k) const {
    return data[at(b, i, j, k)];
  }
};

// A cell's fraction as the interface's placement and the classification read it: the level
// fraction in a cut cell, the volume fraction elsewhere (the `View` of interface_theta).
struct LevelFraction {
  FieldReader fraction, level, open;
  bool cut = false;

  template <class MemorySpace>
  static LevelFraction of(const GridField<MemorySpace>& f, const GeometryFields<MemorySpace>& geo) {
    const CellOffsets at = CellOffsets::of(f);
    return {{f.data(), at}, {geo.level_fraction.data(), at}, {geo.open_volume.data(), at}, geo.cut};
  }
  KOKKOS_FORCEINLINE_FUNCTION Real operator()(int b, int i, int j, int k) const {
    return cut && open(b, i, j, k) < 1 ? level(b, i, j, k) : fraction(b, i, j, k);
  }
  // A cut-away cell (no open volume): a wall to the interface's placement.
  KOKKOS_FORCEINLINE_FUNCTION bool closed(int b, int i, int j, int k) const {
    return cut && !(open(b, i, j, k) > 0);
  }
};

// Index box [i0, i1) x [j0, j1) x [k0, k1) in every tank of a batch of nb.
struct CellRange {
  int nb, i0, i1, j0, j1, k0, k1;

  // The (b, i, j) columns, numbered with j fastest: their count, and column c's indices.
  KOKKOS_INLINE_FUNCTION long columns() const { return long(nb) * (i1 - i0) * (j1 - j0); }
  KOKKOS_INLINE_FUNCTION void column(long c, int& b, int& i, int& j) const {
    const int nj = j1 - j0;
    const long per_tank = long(i1 - i0) * nj;
    b = int(c / per_tank);
    const long rest = c - b * per_tank;
    i = i0 + int(rest / nj);
    j = j0 + int(rest % nj);
  }
  // The cells, numbered with k fastest: their count, and cell n's indices.
  KOKKOS_INLINE_FUNCTION long cells() const { return columns() * (k1 - k0); }
  KOKKOS_INLINE_FUNCTION void cell(long n, int& b, int& i, int& j, int& k) const {
    const long nk = k1 - k0;
    const long c = n / nk;
    column(c, b, i, j);
    k = k0 + int(n - c * nk);
  }
};

KOKKOS_INLINE_FUNCTION CellRange interior(const GridShape& g) {
  return {g.nb, 1, g.nx + 1, 1, g.ny + 1, 1, g.nz + 1};
}

// Faces of the component normal to `axis`: index 0..n along it, 1..n across.
inline CellRange faces_of(const GridShape& g, int axis) {
  return {g.nb,     axis == 0 ? 0 : 1, g.nx + 1, axis == 1 ? 0 : 1,
          g.ny + 1, axis == 2 ? 0 : 1, g.nz + 1};
}

// One past the highest face k in [k0, k1) of a column of faces that touches liquid: the cells on
// its two sides, at offsets base + k and base + k + across of the flags, are not both gas (k0
// if none does). Found from the top: above it lie only gas and closed faces, which the
// predictor and the projection set in a plain loop of their own.
KOKKOS_INLINE_FUNCTION int end_of_wet_faces(const unsigned char* liquid, long base, long across,
                                            int k0, int k1) {
  int k_end = k1;
  while (k_end > k0 && !(liquid[base + k_end - 1] || liquid[base + k_end - 1 + across]))
    --k_end;
  return k_end;
}

// f(b, i, j) for every (b, i, j) column of a box, in parallel: the kernel runs the column's k loop
// itself (k is the contiguous index of LayoutRight, so the loop streams), and can set up what is
// fixed along a column once.
template <class Space, class F>
void for_each_column(const char* label, const CellRange& r, const F& f) {
  if (r.columns() <= 0)
    return;
  const CellRange box = r;
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, box.columns()),
      KOKKOS_LAMBDA(const long c) {
        int b, i, j;
        box.column(c, b, i, j);
        f(b, i, j);
      });
}

namespace detail {

// The largest value_of(n, b) over n in [0, count), per tank b (which value_of sets), into
// result(b, slot) (in the space's memory). A single tank reduces into its element; a batch's
// values combine by an atomic max into their tank's, which the caller zeroes first (an array
// reduction of one value per tank would not fit a GPU block's shared memory for a large batch).
template <class Space, class F>
void max_per_tank(const char* label, long count, int tanks, const F& value_of,
                  const BatchArray<typename Space::memory_space>& result, int slot) {
  if (count <= 0)
    return;
  using Policy = Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>;
  if (tanks == 1) {
    const Kokkos::View<Real, typename Space::memory_space, Kokkos::MemoryUnmanaged> element(
        result.data() + slot);
    Kokkos::parallel_reduce(
        label, Policy(0, count),
        KOKKOS_LAMBDA(const long n, Real& largest) {
          int b;
          largest = kmax(largest, value_of(n, b));
        },
        Kokkos::Max<Real, typename Space::memory_space>(element));
    return;
  }
  const auto out = result;
  Kokkos::parallel_for(
      label, Policy(0, count), KOKKOS_LAMBDA(const long n) {
        int b;
        const Real value = value_of(n, b);
        if (value > Real(0))
          Kokkos::atomic_fetch_max(&out(b, slot), value);
      });
}

} // namespace detail

// The largest f(b, i, j) over each tank's (b, i, j) columns of a box, into result(b, slot)
// (detail::max_per_tank).
template <class Space, class F>
void column_max_per_tank(const char* label, const CellRange& r, const F& f,
                         const BatchArray<typename Space::memory_space>& result, int slot) {
  const CellRange box = r;
  detail::max_per_tank<Space>(
      label, box.columns(), box.nb,
      KOKKOS_LAMBDA(const long c, int& b) {
        int i, j;
        box.column(c, b, i, j);
        return f(b, i, j);
      },
      result, slot);
}

// How a space walks the cells of a box (docs/architecture.md, "Loop patterns"):
// - on a CPU one thread takes a (b, i, j) column and runs its contiguous k loop, which streams
//   through the cache and vectorises;
// - on a GPU neighbouring threads must touch neighbouring addresses for their loads to
//   coalesce, and a batch of small tanks needs every cell as a thread to fill the device: one
//   thread per cell, k fastest.
template <class Space> struct CellLoop { static constexpr bool thread_per_cell = false; };
#if defined(KOKKOS_ENABLE_CUDA)
template <> struct CellLoop<Kokkos::Cuda> { static constexpr bool thread_per_cell = true; };
#endif

// The pattern the CPU spaces run: their own (columns) unless a test asks for the GPU's, so
// that a machine without a GPU checks that the GPU's kernels compute what the CPU's do. Read
// on the host, before each launch. Not in a build with CUDA: there every kernel lambda is
// compiled for the device too, a second pattern for the CPU spaces would double that code
// (the GPU bundle past its 60 MiB), and the GPU runs its pattern itself.
#if defined(KOKKOS_ENABLE_CUDA)
inline constexpr bool cpu_runs_gpu_pattern = false;
#else
inline constexpr bool cpu_runs_gpu_pattern = true;
#endif
enum class CpuLoopPattern { columns, thread_per_cell };
inline CpuLoopPattern& cpu_loop_pattern() {
  static CpuLoopPattern pattern = CpuLoopPattern::columns;
  return pattern;
}

// Runs per_cell where Space takes one thread per cell, per_column where it takes columns: the
// two launch the same kernel written for each pattern. Both are generic lambdas, called with
// Space: a plain lambda's body is compiled with the function around it, and the pattern a
// space does not run would be compiled for it all the same (on CUDA, device code for nothing).
template <class Space, class PerCell, class PerColumn>
void in_loop_pattern(const PerCell& per_cell, const PerColumn& per_column) {
  if constexpr (CellLoop<Space>::thread_per_cell) {
    per_cell(Space{});
  } else if constexpr (!cpu_runs_gpu_pattern) {
    per_column(Space{});
  } else {
    if (cpu_loop_pattern() == CpuLoopPattern::thread_per_cell)
      per_cell(Space{});
    else
      per_column(Space{});
  }
}

namespace detail {

template <class Space, class F>
void for_each_cell_by_column(const char* label, const CellRange& r, const F& f) {
  const int k0 = r.k0, k1 = r.k1;
  for_each_column<Space>(
      label, r, KOKKOS_LAMBDA(int b, int i, int j) {
        for (int k = k0; k < k1; ++k)
          f(b, i, j, k);
      });
}

template <class Space, class F>
void for_each_cell_by_cell(const char* label, const CellRange& r, const F& f) {
  if (r.columns() <= 0 || r.k1 <= r.k0)
    return;
  const CellRange box = r;
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, box.cells()),
      KOKKOS_LAMBDA(const long n) {
        int b, i, j, k;
        box.cell(n, b, i, j, k);
        f(b, i, j, k);
      });
}

} // namespace detail

// f(b, i, j, k) over a box, in the space's cell loop (CellLoop). On a CPU the column loop spares
// MDRange's tile bookkeeping, which dominated these small stencils.
template <class Space, class F>
void for_each_cell(const char* label, const CellRange& r, const F& f) {
  in_loop_pattern<Space>([&](auto) { detail::for_each_cell_by_cell<Space>(label, r, f); },
                         [&](auto) { detail::for_each_cell_by_column<Space>(label, r, f); });
}

// The largest f(b, i, j, k) over each tank's cells of a box, into result(b, slot), one thread
// per cell: column_max_per_tank for the kernels of the per-cell pattern.
template <class Space, class F>
void cell_max_per_tank(const char* label, const CellRange& r, const F& f,
                       const BatchArray<typename Space::memory_space>& result, int slot) {
  const CellRange box = r;
  detail::max_per_tank<Space>(
      label, box.k1 > box.k0 ? box.cells() : 0, box.nb,
      KOKKOS_LAMBDA(const long n, int& b) {
        int i, j, k;
        box.cell(n, b, i, j, k);
        return f(b, i, j, k);
      },
      result, slot);
}

template <class Space, class F>
void for_each_cell(const char* label, const GridShape& g, const F& f) {
  for_each_cell<Space>(label, interior(g), f);
}

// The kinematics of one tank's frame, read once for the body force.
struct TankFrame {
  Vec3 gravity, omega, alpha, origin;

  template <class KinView>
  KOKKOS_FORCEINLINE_FUNCTION static TankFrame of(const KinView& k, int b) {
    return {{k(b, kin::gx), k(b, kin::gy), k(b, kin::gz)},
            {k(b, kin::ox), k(b, kin::oy), k(b, kin::oz)},
            {k(b, kin::ax), k(b, kin::ay), k(b, kin::az)},
            {k(b, kin::rx), k(b, kin::ry), k(b, kin::rz)}};
  }
  // Body force per unit mass at tank-frame point x for fluid velocity vel.
  KOKKOS_FORCEINLINE_FUNCTION Vec3 body_force(Vec3 x, Vec3 vel) const {
    const Vec3 r = origin + x;
    return gravity - cross(alpha, r) - cross(omega, cross(omega, r)) - Real(2) * cross(omega, vel);
  }
};

// Body force per unit mass at tank-frame point x for fluid velocity vel, batch b.
template <class KinView>
KOKKOS_INLINE_FUNCTION Vec3 body_force(const KinView& k, int b, Vec3 x, Vec3 vel) {
  return TankFrame::of(k, b).body_force(x, vel);
}

// The offset from a cell to its neighbour m = -y, +y, -z, +z (merge_code's numbering).
KOKKOS_INLINE_FUNCTION long merge_neighbour(const CellOffsets& at, int m) {
  return m == 0 ? -at.j : (m == 1 ? at.j : (m == 2 ? -1 : 1));
}

// The cells of cell o's merged group (a small cut cell and its master), o being either: the
// master first, then the cells it carries. Into member; returns their number (at most 5).
KOKKOS_INLINE_FUNCTION int merge_group(const unsigned char* code, const CellOffsets& at, long o,
                                       long member[5]) {
  const int master = merge::master_of(code[o]);
  const long m = master >= 0 ? o + merge_neighbour(at, master) : o;
  const unsigned char mc = code[m];
  int members = 0;
  member[members++] = m;
  for (int n = 0; n < 4; ++n)
    if (merge::carries(mc, n))
      member[members++] = m + merge_neighbour(at, n);
  return members;
}

// The fraction a transport sweep gives a face whose donor is cell o: in a merged group the
// group's, its liquid over its open volume, so that the group drains at most as a cell of its
// size would; elsewhere the cell's own.
// Into donor_volume: the donor's open volume (its group's), in cells.
KOKKOS_INLINE_FUNCTION Real donor_fraction(const Real* f, const Real* open,
                                           const unsigned char* code, const CellOffsets& at, long o,
                                           Real& donor_volume) {
  if (code[o] == 0) {
    donor_volume = open[o];
    return f[o];
  }
  long member[5];
  const int members = merge_group(code, at, o, member);
  Real liquid = 0, volume = 0;
  for (int n = 0; n < members; ++n) {
    liquid += open[member[n]] * f[member[n]];
    volume += open[member[n]];
  }
  donor_volume = volume;
  return liquid / volume;
}

// The open area, in cells, through which cell o's group (itself, if it is in none) leaves
// along the sweep whose next cell is `ahead`, on the side `sgn` (+1 downstream of increasing
// index): its members' faces there that do not lead to another member. A group's gas (or
// liquid) in front of its interface is shared by all of them, so that the SLIC flux through
// each face takes the group's depth behind that whole area: the faces together pass at most
// what the group holds, as one cell's face would (the transport's bounds, Weymouth & Yue 2010).
KOKKOS_INLINE_FUNCTION Real group_side_area(const Real* face_open, const unsigned char* code,
                                            const CellOffsets& at, long o, long ahead, int sgn) {
  if (code[o] == 0)
    return face_open[sgn > 0 ? o : o - ahead];
  long member[5];
  const int members = merge_group(code, at, o, member);
  Real area = 0;
  for (int a = 0; a < members; ++a) {
    const long across = member[a] + sgn * ahead;
    bool inside = false;
    for (int n = 0; n < members; ++n)
      inside = inside || member[n] == across;
    if (!inside)
      area += face_open[sgn > 0 ? member[a] : member[a] - ahead];
  }
  return area;
}

} // namespace shipslosh::slosh

// The `tank` job's case: one rectangular tank under a prescribed 6-DOF motion.
// Every key, its unit and range: docs/case-format.md.
#pragma once

#include "host/case/yaml_reader.hpp"

#include <array>
#include <string>
#include <vector>

namespace shipslosh::config {

enum class Dof { surge = 0, sway, heave, roll, pitch, yaw };
const char* dof_name(int dof);

struct Harmonic {
  int dof = 1;          // 0..5 = surge, sway, heave, roll, pitch, yaw
  double amplitude = 0; // [m] or [rad]
  double frequency = 0; // [rad/s]
  double phase = 0;     // [rad]: xi = a sin(omega t + phase)
};

// A tabulated motion: time and the six motions per row.
struct MotionTable {
  std::string file;
  std::vector<double> time;
  std::vector<std::array<double, 6>> motion;
};

struct MotionSpec {
  std::array<double, 3> center{0, 0, 0}; // rotation centre, ship frame [m]
  std::vector<Harmonic> harmonics;
  double ramp_time = 0; // [s], ramp of every harmonic (motion.cpp)
  MotionTable table;    // used when table.file is not empty
};

struct WaveProbeSpec {
  std::string name;
  double x = 0, y = 0; // tank frame [m]
};

struct PressureProbeSpec {
  std::string name;
  std::array<double, 3> position{0, 0, 0}; // tank frame [m]
  // A sensor: the extents of its rectangle on the wall through `position`, along the wall's two
  // other axes in order (x then z on a side wall normal to y) [m]; {0, 0}: a point probe.
  std::array<double, 2> size{0, 0};
  bool sensor() const { return size[0] > 0; }
  int wall_axis = -1; // a sensor's wall: the axis normal to it (0, 1, 2), and its side (-1, +1)
  int wall_side = 0;
  // A sensor on a chamfer instead (wall_axis -1): its index in tank::chamfer_walls, and `size`
  // is its extent along x, then along the chamfer's slope.
  int chamfer = -1;
};

// A rectangular region of a plane normal to one axis, in tank coordinates [m].
struct PlateRegion {
  std::array<std::array<double, 2>, 3> extent{}; // [from, to] per axis (the normal's is unused)
};

// An internal member: a flat plate normal to `normal` at coordinate `at`, over `region`, with
// rectangular openings. Baffles, webs, swash bulkheads and rows of plates standing for pillars
// are all lists of these.
struct MemberSpec {
  std::string name;
  int normal = 1; // 0, 1, 2 = x, y, z
  double at = 0;  // [m] along the normal, snapped to the nearest cell face
  PlateRegion region;
  std::vector<PlateRegion> openings;
};

// A chamfer cutting two edges of a prismatic tank's section normal to x (port and starboard
// alike): `width` along y from the side wall, `height` along z from the bottom (lower) or the
// roof (upper); both zero: none.
struct ChamferSpec {
  double width = 0, height = 0;
};

struct TankSpec {
  std::string name = "tank";
  double length = 1, breadth = 1, height = 1; // x, y, z extent [m]
  ChamferSpec lower_chamfer, upper_chamfer;   // tank.chamfers (an LNG-carrier tank's section)
  bool chamfered() const { return lower_chamfer.width > 0 || upper_chamfer.width > 0; }
  std::array<double, 3> position{0, 0, 0}; // centre of the tank bottom, ship frame [m]
  double filling = 0.5;                    // liquid depth / height [-]
  std::array<int, 3> cells{1, 1, 1};
  std::vector<MemberSpec> members;
  std::vector<WaveProbeSpec> wave_probes;
  std::vector<PressureProbeSpec> pressure_probes;
};

struct FluidSpec {
  double density = 1000; // [kg/m^3]
  double viscosity = 0;  // kinematic [m^2/s]
  double gravity = 9.81; // [m/s^2]
};

enum class PressurePreconditioner { multigrid, jacobi }; // jacobi: the baseline
enum class MomentumAdvection { tvd, upwind };            // upwind: first order
// How a probe sample is taken: the value at the sample's time, or the mean over the sub-steps
// since the sample before (each weighted by its length).
enum class ProbeSampling { instantaneous, mean };
const char* enum_name(PressurePreconditioner p);
const char* enum_name(MomentumAdvection a);
const char* enum_name(ProbeSampling s);
inline constexpr std::array<PressurePreconditioner, 2> all_preconditioners{
    PressurePreconditioner::multigrid, PressurePreconditioner::jacobi};
inline constexpr std::array<MomentumAdvection, 2> all_advections{MomentumAdvection::tvd,
                                                                 MomentumAdvection::upwind};
inline constexpr std::array<ProbeSampling, 2> all_probe_samplings{ProbeSampling::instantaneous,
                                                                  ProbeSampling::mean};

struct SolverSpec {
  double end_time = 1;      // [s]
  double cfl = 0.3;         // [-]
  double gravity_cfl = 0.5; // [-]
  double max_dt = 0.01;     // [s]
  double min_dt = 1e-8;     // [s]
  double pressure_tolerance = 1e-10;
  int pressure_max_iterations = 5000;
  PressurePreconditioner pressure_preconditioner = PressurePreconditioner::multigrid;
  MomentumAdvection momentum_advection = MomentumAdvection::tvd;
};

struct OutputSpec {
  double interval = 0.01;          // [s] between recorded samples
  double snapshot_interval = 0;    // [s], 0 = no snapshots
  double checkpoint_interval = 60; // [s] of wall time between checkpoints, 0 = none
  long samples = 1;                // solver.end_time / interval, rounded (checked: Section::count)
  // The probes' own sampling (0: with the other series, every `interval`): a whole fraction of
  // `interval`, so that every output sample is also a probe sample.
  double probe_interval = 0;  // [s]
  long probes_per_sample = 1; // interval / probe_interval
  ProbeSampling probe_sampling = ProbeSampling::instantaneous;
};

struct TankCase {
  std::string source; // file name the case was read from
  std::string title;
  TankSpec tank;
  FluidSpec fluid;
  MotionSpec motion;
  SolverSpec solver;
  OutputSpec output;
};

// Reads and validates a tank case; `overrides` are --set key.path=value assignments.
TankCase load_tank_case(const std::string& path, const std::vector<std::string>& overrides = {});
TankCase parse_tank_case(const CaseDocument& doc);
// One tank's section (geometry, fill, grid, members, probes); `allow_full`: filling 1 allowed (a
// pressed-full tank; the `tank` job needs a free surface).
TankSpec parse_tank_spec(Section& tank, bool allow_full);
// The sloshing core's stepping and pressure-solver keys of a `solver` section (not end_time).
void parse_step_settings(Section& solver, SolverSpec& s);
// The effective case (every default filled in), as YAML.
std::string to_yaml(const TankCase& c);

} // namespace shipslosh::config

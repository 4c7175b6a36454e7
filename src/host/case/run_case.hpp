// The `run` job's case: a ship (its hull and loaded mass properties through a `hydro` case), its
// tanks, the waves, and how the tanks are treated: computed and coupled, or frozen as rigid
// masses. Several wave frequencies and modes make a batch of runs advanced together.
// Every key, its unit and range: docs/case-format.md.
#pragma once

#include "host/case/hydro_case.hpp"
#include "host/case/tank_case.hpp"

#include <array>
#include <string>
#include <vector>

namespace shipslosh::config {

enum class TankMode { coupled, frozen };
const char* mode_name(TankMode m);

struct ShipSpec {
  std::string hydro_case_file;       // resolved path of the hull's `hydro` case
  HydroCase hydro;                   // mesh, loaded mass properties, database frequencies
  double roll_damping = 0.025;       // linear, fraction of critical [-]
  double quadratic_roll_damping = 0; // B44q [N m s^2]: moment -B44q |p| p
  std::array<bool, 6> free_dofs{true, true, true, true, true, true}; // the others held at zero
  std::array<double, 6> initial_motion{};                            // about the origin [m, rad]
  std::array<double, 6> external_force{}; // constant, ramped with the waves [N, N m]
  bool state_space_radiation = false;     // memory from a fitted state space, not the convolution
  double state_space_tolerance = 1e-3;    // relative L2 error of each fitted K_ij
  int state_space_order = 40;             // largest order of each pair
  // Soft springs and dampers on surge, sway and yaw (none when the period is 0): a ship at zero
  // speed has no restoring there, and the linear model only holds about a fixed mean heading.
  double station_keeping_period = 0;    // undamped natural period of each of the three [s]
  double station_keeping_damping = 0.5; // fraction of critical [-]
};

// JONSWAP, Pierson-Moskowitz and ITTC are all spectra of one family (run_case.cpp).
enum class WaveType { regular, jonswap, pierson_moskowitz, ittc, none };
const char* enum_name(WaveType w);
inline constexpr std::array<WaveType, 5> all_wave_types{WaveType::regular, WaveType::jonswap,
                                                        WaveType::pierson_moskowitz, WaveType::ittc,
                                                        WaveType::none};

struct WaveSpec {
  WaveType type = WaveType::regular;
  bool irregular() const { return type != WaveType::regular && type != WaveType::none; }
  double amplitude = 0;               // [m] (regular)
  std::vector<double> frequencies;    // [rad/s] (regular: one run per frequency)
  double heading = 0.5 * M_PI;        // direction of travel from +x [rad]
  double ramp_time = 0;               // [s], half-cosine ramp of the excitation
  double hs = 0, tp = 0, gamma = 3.3; // JONSWAP [m, s, -]
  int components = 200;
  double omega_min = 0, omega_max = 0; // JONSWAP component range [rad/s]
  long seed = 1;
  double spreading_exponent = 0; // cos^n directional spreading (0: long-crested)
  int directions = 1;            // direction bins over the half-plane
};

struct RunCase {
  std::string source, title;
  ShipSpec ship;
  WaveSpec waves;
  std::vector<TankSpec> tanks;
  FluidSpec liquid; // the cargo (tank) liquid
  std::vector<TankMode> modes{TankMode::coupled};
  double end_time = 1;              // [s]
  double dt = 0.05;                 // coupling (ship) step [s]
  long steps = 1;                   // end_time / dt, rounded (checked: Section::count)
  int coupling_iterations = 1;      // passes of the tanks per step (2: implicit exchange)
  double max_rotation = 0.5 * M_PI; // [rad] a roll, pitch or yaw beyond it stops the run
  SolverSpec tank_solver;           // sub-stepping and pressure solver of every tank
  double interval = 0.1;            // [s] between recorded samples
  double snapshot_interval = 0;     // [s], 0 = none
  std::vector<std::array<double, 2>>
      wave_points;                 // (x, y) [m], earth frame: incident elevation recorded
  double checkpoint_interval = 60; // [s] of wall time between checkpoints, 0 = none
  double steady_periods = 5;       // regular waves: periods at the end used for amplitudes
  ProbeSampling probe_sampling = ProbeSampling::instantaneous; // the tanks' probes
  // output.probe_interval: the probes on their own clock, each coupling step cut into
  // `probe_parts` equal parts that each end with a probe sample (0, 1: the probes at `interval`).
  double probe_interval = 0; // [s]
  long probe_parts = 1;
  std::string yaml; // the effective case
};

// The hull is symmetric about y = 0, its centre of gravity on it: excitation at heading -beta is
// the mirror image of that at beta, so the database's headings need cover one side only.
bool hull_mirror_symmetric(const HydroCase& hull);

RunCase load_run_case(const std::string& path, const std::vector<std::string>& overrides = {});

} // namespace shipslosh::config

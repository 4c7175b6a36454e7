// The `run` job: the ship in waves in the time domain (Cummins' equation from the hull's hydro
// database) with its tanks, each step: ship kinematics at every tank -> tanks advance -> tank
// loads -> ship step (docs/coupling.md). A case with several
// wave frequencies or modes is a batch of independent runs advanced together (the tanks of the
// same size share one batched sloshing solver).
#pragma once

#include "host/case/run_case.hpp"
#include "host/jobs/tank_job.hpp"
#include "host/ship/hydro_database.hpp"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace shipslosh::jobs {

// One run of the batch and, for regular waves, its steady-state amplitudes: complex amplitudes of
// e^{-i omega t} per unit wave amplitude, fitted over the case's last `steady_periods` periods.
struct RunResult {
  std::string name;                 // "coupled_3", or "" for a single run
  config::TankMode mode = config::TankMode::coupled;
  double omega = 0;                 // [rad/s], 0 unless regular waves
  ship::Vector6c response;          // motions of G [m/m, rad/m]
  // |response - the same fit over the steady periods before| / |response|: small once settled
  static constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 6> response_change{not_measured, not_measured, not_measured,
                                        not_measured, not_measured, not_measured};
  ship::Vector6c reference;         // frequency-domain RAO of the frozen (loaded, rigid-liquid) ship
  ship::Vector6c tank_load;         // sum of the tanks' dynamic force and moment about G [N/m, N m/m]
  ship::Vector6c excitation;        // wave excitation about G, as applied [N/m, N m/m]
  std::array<double, 6> mean{}, std_dev{}, max_abs{};  // statistics of the motions of G
};

struct CoupledRunSummary {
  std::string result_file;
  std::vector<RunResult> runs;
  double roll_natural_frequency = 0;  // frozen ship [rad/s]
  double roll_damping_coefficient = 0;  // B44 [N m s]
  int radiation_order = 0;            // total order of the state-space memory (0: convolution)
  double radiation_fit_error = 0;     // its worst relative error over the pairs
  double wall_seconds = 0, tank_seconds = 0, ship_seconds = 0, io_seconds = 0, hydro_seconds = 0;
  long tank_substeps = 0;
};

// The infinite-frequency added mass consistent with the database's truncated impulse response.
ship::Matrix6 time_domain_infinite_added_mass(const ship::HydroDatabase& db, const std::vector<ship::Matrix6>& kernel,
                                              double dt);

// What the time-domain ship feels at frequency w: A_inf - (1/w) int K sin(wt) dt and
// int K cos(wt) dt over the truncated impulse response (the database's A(w), B(w) but for the
// truncation; they part at low frequency, where the memory is short of a period).
struct FeltHydrodynamics {
  ship::Matrix6 added_mass, damping;
};
FeltHydrodynamics time_domain_hydrodynamics(const ship::Matrix6& added_mass_infinite,
                                            const std::vector<ship::Matrix6>& kernel, double dt, double omega);

CoupledRunSummary run_coupled_job(const config::RunCase& c, const JobOptions& options);

}  // namespace shipslosh::jobs

// The hull's hydrodynamic database as the `hydro` job writes it: WEC-Sim BEMIO's HDF5 layout
// (docs/output-format.md), sealed, with the cache key that says which problem it answers.
#pragma once

#include "host/case/hydro_case.hpp"
#include "host/hydro/hydrostatics.hpp"

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace shipslosh::jobs {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;

// What the panel method gives at every frequency, and the RAOs of the body it makes.
struct FrequencyTables {
  std::vector<Matrix6> added_mass, damping;
  std::vector<std::vector<Vector6c>> excitation, froude_krylov, diffraction,
      rao; // [frequency][heading]
  std::vector<Eigen::MatrixXcd> field_radiation, field_wave;
  double seconds_per_frequency = 0;
};

// Everything the database holds besides the case's own parameters.
struct HydroDatabase {
  std::string cache_key;
  int lid_panels = 0, unknowns_per_system = 0;
  bool gmres = false; // the systems solved by GMRES, else by LU
  int lu_fallbacks = 0;
  hydro::Hydrostatics hydrostatics;
  double mass = 0;
  Matrix6 mass_matrix, restoring, added_mass_infinite;
  FrequencyTables tables;
  std::vector<double> irf_times, irf; // K(t) / rho as (6, 6, nt) in C order
};

void write_hydro_database(const std::string& path, const config::HydroCase& c,
                          const HydroDatabase& d);

} // namespace shipslosh::jobs

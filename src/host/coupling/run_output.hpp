// What a coupled run writes to its result file (docs/output-format.md): the ships' motions and
// forces, the waves, every tank's dynamic loads and probes as time series, snapshots of the
// tanks' fields, and at the end the table of amplitudes and statistics of every run.
#pragma once

#include "host/checkpoint/checkpoint.hpp"
#include "host/coupling/coupled_simulation.hpp"
#include "host/io/recorder.hpp"

#include <array>
#include <string>
#include <vector>

namespace shipslosh::coupling {

// The tables of each run's largest pressure per sensor and of its pressure with the liquid at
// rest (t = 0), their columns named by the attribute `sensors` ("tank/probe" a line each); a
// sweep gathers them like the others.
inline constexpr const char* kPressureMaxTable = "/sweep/results/pressure_max";
inline constexpr const char* kPressureStillTable = "/sweep/results/pressure_still";

// The output of one member of the simulation (its case) to its own file.
class RunOutput {
public:
  // Declares the series; a new file also gets the run's attributes (a resumed one has them).
  RunOutput(const CoupledSimulation& sim, int member, io::ResultFile& file, bool resumed,
            const std::string& hydro_file);

  // One row of every series at time t, and the snapshots when one is due.
  void record(double t);
  // With output.probe_interval: one row of the probes' clock (/probe_time), at time t.
  void record_probes(double t);
  bool own_probe_clock() const { return probe_time_ >= 0; }
  // The amplitudes and statistics of every run under /sweep.
  void write_tables(const std::vector<RunResult>& results);

  void save(const checkpoint::Writer& out) const;
  // Where the snapshots stood; those written after the checkpoint are removed.
  void restore(const checkpoint::Reader& in);

  double io_seconds() const { return io_seconds_; }

private:
  struct ShipSeries {
    int motion, velocity, acceleration, excitation, radiation, slosh, wave, wave_points = -1;
  };
  struct TankSeries {
    bool mine = false; // the group's entry is a tank of this member
    int force = -1, moment = -1;
    std::vector<int> wave_probes, pressure_probes;
  };
  std::string tank_base(std::size_t group, std::size_t entry) const;
  void append_probes(double t);

  const CoupledSimulation& sim_;
  const int member_;
  const config::RunCase& case_;
  std::size_t first_run_, end_run_;
  io::ResultFile& file_;
  int time_series_ = -1, probe_time_ = -1;
  std::vector<ShipSeries> ships_;
  std::vector<std::vector<TankSeries>> tanks_; // [group][entry]
  // The largest sample of each pressure sensor after the waves' ramp and its sample at rest
  // (t = 0), [run - first_run_][sensor], the sensors of every tank in the case's order (-inf,
  // NaN: none yet; a frozen run has none).
  std::vector<std::vector<double>> pressure_max_, pressure_still_;
  std::vector<std::size_t> first_sensor_of_tank_;
  int snapshot_index_ = 0;
  double next_snapshot_ = 0;
  double io_seconds_ = 0;
};

} // namespace shipslosh::coupling

#include "host/coupling/run_output.hpp"

#include "host/io/hdf5.hpp"
#include "host/io/run_info.hpp"
#include "host/io/stop_signal.hpp"
#include "host/tank/snapshots.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>

namespace shipslosh::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

RunOutput::RunOutput(const CoupledSimulation& sim, int member, io::ResultFile& file, bool resumed,
                     const std::string& hydro_file)
    : sim_(sim), member_(member), case_(sim.member_case(member)), file_(file) {
  const config::RunCase& c = case_;
  std::tie(first_run_, end_run_) = sim.run_range(member);
  const ship::ShipModel& model = sim.ship_model(member);
  if (!resumed) {
    io::write_run_attributes(file.id(), "run", c.yaml, c.source);
    io::H5Group root = io::require_group(file.id(), "/");
    io::write_string_attribute(root.get(), "hydro_database", hydro_file);
    io::write_real_attribute(root.get(), "roll_natural_frequency", model.roll_natural_frequency());
    io::write_real_attribute(root.get(), "radiation_state_space_order", model.radiation_order());
    double lo = 1e300, hi = -1e300;
    for (const auto& v : c.ship.hydro.mesh.vertices)
      lo = std::min(lo, v[0]), hi = std::max(hi, v[0]);
    io::write_real_attribute(root.get(), "ship_length", hi - lo);
    io::write_real_attribute(root.get(), "gravity", model.database().gravity);
    io::write_real_attribute(root.get(), "wave_amplitude", c.waves.amplitude);
    io::write_real_attribute(root.get(), "roll_damping_coefficient",
                             model.roll_damping_coefficient());
    io::write_dataset(
        file.id(), "/ship/added_mass_infinite", {6, 6}, model.added_mass_infinite().data(),
        "kg, kg m, kg m^2",
        "A_inf of the time-domain model (from Ogilvie's relation; symmetric, so either order)");
    io::write_dataset(file.id(), "/ship/added_mass_infinite_panel", {6, 6},
                      model.database().added_mass_infinite.data(), "kg, kg m, kg m^2",
                      "A_inf of the panel method");
    io::write_string_attribute(
        root.get(), "motion_reference",
        "motions of the centre of gravity G (translations, earth axes) and rotations");
  }
  time_series_ = file.add_series("/time", 1, "s");
  // Probes sampled at their own rate have their own clock, /probe_time.
  const int probe_clock = c.probe_parts > 1 ? 1 : 0;
  if (probe_clock)
    probe_time_ = file.add_series("/probe_time", 1, "s", probe_clock);
  for (std::size_t k = first_run_; k < end_run_; ++k) {
    const ShipRun& r = sim.runs()[k];
    ShipSeries s;
    s.motion = file.add_series(r.prefix + "/ship/motion", 6, "m, m, m, rad, rad, rad");
    s.velocity = file.add_series(r.prefix + "/ship/velocity", 6, "m/s, rad/s");
    s.acceleration = file.add_series(r.prefix + "/ship/acceleration", 6, "m/s^2, rad/s^2");
    s.excitation = file.add_series(r.prefix + "/ship/force/excitation", 6, "N, N m (about G)");
    s.radiation = file.add_series(r.prefix + "/ship/force/radiation", 6, "N, N m (about G)");
    s.slosh = file.add_series(r.prefix + "/ship/force/slosh", 6, "N, N m (about G)");
    s.wave = file.add_series(r.prefix + "/waves/elevation", 1, "m");
    if (!c.wave_points.empty())
      s.wave_points =
          file.add_series(r.prefix + "/waves/elevation_at_points", int(c.wave_points.size()), "m");
    ships_.push_back(s);
    if (resumed)
      continue;
    io::H5Group group = io::require_group(file.id(), r.prefix.empty() ? "/" : r.prefix);
    io::write_string_attribute(group.get(), "mode", config::mode_name(r.mode));
    io::write_real_attribute(group.get(), "wave_frequency", r.omega);
  }
  std::size_t sensors = 0;
  for (const auto& t : c.tanks) {
    first_sensor_of_tank_.push_back(sensors);
    sensors += t.pressure_probes.size();
  }
  pressure_max_.assign(end_run_ - first_run_, std::vector<double>(sensors, -INFINITY));
  pressure_still_.assign(end_run_ - first_run_, std::vector<double>(sensors, NAN));
  const auto& groups = sim.groups();
  tanks_.resize(groups.size());
  for (std::size_t k = 0; k < groups.size(); ++k)
    for (std::size_t b = 0; b < groups[k].run.size(); ++b) {
      TankSeries s;
      s.mine = sim.runs()[groups[k].run[b]].member == member;
      if (!s.mine) {
        tanks_[k].push_back(s);
        continue;
      }
      const std::string base = tank_base(k, b);
      const auto& t = c.tanks[groups[k].tank[b]];
      s.force = file.add_series(base + "/force", 3, "N (ship axes, dynamic part)");
      s.moment = file.add_series(base + "/moment", 3, "N m (ship axes, about G, dynamic part)");
      for (const auto& p : t.wave_probes)
        s.wave_probes.push_back(file.add_series(base + "/probes/" + p.name, 1, "m", probe_clock));
      for (const auto& p : t.pressure_probes)
        s.pressure_probes.push_back(
            file.add_series(base + "/probes/" + p.name, 1, "Pa", probe_clock));
      tanks_[k].push_back(s);
      if (resumed)
        continue;
      io::H5Group group = io::require_group(file.id(), base);
      const std::pair<const char*, double> attributes[] = {{"x", t.position[0]},
                                                           {"y", t.position[1]},
                                                           {"z", t.position[2]},
                                                           {"length", t.length},
                                                           {"breadth", t.breadth},
                                                           {"height", t.height},
                                                           {"still_level", t.filling * t.height}};
      for (const auto& [name, value] : attributes)
        io::write_real_attribute(group.get(), name, value);
    }
}

std::string RunOutput::tank_base(std::size_t group, std::size_t entry) const {
  const TankGroup& g = sim_.groups()[group];
  return sim_.runs()[g.run[entry]].prefix + "/tanks/" + case_.tanks[g.tank[entry]].name;
}

void RunOutput::record(double t) {
  const auto io_start = Clock::now();
  io::count_sample_for_tests();
  const Eigen::Vector3d cog = sim_.ship_model(member_).centre_of_gravity();
  const double ramp = sim_.ramp(t, member_);
  file_.append(time_series_, t);
  for (std::size_t k = first_run_; k < end_run_; ++k) {
    const ShipRun& r = sim_.runs()[k];
    const ShipSeries& s = ships_[k - first_run_];
    const Vector6 xg = ship::at_point(r.integrator->position(), cog),
                  vg = ship::at_point(r.integrator->velocity(), cog),
                  ag = ship::at_point(r.integrator->acceleration(), cog);
    file_.append(s.motion, xg.data());
    file_.append(s.velocity, vg.data());
    file_.append(s.acceleration, ag.data());
    const Vector6 exc = ship::moment_about(r.excitation_now, cog),
                  rad = ship::moment_about(r.integrator->radiation_force(), cog),
                  slosh = ship::moment_about(r.tank_dynamic, cog);
    file_.append(s.excitation, exc.data());
    file_.append(s.radiation, rad.data());
    file_.append(s.slosh, slosh.data());
    const bool calm = r.waves.components().empty();
    file_.append(s.wave, calm ? 0.0 : ramp * r.waves.elevation(t));
    if (s.wave_points >= 0) {
      std::vector<double> eta;
      for (const auto& p : case_.wave_points)
        eta.push_back(calm ? 0.0 : ramp * r.waves.elevation(t, p[0], p[1]));
      file_.append(s.wave_points, eta.data());
    }
  }
  for (std::size_t k = 0; k < sim_.groups().size(); ++k) {
    const TankGroup& g = sim_.groups()[k];
    bool mine = false;
    for (const auto& s : tanks_[k])
      mine = mine || s.mine;
    if (!mine)
      continue;
    const auto loads = t > 0 ? g.solver->loads() : g.rest;
    for (std::size_t b = 0; b < g.run.size(); ++b) {
      if (!tanks_[k][b].mine)
        continue;
      // Dynamic part, in ship axes, moment about G: M_O - r_G x F.
      Eigen::Vector3d F, M;
      for (int i = 0; i < 3; ++i) {
        F[i] = loads[b].force[i] - g.rest[b].force[i];
        M[i] = loads[b].moment[i] - g.rest[b].moment[i];
      }
      M -= cog.cross(F);
      file_.append(tanks_[k][b].force, F.data());
      file_.append(tanks_[k][b].moment, M.data());
    }
  }
  if (probe_time_ < 0)
    append_probes(t);
  file_.end_row();
  if (case_.snapshot_interval > 0 && t >= next_snapshot_ - 1e-9 * case_.dt) {
    for (std::size_t k = 0; k < sim_.groups().size(); ++k)
      for (std::size_t b = 0; b < sim_.groups()[k].run.size(); ++b)
        if (tanks_[k][b].mine)
          tank::write_snapshot(file_, *sim_.groups()[k].solver, int(b), tank_base(k, b),
                               snapshot_index_, t);
    ++snapshot_index_;
    next_snapshot_ += case_.snapshot_interval;
  }
  io_seconds_ += seconds_since(io_start);
}

void RunOutput::record_probes(double t) {
  if (probe_time_ < 0)
    return;
  const auto io_start = Clock::now();
  file_.append(probe_time_, t);
  append_probes(t);
  io_seconds_ += seconds_since(io_start);
}

// Every probe of this member's tanks, read from their groups, and each sensor's largest value.
void RunOutput::append_probes(double t) {
  std::vector<double> wave, pressure;
  for (std::size_t k = 0; k < sim_.groups().size(); ++k) {
    const TankGroup& g = sim_.groups()[k];
    bool mine = false, probed = false;
    for (const auto& s : tanks_[k]) {
      mine = mine || s.mine;
      probed = probed || !s.wave_probes.empty() || !s.pressure_probes.empty();
    }
    if (!mine || !probed)
      continue;
    g.solver->read_probes(wave, pressure);
    std::size_t next_wave = 0, next_pressure = 0;
    for (std::size_t b = 0; b < g.run.size(); ++b) {
      const config::RunCase& owner = sim_.member_case(sim_.runs()[g.run[b]].member);
      const auto& t_spec = owner.tanks[g.tank[b]];
      if (!tanks_[k][b].mine) {
        // Another member's probes: skipped in the group's list.
        next_wave += t_spec.wave_probes.size();
        next_pressure += t_spec.pressure_probes.size();
        continue;
      }
      const double still_level = t_spec.filling * t_spec.height;
      for (const int series : tanks_[k][b].wave_probes)
        file_.append(series, wave[next_wave++] - still_level);
      std::vector<double>& highest = pressure_max_[g.run[b] - first_run_];
      std::vector<double>& still = pressure_still_[g.run[b] - first_run_];
      std::size_t sensor = first_sensor_of_tank_[g.tank[b]];
      for (const int series : tanks_[k][b].pressure_probes) {
        const double p = pressure[next_pressure++];
        file_.append(series, p);
        if (t >= case_.waves.ramp_time)
          highest[sensor] = std::max(highest[sensor], p);
        if (t == 0)
          still[sensor] = p;
        ++sensor;
      }
    }
  }
}

void RunOutput::save(const checkpoint::Writer& out) const {
  out.put("snapshot_index", double(snapshot_index_));
  out.put("next_snapshot", next_snapshot_);
  std::vector<double> highest, still;
  for (std::size_t r = 0; r < pressure_max_.size(); ++r) {
    highest.insert(highest.end(), pressure_max_[r].begin(), pressure_max_[r].end());
    still.insert(still.end(), pressure_still_[r].begin(), pressure_still_[r].end());
  }
  if (!highest.empty()) {
    out.put("pressure_max", highest.data(), highest.size());
    out.put("pressure_still", still.data(), still.size());
  }
}

void RunOutput::restore(const checkpoint::Reader& in) {
  snapshot_index_ = int(in.integer("snapshot_index"));
  next_snapshot_ = in.scalar("next_snapshot");
  std::vector<double> highest(pressure_max_.size() *
                              (pressure_max_.empty() ? 0 : pressure_max_.front().size()));
  if (!highest.empty()) {
    std::vector<double> still(highest.size());
    in.into("pressure_max", highest.data(), highest.size());
    in.into("pressure_still", still.data(), still.size());
    for (std::size_t r = 0; r < pressure_max_.size(); ++r) {
      const auto from = std::ptrdiff_t(r * pressure_max_[r].size());
      std::copy_n(highest.begin() + from, pressure_max_[r].size(), pressure_max_[r].begin());
      std::copy_n(still.begin() + from, pressure_still_[r].size(), pressure_still_[r].begin());
    }
  }
  for (std::size_t k = 0; k < sim_.groups().size(); ++k)
    for (std::size_t b = 0; b < sim_.groups()[k].run.size(); ++b)
      if (tanks_[k][b].mine)
        tank::remove_snapshots_from(file_, tank_base(k, b), snapshot_index_);
}

void RunOutput::write_tables(const std::vector<RunResult>& results) {
  const auto io_start = Clock::now();
  const hsize_t nr = hsize_t(results.size());
  std::vector<double> omega, mode, amp(6 * nr), phase(6 * nr), ref_amp(6 * nr), ref_phase(6 * nr),
      tank_amp(6 * nr), tank_phase(6 * nr), exc_amp(6 * nr), exc_phase(6 * nr), stdev(6 * nr),
      mean(6 * nr), peak(6 * nr), change(6 * nr);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& res = results[k];
    omega.push_back(res.omega);
    mode.push_back(res.mode == config::TankMode::coupled ? 1 : 0);
    for (int i = 0; i < 6; ++i) {
      const std::size_t at = k * 6 + i;
      amp[at] = std::abs(res.response[i]);
      phase[at] = std::arg(res.response[i]);
      ref_amp[at] = std::abs(res.reference[i]);
      ref_phase[at] = std::arg(res.reference[i]);
      tank_amp[at] = std::abs(res.tank_load[i]);
      tank_phase[at] = std::arg(res.tank_load[i]);
      exc_amp[at] = std::abs(res.excitation[i]);
      exc_phase[at] = std::arg(res.excitation[i]);
      stdev[at] = res.std_dev[i];
      mean[at] = res.mean[i];
      peak[at] = res.max_abs[i];
      change[at] = res.response_change[i];
    }
  }
  const hid_t id = file_.id();
  io::write_dataset(id, "/sweep/parameters/omega", {nr}, omega.data(), "rad/s",
                    "Wave frequency of each run (0: not regular)");
  io::write_dataset(id, "/sweep/parameters/coupled", {nr}, mode.data(), "1",
                    "1: tanks computed and coupled, 0: tanks frozen");
  if (sim_.period(member_) > 0) {
    const std::string per =
        "per unit wave amplitude, complex amplitude of e^{-i omega t} over the last steady periods";
    io::write_dataset(id, "/sweep/results/rao_amplitude", {nr, 6}, amp.data(), "m/m, rad/m",
                      "Motion of G " + per);
    io::write_dataset(id, "/sweep/results/rao_phase", {nr, 6}, phase.data(), "rad",
                      "Phase of the motion of G");
    io::write_dataset(id, "/sweep/results/rao_change", {nr, 6}, change.data(), "1",
                      "|z - z_before| / |z|: change of the complex motion amplitude from the "
                      "steady periods before the last ones (NaN: the run is too short for them)");
    io::write_dataset(id, "/sweep/results/reference_amplitude", {nr, 6}, ref_amp.data(),
                      "m/m, rad/m", "Frequency-domain RAO of the frozen ship (same roll damping)");
    io::write_dataset(id, "/sweep/results/reference_phase", {nr, 6}, ref_phase.data(), "rad",
                      "Its phase");
    io::write_dataset(id, "/sweep/results/tank_load_amplitude", {nr, 6}, tank_amp.data(),
                      "N/m, N m/m", "Dynamic tank force and moment about G " + per);
    io::write_dataset(id, "/sweep/results/tank_load_phase", {nr, 6}, tank_phase.data(), "rad",
                      "Its phase");
    io::write_dataset(id, "/sweep/results/excitation_amplitude", {nr, 6}, exc_amp.data(),
                      "N/m, N m/m", "Wave excitation about G " + per);
    io::write_dataset(id, "/sweep/results/excitation_phase", {nr, 6}, exc_phase.data(), "rad",
                      "Its phase");
  }
  io::write_dataset(id, "/sweep/results/motion_mean", {nr, 6}, mean.data(), "m, rad",
                    "Mean motion of G after the ramp");
  io::write_dataset(id, "/sweep/results/motion_std", {nr, 6}, stdev.data(), "m, rad",
                    "Standard deviation after the ramp");
  io::write_dataset(id, "/sweep/results/motion_max", {nr, 6}, peak.data(), "m, rad",
                    "Largest |motion| after the ramp");
  const std::size_t sensors = pressure_max_.empty() ? 0 : pressure_max_.front().size();
  if (sensors > 0) {
    std::vector<double> highest, still;
    for (std::size_t k = 0; k < results.size(); ++k)
      for (std::size_t s = 0; s < sensors; ++s) {
        highest.push_back(std::isfinite(pressure_max_[k][s]) ? pressure_max_[k][s] : NAN);
        still.push_back(pressure_still_[k][s]);
      }
    std::string names;
    for (const auto& t : case_.tanks)
      for (const auto& p : t.pressure_probes)
        names += t.name + "/" + p.name + "\n";
    const std::pair<const char*, const char*> tables[] = {
        {kPressureMaxTable, "Largest sample of each pressure sensor after the ramp (NaN: tanks "
                            "frozen); the columns are named by the attribute `sensors`"},
        {kPressureStillTable, "Each pressure sensor's sample with the liquid at rest, t = 0 "
                              "(NaN: tanks frozen); the columns as pressure_max's"}};
    for (const auto& [path, description] : tables) {
      io::write_dataset(id, path, {nr, sensors},
                        (path == kPressureMaxTable ? highest : still).data(), "Pa", description);
      io::H5Dataset ds(H5Dopen2(id, path, H5P_DEFAULT), std::string("open ") + path);
      io::write_string_attribute(ds.get(), "sensors", names);
    }
  }
  io_seconds_ += seconds_since(io_start);
}

} // namespace shipslosh::coupling

#include "host/coupling/coupled_simulation.hpp"

#include "host/tank/setup.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <map>
#include <sstream>
#include <stdexcept>

namespace shipslosh::coupling {

namespace {

using Clock = std::chrono::steady_clock;
using cplx = std::complex<double>;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Vector6 to_vector(const std::array<double, 6>& a) {
  Vector6 v;
  for (int i = 0; i < 6; ++i)
    v[i] = a[i];
  return v;
}

Eigen::Vector3d to_vector(const std::array<double, 3>& a) {
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

ship::ShipModelSettings model_settings(const config::RunCase& c) {
  ship::ShipModelSettings s;
  s.dt = c.dt;
  s.free_dofs = c.ship.free_dofs;
  s.roll_damping = c.ship.roll_damping;
  s.station_keeping_period = c.ship.station_keeping_period;
  s.station_keeping_damping = c.ship.station_keeping_damping;
  s.state_space_radiation = c.ship.state_space_radiation;
  s.state_space = {c.ship.state_space_tolerance, c.ship.state_space_order};
  return s;
}

// Each computed tank's still liquid as the ship model carries it: the prism of the upright
// section's liquid polygon (exact for chamfered sections, host/tank/section.hpp).
std::vector<ship::LiquidPrism> liquid_prisms(const config::RunCase& c) {
  std::vector<ship::LiquidPrism> prisms;
  for (const auto& t : c.tanks) {
    if (!t.chamfered()) {
      ship::LiquidPrism p =
          ship::LiquidPrism::rectangle(t.length, t.breadth, t.filling * t.height, c.liquid.density);
      p.bottom_centre = to_vector(t.position);
      p.one_cell_along_x = t.cells[0] == 1;
      p.one_cell_along_y = t.cells[1] == 1;
      prisms.push_back(p);
      continue;
    }
    const tank::Polygon still =
        tank::clip(tank::outline(tank::section_of(t)), {0, 1}, t.filling * t.height);
    const tank::Point2 centroid = tank::centroid(still);
    const tank::AreaMoments moments = tank::second_moments(still);
    ship::LiquidPrism p;
    p.length = t.length;
    p.density = c.liquid.density;
    p.area = tank::area(still);
    p.centroid = Eigen::Vector2d(centroid.y, centroid.z);
    p.moment_yy = moments.yy;
    p.moment_zz = moments.zz;
    p.moment_yz = moments.yz;
    p.bottom_centre = to_vector(t.position);
    p.one_cell_along_x = t.cells[0] == 1;
    p.one_cell_along_y = t.cells[1] == 1;
    prisms.push_back(p);
  }
  return prisms;
}

ship::WaveField wave_field(const config::WaveSpec& w, double omega, double g) {
  if (w.type == config::WaveType::regular)
    return ship::WaveField::regular(w.amplitude, omega, w.heading, g);
  if (!w.irregular())
    return {};
  ship::JonswapSpec js;
  js.hs = w.hs;
  js.tp = w.tp;
  js.gamma = w.gamma;
  js.heading = w.heading;
  js.components = w.components;
  js.seed = std::uint64_t(w.seed);
  js.spreading_exponent = w.spreading_exponent;
  js.directions = w.directions;
  const double wp = 2 * M_PI / js.tp;
  js.omega_min_factor = w.omega_min / wp;
  js.omega_max_factor = w.omega_max / wp;
  return ship::WaveField::jonswap(js, g);
}

} // namespace

void HarmonicFit::add(double t, double w, const Vector6& x) {
  if (t_ref_ < 0)
    t_ref_ = t;
  const Eigen::Vector4d basis(1, t - t_ref_, std::cos(w * t), std::sin(w * t));
  normal_ += basis * basis.transpose();
  rhs_ += basis * x.transpose();
}

long HarmonicFit::samples() const { return std::lround(normal_(0, 0)); }

Vector6c HarmonicFit::amplitude() const {
  const Eigen::Matrix<double, 4, 6> c = normal_.ldlt().solve(rhs_);
  Vector6c z;
  for (int i = 0; i < 6; ++i)
    z[i] = cplx(c(2, i), c(3, i));
  return z;
}

void HarmonicFit::save(const checkpoint::Writer& out) const {
  out.put("normal", normal_.data(), 16);
  out.put("rhs", rhs_.data(), 24);
  out.put("t_ref", t_ref_);
}

void HarmonicFit::load(const checkpoint::Reader& in) {
  in.into("normal", normal_.data(), 16);
  in.into("rhs", rhs_.data(), 24);
  t_ref_ = in.scalar("t_ref");
}

tank::MotionSample StepPrediction::at(double t) const {
  const double s = t - t0;
  tank::MotionSample m;
  for (int i = 0; i < 6; ++i) {
    m.position[i] = x[i] + v[i] * s + 0.5 * a[i] * s * s + jerk[i] * s * s * s / 6;
    m.velocity[i] = v[i] + a[i] * s + 0.5 * jerk[i] * s * s;
    m.acceleration[i] = a[i] + jerk[i] * s;
  }
  return m;
}

std::string batch_conflict(const config::RunCase& a, const config::RunCase& b) {
  const config::SolverSpec &sa = a.tank_solver, &sb = b.tank_solver;
  const std::pair<const char*, bool> shared[] = {
      {"solver.dt", a.dt == b.dt},
      {"solver.end_time", a.steps == b.steps},
      {"solver.coupling_iterations", a.coupling_iterations == b.coupling_iterations},
      {"gravity", a.ship.hydro.gravity == b.ship.hydro.gravity},
      {"liquid.density", a.liquid.density == b.liquid.density},
      {"liquid.viscosity", a.liquid.viscosity == b.liquid.viscosity},
      {"solver.cfl", sa.cfl == sb.cfl},
      {"solver.gravity_cfl", sa.gravity_cfl == sb.gravity_cfl},
      {"solver.max_dt", sa.max_dt == sb.max_dt},
      {"solver.min_dt", sa.min_dt == sb.min_dt},
      {"solver.pressure_tolerance", sa.pressure_tolerance == sb.pressure_tolerance},
      {"solver.pressure_max_iterations", sa.pressure_max_iterations == sb.pressure_max_iterations},
      {"solver.pressure_preconditioner", sa.pressure_preconditioner == sb.pressure_preconditioner},
      {"solver.momentum_advection", sa.momentum_advection == sb.momentum_advection},
      // A group's probes are read, and their means restarted, for all its tanks at once.
      {"output.probe_sampling", a.probe_sampling == b.probe_sampling},
      {"output.interval (with probe_sampling: mean)",
       a.probe_sampling == config::ProbeSampling::instantaneous || a.probe_parts > 1 ||
           a.interval == b.interval},
      // The probes' own clock cuts every tank's coupling steps into parts.
      {"output.probe_interval", a.probe_parts == b.probe_parts}};
  for (const auto& [key, same] : shared)
    if (!same)
      return std::string(key) + " differs";
  return "";
}

CoupledSimulation::CoupledSimulation(const config::RunCase& c, const ship::HydroDatabase& db)
    : CoupledSimulation(std::vector<BatchMember>{{&c, &db}}) {}

CoupledSimulation::CoupledSimulation(const std::vector<BatchMember>& members)
    : shared_(*members.at(0).run_case) {
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::string conflict = batch_conflict(shared_, *members[m].run_case);
    if (!conflict.empty())
      throw std::invalid_argument("CoupledSimulation: member " + std::to_string(m) +
                                  " cannot share a batch with member 0: " + conflict);
    if (members[m].database->gravity != members[0].database->gravity)
      throw std::invalid_argument("CoupledSimulation: member " + std::to_string(m) +
                                  "'s hull database has another gravity than member 0's");
    Member mb;
    mb.c = members[m].run_case;
    mb.model = std::make_unique<ship::ShipModel>(*members[m].database, model_settings(*mb.c),
                                                 liquid_prisms(*mb.c));
    members_.push_back(std::move(mb));
    add_member_runs(int(m), *members[m].database);
  }
  prediction_.resize(runs_.size());
  build_tank_groups(members[0].database->gravity);

  // Each run's ship starts from its case's initial motion, its tanks' liquid at rest.
  for (auto& r : runs_) {
    const bool computed = r.mode == config::TankMode::coupled;
    const ship::ShipModel& model = model_of(r);
    const Vector6 x0 = to_vector(case_of(r).ship.initial_motion);
    Vector6 f0 = excitation(r, 0);
    if (computed)
      f0 -= model.liquid_weight_restoring() * x0; // the tanks' static share
    r.integrator = std::make_unique<ship::CumminsIntegrator>(model.cummins(computed), x0,
                                                             Vector6::Zero(), model.free_only(f0));
    r.excitation_now = excitation(r, 0);
  }
}

// A member's runs: one per mode and wave frequency.
void CoupledSimulation::add_member_runs(int member, const ship::HydroDatabase& db) {
  Member& mb = members_[member];
  const config::RunCase& c = *mb.c;
  const bool regular = c.waves.type == config::WaveType::regular;
  const std::vector<double> omegas = regular ? c.waves.frequencies : std::vector<double>{0.0};
  mb.period = regular ? 2 * M_PI / omegas.front() : 0;
  mb.fit_window = c.steady_periods * mb.period;
  mb.first_run = runs_.size();
  for (const auto mode : c.modes)
    for (std::size_t f = 0; f < omegas.size(); ++f) {
      ShipRun r;
      r.member = member;
      r.mode = mode;
      r.omega = omegas[f];
      const bool single = c.modes.size() == 1 && omegas.size() == 1;
      r.name = single ? "" : std::string(config::mode_name(mode)) + "_" + std::to_string(f);
      r.prefix = single ? "" : "/runs/" + r.name;
      r.waves = wave_field(c.waves, r.omega, db.gravity);
      r.waves.set_depth(db.depth);
      for (const auto& comp : r.waves.components()) {
        r.excitation_omega.push_back(comp.omega);
        r.excitation_coefficient.push_back(comp.amplitude * std::exp(cplx(0, comp.phase)) *
                                           db.excitation_at(comp.omega, comp.heading));
      }
      runs_.push_back(std::move(r));
    }
  mb.run_count = runs_.size() - mb.first_run;
}

// Every computed tank of every coupled run of every member, batched by shape; the liquid starts
// at rest in the ship frame.
void CoupledSimulation::build_tank_groups(double g) {
  std::map<std::string, int> by_shape;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    if (runs_[r].mode != config::TankMode::coupled)
      continue;
    const auto& tanks = case_of(runs_[r]).tanks;
    for (std::size_t t = 0; t < tanks.size(); ++t) {
      auto [it, added] = by_shape.emplace(tank::batch_key(tanks[t]), int(groups_.size()));
      if (added)
        groups_.emplace_back();
      groups_[it->second].run.push_back(int(r));
      groups_[it->second].tank.push_back(int(t));
    }
  }
  const std::array<double, 3> origin{0, 0, 0};
  for (auto& grp : groups_) {
    std::vector<const config::TankSpec*> specs;
    std::vector<slosh::TankKinematics> at_rest;
    for (std::size_t b = 0; b < grp.run.size(); ++b) {
      const config::TankSpec& t = case_of(runs_[grp.run[b]]).tanks[grp.tank[b]];
      specs.push_back(&t);
      at_rest.push_back(tank::tank_kinematics(tank::MotionSample{}, origin, t.position, g));
    }
    grp.solver = tank::make_tank_batch(specs, shared_.liquid, shared_.tank_solver, at_rest);
    grp.solver->set_probe_mean(shared_.probe_sampling == config::ProbeSampling::mean);
    grp.rest = grp.solver->loads();
  }
}

std::pair<std::size_t, std::size_t> CoupledSimulation::run_range(int member) const {
  const Member& mb = members_[member];
  return {mb.first_run, mb.first_run + mb.run_count};
}

double CoupledSimulation::ramp(double t, int member) const {
  const double T = members_[member].c->waves.ramp_time;
  return (T > 0 && t < T) ? 0.5 * (1 - std::cos(M_PI * t / T)) : 1.0;
}

Vector6 CoupledSimulation::excitation(const ShipRun& r, double t) const {
  const double ramped = ramp(t, r.member);
  const Vector6 f = ramped * to_vector(case_of(r).ship.external_force);
  Vector6c sum = Vector6c::Zero();
  for (std::size_t k = 0; k < r.excitation_omega.size(); ++k)
    sum += r.excitation_coefficient[k] * std::exp(cplx(0, -r.excitation_omega[k] * t));
  return Vector6(f + ramped * sum.real());
}

Vector6 CoupledSimulation::ship_force(const ShipRun& r, const Vector6& excitation_at_end) const {
  Vector6 force = excitation_at_end + r.tank_remainder;
  const double b44q = case_of(r).ship.quadratic_roll_damping;
  if (b44q > 0) {
    // The roll rate at the step's end, extrapolated: the moment -B44q |p| p is explicit.
    const double p = r.integrator->velocity()[3] + shared_.dt * r.integrator->acceleration()[3];
    force[3] -= b44q * std::abs(p) * p;
  }
  return model_of(r).free_only(force);
}

void CoupledSimulation::step(long n, const ProbeSampler& sample_probes) {
  const double t0 = n * shared_.dt, t1 = (n + 1) * shared_.dt;
  predict(t0);
  for (int pass = 0; pass < shared_.coupling_iterations && !groups_.empty(); ++pass) {
    const auto tank_start = Clock::now();
    if (pass > 0) {
      // Again from the step's start, along the motion of the trial accelerations.
      for (auto& grp : groups_)
        grp.solver->rewind();
      for (std::size_t r = 0; r < runs_.size(); ++r) {
        const Vector6 trial =
            runs_[r].integrator->trial_acceleration(ship_force(runs_[r], excitation(runs_[r], t1)));
        prediction_[r].jerk = (trial - prediction_[r].a) / shared_.dt;
      }
    } else if (shared_.coupling_iterations > 1) {
      for (auto& grp : groups_)
        grp.solver->remember();
    }
    const bool last_pass = pass + 1 == shared_.coupling_iterations;
    advance_tanks(t0, t1, last_pass ? sample_probes : ProbeSampler{});
    exchange_loads(t1);
    times_.tank_seconds += seconds_since(tank_start);
  }
  const auto ship_start = Clock::now();
  advance_ships(t1);
  times_.ship_seconds += seconds_since(ship_start);
}

void CoupledSimulation::predict(double t0) {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    StepPrediction& p = prediction_[r];
    const ship::CumminsIntegrator& in = *runs_[r].integrator;
    p.t0 = t0;
    p.x = in.position();
    p.v = in.velocity();
    p.a = in.acceleration();
    p.jerk.setZero();
  }
}

void CoupledSimulation::advance_tanks(double t0, double t1, const ProbeSampler& sample_probes) {
  const std::array<double, 3> origin{0, 0, 0};
  const double g = members_[0].model->database().gravity;
  // With the probes on their own clock the step is cut into equal parts, every group advanced
  // part by part so that all probes can be read at each part's end.
  const long parts = shared_.probe_parts;
  const double part = shared_.dt / double(parts);
  for (long q = 0; q < parts; ++q) {
    const double start = t0 + double(q) * part;
    const double length = q + 1 == parts ? shared_.dt - double(q) * part : part;
    for (auto& grp : groups_) {
      // Each tank at its own sub-steps' times: a tank takes the steps it would take alone.
      const slosh::TankKinematicsAt kinematics_at = [&](int b, double t) {
        const ShipRun& r = runs_[grp.run[b]];
        return tank::tank_kinematics(prediction_[grp.run[b]].at(t), origin,
                                     case_of(r).tanks[grp.tank[b]].position, g);
      };
      grp.solver->advance(start, length, kinematics_at);
      times_.tank_launches += grp.solver->last_substeps();
      times_.tank_substeps += grp.solver->last_tank_substeps();
    }
    if (parts > 1 && sample_probes)
      sample_probes(q + 1 == parts ? t1 : t0 + double(q + 1) * part);
  }
}

// Each run's tank loads: the dynamic part, and the remainder exchanged with the ship (the dynamic
// part plus the frozen inertia's share, which the ship's own inertia carries implicitly).
void CoupledSimulation::exchange_loads(double t1) {
  for (auto& r : runs_) {
    r.tank_remainder.setZero();
    r.tank_dynamic.setZero();
  }
  for (auto& grp : groups_) {
    // The last sub-step's loads with the kinematics they were computed for (its start), not
    // extrapolated to the step's end: the sloshing core's extrapolation (second order for a
    // tank under prescribed motion) puts the rigid-body part half a sub-step ahead, and fed back
    // through the ship that lead is a derivative feedback that diverges once the liquid is about
    // a third of the ship's mass (measured: surge of a beam-sea ship with 3.2 x its dry mass).
    const auto loads = grp.solver->substep_loads();
    const std::vector<double> last_substep = grp.solver->last_substep_lengths();
    for (std::size_t b = 0; b < grp.run.size(); ++b) {
      const double t_loads = t1 - last_substep[b];
      ShipRun& r = runs_[grp.run[b]];
      const tank::MotionSample m = prediction_[grp.run[b]].at(t_loads);
      Vector6 xp, ap;
      for (int i = 0; i < 6; ++i) {
        xp[i] = m.position[i];
        ap[i] = m.acceleration[i];
      }
      const Eigen::Matrix3d R = ship::rotation_of(xp);
      const auto& L = loads[b];
      const auto& L0 = grp.rest[b];
      Vector6 dynamic;
      dynamic << R * to_vector(L.force) - to_vector(L0.force),
          R * to_vector(L.moment) - to_vector(L0.moment);
      const ship::FrozenLiquid& liquid = model_of(r).liquid(std::size_t(grp.tank[b]));
      dynamic -= liquid.single_cell_inertia * ap;
      r.tank_dynamic += dynamic;
      r.tank_remainder += dynamic + liquid.mass_matrix * ap;
    }
  }
}

void CoupledSimulation::advance_ships(double t1) {
  for (auto& r : runs_) {
    r.excitation_now = excitation(r, t1);
    r.integrator->step(ship_force(r, r.excitation_now));
    const Vector6 x = r.integrator->position();
    std::string which = r.name.empty() ? "single" : r.name;
    if (members_.size() > 1)
      which += " of batch member " + std::to_string(r.member);
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(x[i])) {
        std::ostringstream msg;
        msg << "the ship motion became non-finite at t = " << t1 << " s (run " << which << ", "
            << config::dof_name(i) << ")";
        throw slosh::SolverDiverged(msg.str());
      }
    const double max_rotation = case_of(r).max_rotation;
    for (int i = 3; i < 6; ++i)
      if (std::abs(x[i]) > max_rotation) {
        // Far outside the small angles of the linear ship model: a diverging run, stopped
        // before it spends hours on nonsense (the last checkpoint stays for inspection).
        std::ostringstream msg;
        msg << config::dof_name(i) << " reached " << x[i] << " rad at t = " << t1 << " s (run "
            << which << "), beyond solver.max_rotation = " << max_rotation
            << " rad of the linear ship model";
        throw slosh::SolverDiverged(msg.str());
      }
    accumulate(r, t1);
  }
}

void CoupledSimulation::accumulate(ShipRun& r, double t1) {
  const Vector6 x = r.integrator->position();
  const config::RunCase& c = case_of(r);
  const double period = members_[r.member].period, fit_window = members_[r.member].fit_window;
  if (period > 0 && t1 >= c.end_time - fit_window - 1e-9) {
    r.fit_motion.add(t1, r.omega, x);
    r.fit_tank.add(t1, r.omega, r.tank_dynamic);
    r.fit_excitation.add(t1, r.omega, r.excitation_now);
  } else if (period > 0 && t1 >= c.end_time - 2 * fit_window - 1e-9) {
    r.fit_motion_before.add(t1, r.omega, x);
  }
  if (t1 >= c.waves.ramp_time) {
    const Vector6 xg = ship::at_point(x, model_of(r).centre_of_gravity());
    r.sum += xg;
    r.sum2 += xg.cwiseProduct(xg);
    r.peak = r.peak.cwiseMax(xg.cwiseAbs());
    ++r.count;
  }
}

std::vector<RunResult> CoupledSimulation::results(int member) const {
  const Member& mb = members_[member];
  const config::RunCase& c = *mb.c;
  const Eigen::Vector3d cog = mb.model->centre_of_gravity();
  std::vector<RunResult> out;
  for (std::size_t k = mb.first_run; k < mb.first_run + mb.run_count; ++k) {
    const ShipRun& r = runs_[k];
    RunResult res;
    res.name = r.name;
    res.mode = r.mode;
    res.omega = r.omega;
    if (mb.period > 0) {
      const double a = c.waves.amplitude;
      res.response = ship::at_point(Vector6c(r.fit_motion.amplitude() / a), cog);
      // An earlier window shorter than half the last (too short a run): no measure (NaN).
      const long before_samples = r.fit_motion_before.samples();
      if (before_samples >= 8 && 2 * before_samples >= r.fit_motion.samples()) {
        const Vector6c before = ship::at_point(Vector6c(r.fit_motion_before.amplitude() / a), cog);
        for (int i = 0; i < 6; ++i)
          res.response_change[i] =
              std::abs(res.response[i] - before[i]) / std::abs(res.response[i]);
      }
      res.tank_load = ship::moment_about(Vector6c(r.fit_tank.amplitude() / a), cog);
      res.excitation = ship::moment_about(Vector6c(r.fit_excitation.amplitude() / a), cog);
      res.reference = ship::at_point(mb.model->frequency_response(r.omega, c.waves.heading), cog);
    }
    for (int i = 0; i < 6; ++i) {
      const double mean = r.count ? r.sum[i] / r.count : 0;
      res.mean[i] = mean;
      res.std_dev[i] = r.count ? std::sqrt(std::max(0.0, r.sum2[i] / r.count - mean * mean)) : 0;
      res.max_abs[i] = r.peak[i];
    }
    out.push_back(res);
  }
  return out;
}

// Each ship's integrator, loads, fits and statistics, and every tank group's state.
void CoupledSimulation::save(const checkpoint::Writer& out) const {
  out.put("tank_substeps", {double(times_.tank_launches), double(times_.tank_substeps)});
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const ShipRun& r = runs_[k];
    const checkpoint::Writer run = out.at("runs").at(std::to_string(k));
    checkpoint::save(run.at("integrator"), r.integrator->state());
    run.put("tank_remainder", r.tank_remainder.data(), 6);
    run.put("tank_dynamic", r.tank_dynamic.data(), 6);
    run.put("excitation_now", r.excitation_now.data(), 6);
    run.put("motion_sum", r.sum.data(), 6);
    run.put("motion_sum2", r.sum2.data(), 6);
    run.put("motion_peak", r.peak.data(), 6);
    run.put("motion_count", double(r.count));
    r.fit_motion.save(run.at("fit_motion"));
    r.fit_tank.save(run.at("fit_tank"));
    r.fit_excitation.save(run.at("fit_excitation"));
    r.fit_motion_before.save(run.at("fit_motion_before"));
  }
  for (std::size_t k = 0; k < groups_.size(); ++k)
    checkpoint::save(out.at("tank_groups").at(std::to_string(k)), groups_[k].solver->save_state());
}

void CoupledSimulation::restore(const checkpoint::Reader& in) {
  double substeps[2];
  in.into("tank_substeps", substeps, 2);
  times_.tank_launches = std::lround(substeps[0]);
  times_.tank_substeps = std::lround(substeps[1]);
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    ShipRun& r = runs_[k];
    const checkpoint::Reader run = in.at("runs").at(std::to_string(k));
    ship::CumminsIntegrator::State st;
    checkpoint::load(run.at("integrator"), st);
    r.integrator->restore(st);
    run.into("tank_remainder", r.tank_remainder.data(), 6);
    run.into("tank_dynamic", r.tank_dynamic.data(), 6);
    run.into("excitation_now", r.excitation_now.data(), 6);
    run.into("motion_sum", r.sum.data(), 6);
    run.into("motion_sum2", r.sum2.data(), 6);
    run.into("motion_peak", r.peak.data(), 6);
    r.count = run.integer("motion_count");
    r.fit_motion.load(run.at("fit_motion"));
    r.fit_tank.load(run.at("fit_tank"));
    r.fit_excitation.load(run.at("fit_excitation"));
    r.fit_motion_before.load(run.at("fit_motion_before"));
  }
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    slosh::SloshState st;
    checkpoint::load(in.at("tank_groups").at(std::to_string(k)), st);
    groups_[k].solver->restore_state(st);
  }
}

} // namespace shipslosh::coupling

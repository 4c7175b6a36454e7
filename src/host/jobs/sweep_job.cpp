#include "host/jobs/sweep_job.hpp"

#include "host/coupling/run_output.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/output_lock.hpp"
#include "host/io/run_info.hpp"
#include "host/io/sealed_file.hpp"
#include "host/io/stop_signal.hpp"
#include "host/jobs/hydro_job.hpp"
#include "host/parallel/processes.hpp"
#include "host/tank/setup.hpp"
#include "kernels/common/runtime.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace shipslosh::jobs {

namespace {

bool is_number(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

// The per-run tables of a run's result file that the sweep table gathers, in this order.
const char* const kRunTables[] = {
    "/sweep/parameters/omega",         "/sweep/parameters/coupled",
    "/sweep/results/rao_amplitude",    "/sweep/results/rao_phase",
    "/sweep/results/rao_change",       "/sweep/results/reference_amplitude",
    "/sweep/results/reference_phase",  "/sweep/results/tank_load_amplitude",
    "/sweep/results/tank_load_phase",  "/sweep/results/excitation_amplitude",
    "/sweep/results/excitation_phase", "/sweep/results/motion_mean",
    "/sweep/results/motion_std",       "/sweep/results/motion_max",
    coupling::kPressureMaxTable,       coupling::kPressureStillTable};

struct Table {
  std::vector<double> data;
  hsize_t columns = 1;
  std::string units, description;
  std::string sensors; // the pressure table's column names
};

// What each point needs: kept (finished, same case), resumed (a checkpoint), or computed.
// Decided for all points before any is run, so a refusal leaves everything as it was.
enum class Action { compute, resume, keep };

std::vector<Action> plan_points(const config::SweepCase& c, const JobOptions& options) {
  std::vector<Action> action(c.points.size(), Action::compute);
  for (std::size_t k = 0; k < c.points.size() && options.resume; ++k) {
    const std::string dir = sweep_point_dir(options.out_dir, k, c.points.size());
    if (std::filesystem::exists(dir + "/results.h5")) {
      std::string point_case;
      try {
        io::H5File f = io::open_file_read(dir + "/results.h5");
        io::H5Group root = io::require_group(f.get(), "/");
        point_case = io::read_string_attribute(root.get(), "case");
      } catch (const io::Hdf5Error& e) {
        // A result that cannot be read is no result: the point is computed again.
        std::fprintf(stderr,
                     "sweep: point %zu: %s/results.h5 cannot be read (%s): computed again\n", k,
                     dir.c_str(), e.what());
        continue;
      }
      if (point_case != c.points[k].run.yaml)
        throw config::InputError(
            dir + "/results.h5", "",
            "sweep point " + std::to_string(k) +
                " was computed from a different case; remove it, or run without --resume");
      action[k] = Action::keep;
    } else if (std::filesystem::exists(dir + "/checkpoint.h5")) {
      std::string problem = io::seal_problem(dir + "/checkpoint.h5");
      if (problem.empty() && std::filesystem::exists(dir + "/results.h5.partial")) {
        const std::string damaged = io::structure_problem(dir + "/results.h5.partial");
        if (!damaged.empty())
          problem = "its partial results are damaged (" + damaged + ")";
      }
      if (problem.empty())
        action[k] = Action::resume;
      else
        std::fprintf(stderr,
                     "sweep: point %zu: %s/checkpoint.h5: %s: computed again from the start\n", k,
                     dir.c_str(), problem.c_str());
    }
  }

  return action;
}

// The points a checkpoint in point k's folder resumes: those it lists (a checkpoint without the
// list is one point's, k's); empty, with a message, if it cannot resume them all as they are now.
// `taken`: the points already in a resumed batch.
std::vector<std::size_t> resumed_batch(const config::SweepCase& c, const JobOptions& options,
                                       std::size_t k, const std::vector<Action>& action,
                                       const std::vector<bool>& taken) {
  const std::string path = sweep_point_dir(options.out_dir, k, c.points.size()) + "/checkpoint.h5";
  std::vector<std::size_t> members;
  std::string problem;
  try {
    checkpoint::File f(path);
    std::vector<double> listed{double(k)};
    try {
      listed = f.root().at("job").list("points");
    } catch (const config::InputError&) {
    }
    std::vector<const config::RunCase*> cases;
    for (const double p : listed) {
      const auto m = std::size_t(p);
      if (p < 0 || m >= c.points.size() || double(m) != p)
        throw config::InputError(path, "job/points", "a point that is not in this sweep");
      members.push_back(m);
      cases.push_back(&c.points[m].run);
    }
    if (members.empty() || members.front() != k)
      problem = "it was written for a batch that starts at another point";
    else if (f.case_yaml() != batch_case_text(cases))
      problem = "the case of a point in its batch differs";
    for (std::size_t i = 1; i < members.size() && problem.empty(); ++i) {
      const std::string dir = sweep_point_dir(options.out_dir, members[i], c.points.size());
      if (action[members[i]] == Action::keep)
        problem = "point " + std::to_string(members[i]) + " of its batch is finished";
      else if (taken[members[i]])
        problem = "point " + std::to_string(members[i]) + " of its batch resumes in another";
      else if (!std::filesystem::exists(dir + "/results.h5.partial"))
        problem = "point " + std::to_string(members[i]) + " of its batch has no partial results";
      else if (const std::string damaged = io::structure_problem(dir + "/results.h5.partial");
               !damaged.empty())
        problem = "the partial results of point " + std::to_string(members[i]) + " are damaged (" +
                  damaged + ")";
    }
  } catch (const std::exception& e) {
    problem = e.what();
  }
  if (problem.empty())
    return members;
  std::fprintf(stderr, "sweep: point %zu: %s: %s: its batch is computed again from the start\n", k,
               path.c_str(), problem.c_str());
  return {};
}

// Each point's batch into plan[np + k] (-1: kept), the batches numbered from 0: the interrupted
// batches as they were, then the rest in the batches of the whole sweep, less their finished or
// resumed points. `action` is updated: a point whose batch cannot resume is computed.
void plan_batches(const config::SweepCase& c, const JobOptions& options, int processes,
                  std::vector<Action>& action, std::vector<int>& plan) {
  const std::size_t np = c.points.size();
  int batches = 0;
  // An interrupted batch resumes as it was; a point it cannot resume is computed.
  std::vector<bool> taken(np, false);
  for (std::size_t k = 0; k < np; ++k) {
    if (action[k] != Action::resume || taken[k])
      continue;
    const std::vector<std::size_t> members = resumed_batch(c, options, k, action, taken);
    for (const std::size_t m : members) {
      action[m] = Action::resume;
      plan[np + m] = batches;
      taken[m] = true;
    }
    batches += members.empty() ? 0 : 1;
  }
  // The rest in the batches of the whole sweep, less their finished or resumed points.
  const std::size_t per_batch = points_per_batch(c, options.points_per_batch, processes);
  for (const auto& batch : sweep_batches(c, per_batch)) {
    bool any = false;
    for (const std::size_t k : batch)
      if (action[k] != Action::keep && plan[np + k] < 0) {
        action[k] = Action::compute;
        plan[np + k] = batches;
        any = true;
      }
    batches += any ? 1 : 0;
  }
}

// What running one batch gave: the points computed or resumed, the tanks' work, a failure.
struct BatchOutcome {
  int computed = 0, resumed = 0;
  double launches = 0, substeps = 0;
  std::exception_ptr failure;
};

// One batch of points. When a batch of several diverges, each of its points runs again alone
// from its start: the one that diverges fails by itself, with a message naming it, and its
// companions finish (a batch would fail again as a whole on every --resume).
BatchOutcome run_batch(const std::vector<BatchPoint>& points, const JobOptions& options) {
  BatchOutcome out;
  try {
    const auto ran = run_coupled_batch(points, options);
    (options.resume ? out.resumed : out.computed) += int(points.size());
    out.launches += double(ran.front().tank_launches);
    out.substeps += double(ran.front().tank_substeps);
    return out;
  } catch (const slosh::SolverDiverged& e) {
    out.failure = std::current_exception();
    if (points.size() == 1)
      return out;
    std::string listed;
    for (std::size_t i = 0; i < points.size(); ++i)
      listed += (i ? ", " : "") + std::to_string(points[i].point);
    std::fprintf(stderr,
                 "%ssweep: the batch of points %s diverged (%s); its points run again "
                 "one by one\n",
                 parallel::rank_prefix().c_str(), listed.c_str(), e.what());
  } catch (...) {
    out.failure = std::current_exception();
    return out;
  }
  out.failure = nullptr;
  JobOptions alone = options;
  alone.resume = false;
  for (const BatchPoint& p : points) {
    try {
      const auto ran = run_coupled_batch({p}, alone);
      ++out.computed;
      out.launches += double(ran.front().tank_launches);
      out.substeps += double(ran.front().tank_substeps);
    } catch (const io::RunInterrupted&) {
      out.failure = std::current_exception(); // stopped: the rest waits for --resume
      break;
    } catch (...) {
      std::fprintf(stderr, "%ssweep: point %ld failed alone\n", parallel::rank_prefix().c_str(),
                   p.point);
      if (!out.failure)
        out.failure = std::current_exception();
    }
  }
  return out;
}

// Every run of every point, one row each: the tables of kRunTables that point 0 has (`present`),
// and the point of each row.
void gather_tables(const config::SweepCase& c, const std::string& out_dir,
                   std::vector<Table>& tables, std::vector<bool>& present,
                   std::vector<double>& point_of_row) {
  tables.assign(std::size(kRunTables), Table{});
  present.assign(std::size(kRunTables), true);
  point_of_row.clear();
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    io::H5File f = io::open_file_read(sweep_point_dir(out_dir, k, c.points.size()) + "/results.h5");
    std::size_t rows = 0;
    for (std::size_t t = 0; t < std::size(kRunTables); ++t) {
      const bool here = io::exists(f.get(), kRunTables[t]);
      if (k == 0)
        present[t] = here;
      if (!present[t])
        continue;
      const bool by_sensor = std::string(kRunTables[t]) == coupling::kPressureMaxTable ||
                             std::string(kRunTables[t]) == coupling::kPressureStillTable;
      if (!here && by_sensor) {
        std::fprintf(stderr, "sweep: point %zu has no pressure sensors: %s is left out\n", k,
                     kRunTables[t]);
        present[t] = false;
        tables[t].data.clear();
        continue;
      }
      if (!here)
        throw std::runtime_error(std::string("sweep: point ") + std::to_string(k) + " has no " +
                                 kRunTables[t] +
                                 " (its waves differ in kind from point 0's, or an older shipslosh "
                                 "wrote it); sweep one kind of sea at a time, with one version");
      std::vector<hsize_t> shape;
      const auto v = io::read_dataset(f.get(), kRunTables[t], shape);
      io::H5Dataset ds(H5Dopen2(f.get(), kRunTables[t], H5P_DEFAULT),
                       std::string("open ") + kRunTables[t]);
      const std::string sensors = by_sensor ? io::read_string_attribute(ds.get(), "sensors") : "";
      if (k == 0) {
        tables[t].units = io::read_string_attribute(ds.get(), "units");
        tables[t].description = io::read_string_attribute(ds.get(), "description");
        tables[t].sensors = sensors;
      } else if (by_sensor && sensors != tables[t].sensors) {
        // Points with other sensors (a swept tank list or probe set) share no columns.
        std::fprintf(stderr,
                     "sweep: point %zu's pressure sensors differ from point 0's: %s is left out "
                     "(each point's own results.h5 has its own)\n",
                     k, kRunTables[t]);
        present[t] = false;
        tables[t].data.clear();
        continue;
      }
      tables[t].columns = shape.size() > 1 ? shape[1] : 1;
      tables[t].data.insert(tables[t].data.end(), v.begin(), v.end());
      rows = shape.empty() ? 0 : shape[0];
    }
    point_of_row.insert(point_of_row.end(), rows, double(k));
  }
}

} // namespace

std::string sweep_point_dir(const std::string& out_dir, std::size_t k, std::size_t n) {
  const int width = std::max<int>(3, int(std::to_string(n > 0 ? n - 1 : 0).size()));
  char name[32];
  std::snprintf(name, sizeof name, "%0*zu", width, k);
  return out_dir + "/points/" + name;
}

int sweep_exit_code(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const config::InputError&) {
    return 2;
  } catch (const io::OutputBusy&) {
    return 2;
  } catch (const io::RunInterrupted&) {
    return 4;
  } catch (const parallel::PeerFailed& e) {
    return e.exit_code();
  } catch (...) {
    return 3;
  }
}

std::vector<std::string> sweep_hydro_dirs(const config::SweepCase& c, const std::string& out_dir) {
  std::vector<std::string> keys;
  keys.reserve(c.points.size());
  for (const auto& p : c.points)
    keys.push_back(hydro_cache_key(p.run.ship.hydro));
  const bool one_hull = std::all_of(keys.begin(), keys.end(),
                                    [&](const std::string& k) { return k == keys.front(); });
  std::vector<std::string> dirs;
  dirs.reserve(keys.size());
  for (const auto& key : keys)
    dirs.push_back(one_hull ? out_dir + "/hydro" : out_dir + "/hydro/" + key);
  return dirs;
}

std::size_t points_per_batch(const config::SweepCase& c, int requested, int processes) {
  const std::size_t n = std::max<std::size_t>(1, c.points.size());
  if (requested > 0)
    return std::size_t(requested);
  std::size_t per =
      (n + std::size_t(std::max(1, processes)) - 1) / std::size_t(std::max(1, processes));
  // The memory the largest point's tanks take on the device.
  std::size_t point_bytes = 1;
  for (const auto& p : c.points) {
    std::size_t bytes = 0;
    const std::size_t runs_per_mode =
        p.run.waves.type == config::WaveType::regular ? p.run.waves.frequencies.size() : 1;
    const auto coupled =
        std::size_t(std::count(p.run.modes.begin(), p.run.modes.end(), config::TankMode::coupled));
    for (const auto& t : p.run.tanks)
      bytes += slosh::device_bytes_per_tank(tank::grid_shape(t), t.chamfered());
    point_bytes = std::max(point_bytes, bytes * runs_per_mode * coupled);
  }
  const std::size_t free_bytes = memory_available();
  if (free_bytes > 0)
    per = std::min(per, std::max<std::size_t>(1, free_bytes / 2 / point_bytes));
  return per;
}

std::vector<std::vector<std::size_t>> sweep_batches(const config::SweepCase& c,
                                                    std::size_t per_batch) {
  std::vector<std::vector<std::size_t>> batches;
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    auto open = std::find_if(batches.begin(), batches.end(), [&](const auto& b) {
      return b.size() < per_batch &&
             coupling::batch_conflict(c.points[b.front()].run, c.points[k].run).empty();
    });
    if (open == batches.end())
      batches.push_back({k});
    else
      open->push_back(k);
  }
  return batches;
}

SweepSummary run_sweep_job(const config::SweepCase& c, const JobOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const parallel::Placement& where = parallel::placement();
  SweepSummary summary;
  summary.points = int(c.points.size());
  summary.table_file = options.out_dir + "/sweep.h5";

  // Rank 0 decides what each point needs and which batch it runs in, and computes the hulls'
  // databases before any point runs, so that no two processes write one file; every process
  // then takes its share. plan: each point's action, then each point's batch (-1: none).
  const std::size_t np = c.points.size();
  std::vector<int> plan(2 * np, -1);
  const std::vector<std::string> hydro_dir = sweep_hydro_dirs(c, options.out_dir);
  parallel::on_root(
      [&] {
        std::filesystem::create_directories(options.out_dir);
        std::vector<Action> action = plan_points(c, options);
        plan_batches(c, options, where.size, action, plan);
        for (std::size_t k = 0; k < np; ++k) {
          plan[k] = int(action[k]);
          if (action[k] != Action::keep)
            run_hydro_job(c.points[k].run.ship.hydro, hydro_dir[k], options.progress);
        }
      },
      sweep_exit_code);
  parallel::broadcast_from_root(plan);
  std::map<int, std::vector<std::size_t>> batch_points;
  for (std::size_t k = 0; k < np; ++k)
    if (plan[np + k] >= 0)
      batch_points[plan[np + k]].push_back(k);
  summary.batches = int(batch_points.size());

  // The batches, dealt out in turn: batch i goes to rank i mod size.
  std::exception_ptr failure;
  int computed = 0, resumed = 0;
  double launches = 0, substeps = 0;
  const int kept = int(std::count(plan.begin(), plan.begin() + long(np), int(Action::keep)));
  for (const auto& [batch, members] : batch_points) {
    if (batch % where.size != where.rank || failure)
      continue;
    const bool resume = Action(plan[members.front()]) == Action::resume;
    std::vector<BatchPoint> points;
    for (const std::size_t k : members) {
      std::string label;
      for (std::size_t i = 0; i < c.parameters.size(); ++i)
        label += (i ? ", " : "") + c.parameters[i].key + " = " + c.points[k].values[i];
      if (options.progress)
        std::fprintf(stderr, "%ssweep: point %zu / %zu (%s)%s, batch %d / %zu\n",
                     parallel::rank_prefix().c_str(), k + 1, np, label.c_str(),
                     resume ? ": resumed" : "", batch + 1, batch_points.size());
      points.push_back(
          {&c.points[k].run, sweep_point_dir(options.out_dir, k, np), hydro_dir[k], long(k)});
    }
    JobOptions batch_options = options;
    batch_options.resume = resume;
    const BatchOutcome outcome = run_batch(points, batch_options);
    computed += outcome.computed;
    resumed += outcome.resumed;
    launches += outcome.launches;
    substeps += outcome.substeps;
    // This rank stops after a failure; the others finish their batches, which a --resume then
    // keeps.
    failure = outcome.failure;
  }
  parallel::agree(failure, sweep_exit_code);
  summary.computed = parallel::sum_over_processes(computed);
  summary.resumed = parallel::sum_over_processes(resumed);
  summary.reused = kept;
  summary.tank_launches = parallel::sum_over_processes(launches);
  summary.tank_substeps = parallel::sum_over_processes(substeps);
  if (where.rank != 0) {
    summary.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary; // rank 0 writes the table
  }

  // The table: every run of every point, one row each.
  std::vector<Table> tables;
  std::vector<bool> present;
  std::vector<double> point_of_row;
  gather_tables(c, options.out_dir, tables, present, point_of_row);
  const hsize_t nr = point_of_row.size();
  io::write_sealed_file(summary.table_file, [&](hid_t file) {
    io::write_run_attributes(file, "sweep", c.yaml, c.source);
    io::write_dataset(file, "/sweep/parameters/point", {nr}, point_of_row.data(), "1",
                      "The sweep point of each row (its series: points/<point>/results.h5)");
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      const auto& p = c.parameters[i];
      std::vector<double> column;
      bool numeric = true;
      for (std::size_t r = 0; r < nr; ++r) {
        const std::size_t k = std::size_t(point_of_row[r]);
        double v = 0;
        numeric = numeric && is_number(c.points[k].values[i], v);
        column.push_back(v);
      }
      const std::string path = "/sweep/parameters/" + p.key;
      if (numeric) {
        io::write_dataset(file, path, {nr}, column.data(), "as in the run case",
                          "The swept value of each row");
      } else {
        // Not numbers (names, lists): the index into the listed values, which are an attribute.
        for (std::size_t r = 0; r < nr; ++r) {
          const std::string& text = c.points[std::size_t(point_of_row[r])].values[i];
          column[r] = double(std::find(p.values.begin(), p.values.end(), text) - p.values.begin());
        }
        io::write_dataset(file, path, {nr}, column.data(), "1",
                          "Index into the attribute `values` (YAML, one per line)");
        io::H5Dataset ds(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open " + path);
        std::string listed;
        for (const auto& v : p.values)
          listed += v + "\n";
        io::write_string_attribute(ds.get(), "values", listed);
      }
    }
    for (std::size_t t = 0; t < std::size(kRunTables); ++t) {
      if (!present[t])
        continue;
      const auto& tb = tables[t];
      std::vector<hsize_t> shape{nr};
      if (tb.columns > 1 || !tb.sensors.empty()) // a sensor table keeps its columns' axis
        shape.push_back(tb.columns);
      io::write_dataset(file, kRunTables[t], shape, tb.data.data(), tb.units, tb.description);
      if (!tb.sensors.empty()) {
        io::H5Dataset ds(H5Dopen2(file, kRunTables[t], H5P_DEFAULT), "open pressure table");
        io::write_string_attribute(ds.get(), "sensors", tb.sensors);
      }
    }
  });

  for (hsize_t r = 0; r < nr; ++r) {
    SweepRow row;
    row.point = int(point_of_row[r]);
    row.omega = tables[0].data[r];
    row.coupled = tables[1].data[r] != 0;
    row.regular = present[2];
    for (int i = 0; i < 6; ++i) {
      if (row.regular)
        row.amplitude[i] = tables[2].data[r * 6 + i];
      row.std_dev[i] = tables[11].data[r * 6 + i];
    }
    summary.rows.push_back(row);
  }
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

} // namespace shipslosh::jobs

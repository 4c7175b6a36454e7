#include "host/jobs/sweep_job.hpp"

#include "host/io/hdf5.hpp"
#include "host/io/output_lock.hpp"
#include "host/io/run_info.hpp"
#include "host/io/sealed_file.hpp"
#include "host/io/stop_signal.hpp"
#include "host/jobs/hydro_job.hpp"
#include "host/parallel/processes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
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
    "/sweep/results/motion_std",       "/sweep/results/motion_max"};

struct Table {
  std::vector<double> data;
  hsize_t columns = 1;
  std::string units, description;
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
      if (!here)
        throw std::runtime_error(std::string("sweep: point ") + std::to_string(k) + " has no " +
                                 kRunTables[t] +
                                 " (its waves differ in kind from point 0's, or an older shipslosh "
                                 "wrote it); sweep one kind of sea at a time, with one version");
      std::vector<hsize_t> shape;
      const auto v = io::read_dataset(f.get(), kRunTables[t], shape);
      tables[t].columns = shape.size() > 1 ? shape[1] : 1;
      tables[t].data.insert(tables[t].data.end(), v.begin(), v.end());
      if (k == 0) {
        io::H5Dataset ds(H5Dopen2(f.get(), kRunTables[t], H5P_DEFAULT),
                         std::string("open ") + kRunTables[t]);
        tables[t].units = io::read_string_attribute(ds.get(), "units");
        tables[t].description = io::read_string_attribute(ds.get(), "description");
      }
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

SweepSummary run_sweep_job(const config::SweepCase& c, const JobOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const parallel::Placement& where = parallel::placement();
  SweepSummary summary;
  summary.points = int(c.points.size());
  summary.table_file = options.out_dir + "/sweep.h5";

  // Rank 0 decides what each point needs and computes the hulls' databases before any point
  // runs, so that no two processes write one file; every process then takes its share.
  std::vector<int> plan(c.points.size(), int(Action::compute));
  const std::vector<std::string> hydro_dir = sweep_hydro_dirs(c, options.out_dir);
  parallel::on_root(
      [&] {
        std::filesystem::create_directories(options.out_dir);
        const std::vector<Action> action = plan_points(c, options);
        for (std::size_t k = 0; k < c.points.size(); ++k) {
          plan[k] = int(action[k]);
          if (action[k] != Action::keep)
            run_hydro_job(c.points[k].run.ship.hydro, hydro_dir[k], options.progress);
        }
      },
      sweep_exit_code);
  parallel::broadcast_from_root(plan);

  // The points to run, dealt out in turn: point i of them goes to rank i mod size.
  std::exception_ptr failure;
  int dealt = 0, computed = 0, resumed = 0, kept = 0;
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    const auto action = Action(plan[k]);
    if (action == Action::keep) {
      ++kept;
      continue;
    }
    if (dealt++ % where.size != where.rank || failure)
      continue;
    const std::string dir = sweep_point_dir(options.out_dir, k, c.points.size());
    std::string label;
    for (std::size_t i = 0; i < c.parameters.size(); ++i)
      label += (i ? ", " : "") + c.parameters[i].key + " = " + c.points[k].values[i];
    if (options.progress)
      std::fprintf(stderr, "%ssweep: point %zu / %zu (%s)%s\n", parallel::rank_prefix().c_str(),
                   k + 1, c.points.size(), label.c_str(),
                   action == Action::resume ? ": resumed" : "");
    JobOptions point_options = options;
    point_options.out_dir = dir;
    point_options.hydro_dir = hydro_dir[k];
    point_options.resume = action == Action::resume;
    try {
      run_coupled_job(c.points[k].run, point_options);
      ++(point_options.resume ? resumed : computed);
    } catch (...) {
      // This rank stops; the others finish their points, which a --resume then keeps.
      failure = std::current_exception();
    }
  }
  parallel::agree(failure, sweep_exit_code);
  summary.computed = parallel::sum_over_processes(computed);
  summary.resumed = parallel::sum_over_processes(resumed);
  summary.reused = kept;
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
      if (tb.columns > 1)
        shape.push_back(tb.columns);
      io::write_dataset(file, kRunTables[t], shape, tb.data.data(), tb.units, tb.description);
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

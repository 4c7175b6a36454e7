// A bad case stops the `tank` job before any work: exit code 2, one message naming the file,
// line and key path, and no output directory or file (a table of bad inputs).
#include "paths.hpp"

#include <catch2/catch_test_macros.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// A valid base case; the table below edits single lines of it (line numbers are 1-based).
const std::vector<std::string> base_lines = {
    "title: test",                                         // 1
    "tank:",                                               // 2
    "  length: 0.1",                                       // 3
    "  breadth: 1.0",                                      // 4
    "  height: 0.6",                                       // 5
    "  filling: 0.5",                                      // 6
    "  cells: [1, 20, 12]",                                // 7
    "motion:",                                             // 8
    "  harmonics:",                                        // 9
    "    - {dof: sway, amplitude: 0.005, frequency: 4.5}", // 10
    "solver:",                                             // 11
    "  end_time: 0.05",                                    // 12
    "output:",                                             // 13
    "  interval: 0.01",                                    // 14
};

struct BadInput {
  std::string label;
  int line;                // line to replace (0: none), or -1 to drop it
  std::string replacement; // may hold several lines
  std::vector<std::string> overrides;
  std::string expect_where;    // ":<line>:" or "command line"
  std::string expect_key;      // key path in the message ("" when there is none)
  std::string expect_text;     // a fragment of the explanation
  std::string raw = {};        // whole file content instead of the edited base
  std::string extra_file = {}; // name of an extra file written beside the case
  std::string extra_content = {};
  int drop_line = 0; // a further line to remove
};

std::string edited(const BadInput& b) {
  if (!b.raw.empty())
    return b.raw;
  std::ostringstream out;
  for (std::size_t n = 0; n < base_lines.size(); ++n) {
    const int line = int(n) + 1;
    if (line == b.line) {
      out << b.replacement << "\n";
    } else if (-line == b.line || line == b.drop_line) {
      continue;
    } else {
      out << base_lines[n] << "\n";
    }
  }
  if (b.line == 0)
    out << b.replacement;
  return out.str();
}

const std::vector<BadInput> table = {
    {"malformed YAML (unclosed list)", 7, "  cells: [1, 20, 12", {}, ":8:", "", "malformed YAML"},
    {"unknown key", 3, "  lenght: 0.1", {}, ":3:", "tank.lenght", "unknown key"},
    {"negative length", 3, "  length: -0.1", {}, ":3:", "tank.length", "outside the allowed range"},
    {"filling above one",
     6,
     "  filling: 1.2",
     {},
     ":6:",
     "tank.filling",
     "outside the allowed range (0, 1)"},
    {"filling of zero",
     6,
     "  filling: 0",
     {},
     ":6:",
     "tank.filling",
     "outside the allowed range (0, 1)"},
    {"grid of zero cells",
     7,
     "  cells: [1, 0, 12]",
     {},
     ":7:",
     "tank.cells.1",
     "outside the allowed range"},
    {"empty file", 0, "", {}, ":1:", "", "empty", " \n"},
    {"binary garbage",
     0,
     "",
     {},
     ":1:",
     "",
     "not a YAML text file",
     std::string("\x7f"
                 "ELF\x02\x01\x01\0\0\0",
                 10)},
    {"missing motion table file",
     9,
     "  table: no_such_motion.csv",
     {},
     ":9:",
     "motion.table",
     "cannot open",
     "",
     "",
     "",
     10},
    {"missing required key", -5, "", {}, ":3:", "tank.height", "missing required key 'height'"},
    {"misspelt key", 5, "  hieght: 0.6", {}, ":5:", "tank.hieght", "did you mean 'height'?"},
    {"wrong type", 3, "  length: long", {}, ":3:", "tank.length", "expected a number"},
    {"unknown degree of freedom",
     10,
     "    - {dof: swing, amplitude: 0.005, frequency: 4.5}",
     {},
     ":10:",
     "motion.harmonics.0.dof",
     "not one of"},
    {"unknown top-level key", 0, "extra: 1\n", {}, ":15:", "extra", "unknown key"},
    {"NaN value", 3, "  length: .nan", {}, ":3:", "tank.length", "finite"},
    {"CFL out of range",
     12,
     "  end_time: 0.05\n  cfl: 0.9",
     {},
     ":13:",
     "solver.cfl",
     "outside the allowed range"},
    {"negative end time",
     12,
     "  end_time: -1",
     {},
     ":12:",
     "solver.end_time",
     "outside the allowed range"},
    {"unknown advection scheme",
     12,
     "  end_time: 0.05\n  momentum_advection: central",
     {},
     ":13:",
     "solver.momentum_advection",
     "not one of"},
    {"cells not a list", 7, "  cells: 20", {}, ":7:", "tank.cells", "three integers"},
    {"probe outside the tank",
     7,
     "  cells: [1, 20, 12]\n  wave_probes:\n    - {name: p, y: 2.0}",
     {},
     ":9:",
     "tank.wave_probes.0.y",
     "outside the allowed range"},
    {"sensor off the walls",
     7,
     "  cells: [1, 20, 12]\n  pressure_probes:\n    - {name: s, position: [0, 0.2, 0.3], size: "
     "[0.05, "
     "0.1]}",
     {},
     ":9:",
     "tank.pressure_probes.0.position",
     "must be on one of the tank's six walls"},
    {"sensor beyond its wall",
     7,
     "  cells: [1, 20, 12]\n  pressure_probes:\n    - {name: s, position: [0, 0.5, 0.55], size: "
     "[0.05, "
     "0.2]}",
     {},
     ":9:",
     "tank.pressure_probes.0.size",
     "reaches beyond its wall"},
    {"chamfer wider than half the breadth",
     5,
     "  height: 0.6\n  chamfers:\n    lower: {width: 0.6, height: 0.1}",
     {},
     ":7:",
     "tank.chamfers.lower.width",
     "outside the allowed range"},
    {"chamfers as high as the tank",
     5,
     "  height: 0.6\n  chamfers:\n    lower: {width: 0.2, height: 0.3}\n    upper: {width: 0.2, "
     "height: 0.3}",
     {},
     ":8:",
     "tank.chamfers.upper",
     "as high as the tank"},
    {"unknown chamfer key",
     5,
     "  height: 0.6\n  chamfers:\n    lower: {width: 0.2, hieght: 0.1}",
     {},
     ":7:",
     "tank.chamfers.lower.hieght",
     "unknown key"},
    {"sensor on the part of a wall a chamfer cuts away",
     7,
     "  cells: [1, 20, 12]\n  chamfers:\n    lower: {width: 0.2, height: 0.2}\n  pressure_probes:\n"
     "    - {name: s, position: [0, 0.5, 0.1], size: [0.05, 0.05]}",
     {},
     ":11:",
     "tank.pressure_probes.0.size",
     "beyond the chamfered section's wall"},
    {"sensor on a chamfer reaching past its end",
     7,
     "  cells: [1, 20, 12]\n  chamfers:\n    lower: {width: 0.2, height: 0.2}\n  pressure_probes:\n"
     "    - {name: s, position: [0, 0.4, 0.1], size: [0.05, 0.3]}",
     {},
     ":11:",
     "tank.pressure_probes.0.size",
     "beyond its wall (the lower port chamfer"},
    {"override out of range",
     0,
     "",
     {"tank.filling=1.5"},
     "command line (--set tank.filling=1.5)",
     "tank.filling",
     "outside the allowed range"},
    {"override of an unknown key",
     0,
     "",
     {"tank.colour=red"},
     "command line (--set tank.colour=red)",
     "tank.colour",
     "unknown key"},
    {"malformed override",
     0,
     "",
     {"tank.filling"},
     "command line (--set tank.filling)",
     "",
     "expected --set key.path=value"},
    {"top level is a list", 0, "", {}, ":1:", "", "must be a mapping", "- a\n- b\n"},
    {"section is not a mapping",
     0,
     "",
     {},
     ":2:",
     "tank",
     "expected a mapping",
     "title: x\ntank: 5\n"},
    {"malformed motion table",
     9,
     "  table: bad.csv",
     {},
     ":9:",
     "motion.table",
     "bad.csv:3: not a number",
     "",
     "bad.csv",
     "t,surge,sway,heave,roll,pitch,yaw\n0,0,0,0,0,0,0\n0.1,0,x,0,0,0,0\n0.2,0,0,0,0,0,0\n",
     10},
    {"zero density",
     0,
     "fluid:\n  density: 0\n",
     {},
     ":16:",
     "fluid.density",
     "outside the allowed range"},
    {"output interval longer than the run",
     14,
     "  interval: 1.0",
     {},
     ":14:",
     "output.interval",
     "longer than solver.end_time"},
    {"liquid thinner than a cell",
     6,
     "  filling: 0.05",
     {},
     ":6:",
     "tank.filling",
     "less than one cell deep"},
    {"member on a tank wall",
     7,
     "  cells: [1, 20, 12]\n  members:\n    - {normal: y, at: 0.49}",
     {},
     ":9:",
     "tank.members.0.at",
     "falls on a tank wall"},
    {"member interval reversed",
     7,
     "  cells: [1, 20, 12]\n  members:\n    - {normal: y, at: 0.0, z: [0.3, 0.1]}",
     {},
     ":9:",
     "tank.members.0.z",
     "from < to"},
    {"member normal unknown",
     7,
     "  cells: [1, 20, 12]\n  members:\n    - {normal: w, at: 0.0}",
     {},
     ":9:",
     "tank.members.0.normal",
     "not one of"},
    {"fill leaving no gas",
     6,
     "  filling: 0.95",
     {},
     ":6:",
     "tank.filling",
     "less than one cell of gas"},
    {"min_dt above max_dt",
     12,
     "  end_time: 0.05\n  max_dt: 0.001\n  min_dt: 0.01",
     {},
     ":14:",
     "solver.min_dt",
     "smaller than solver.max_dt"},
    {"missing case file", 0, "", {}, "does_not_exist.yaml", "", "cannot open the case file"},
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST_CASE("bad case files stop the tank job with file, line and key", "[case][cli]") {
  REQUIRE(table.size() >= 20);
  const fs::path root =
      fs::temp_directory_path() / ("shipslosh_bad_inputs_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  int index = 0;
  for (const auto& b : table) {
    DYNAMIC_SECTION(b.label) {
      const fs::path dir = root / std::to_string(index);
      fs::create_directories(dir);
      fs::path case_file = dir / "case.yaml";
      if (b.label == "missing case file") {
        case_file = dir / "does_not_exist.yaml";
      } else {
        std::ofstream(case_file, std::ios::binary) << edited(b);
      }
      if (!b.extra_file.empty())
        std::ofstream(dir / b.extra_file) << b.extra_content;
      const fs::path out = dir / "out";
      const fs::path err = dir / "stderr.txt";
      std::string cmd =
          std::string(SHIPSLOSH_EXE) + " tank " + case_file.string() + " --out " + out.string();
      for (const auto& o : b.overrides)
        cmd += " --set '" + o + "'";
      cmd += " > /dev/null 2> " + err.string();
      const int status = std::system(cmd.c_str());
      const std::string message = slurp(err);
      INFO("command: " << cmd);
      INFO("message: " << message);
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 2);
      CHECK(message.find(b.expect_where) != std::string::npos);
      if (b.expect_where.rfind(":", 0) == 0)
        CHECK(message.find(case_file.string() + b.expect_where) != std::string::npos);
      if (!b.expect_key.empty())
        CHECK(message.find(" " + b.expect_key + ": ") != std::string::npos);
      CHECK(message.find(b.expect_text) != std::string::npos);
      // One line, and nothing written.
      CHECK(std::count(message.begin(), message.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(out));
    }
    ++index;
  }
  fs::remove_all(root);
}

namespace {
// The `run` job's bad cases: a valid hull and run case, each row replacing the run case whole.
const char* run_hull = R"(job: hydro
body:
  mesh: {generator: box, length: 10, breadth: 4, draft: 2, panels: [4, 2, 2]}
  centre_of_gravity: [0, 0, -0.5]
frequencies: {min: 0.5, max: 2.0, count: 4}
headings: {min: 90, max: 90, count: 1}
)";

struct BadRun {
  std::string label, text, expect_line, expect_key, expect_text;
};

const std::vector<BadRun> run_table = {
    {"a coupled run's chamfer wider than half its tank",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: none}\ntanks:\n  - {name: t, length: 2, "
     "breadth: 2, height: 1, filling: 0.5, cells: [1, 8, 8], chamfers: {lower: {width: 1.3, "
     "height: 0.3}}}\nsolver: {end_time: 1}\n",
     ":4:", "tanks.0.chamfers.lower.width", "outside the allowed range"},
    {"missing hull case",
     "ship: {hydro_case: nowhere.yaml}\nwaves: {type: none}\nsolver: {end_time: 1}\n",
     ":1:", "ship.hydro_case", "no such file"},
    {"unknown wave type",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: choppy}\nsolver: {end_time: 1}\n",
     ":2:", "waves.type", "not one of"},
    {"frequency outside the database",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: regular, amplitude: 1, frequency: 3.0}\nsolver: "
     "{end_time: 1}\n",
     ":2:", "waves.frequency", "[0.5, 2]"},
    {"frequency and frequencies",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: regular, amplitude: 1, frequency: 1.0, "
     "frequencies: {min: 1, max: 2, count: 2}}\nsolver: {end_time: 1}\n",
     ":2:", "waves.frequency", "either"},
    {"unknown degree of freedom",
     "ship: {hydro_case: hull.yaml, dofs: [roll, wobble]}\nwaves: {type: none}\nsolver: {end_time: "
     "1}\n",
     ":1:", "ship.dofs.1", "not one of"},
    {"initial motion on a held dof",
     "ship: {hydro_case: hull.yaml, dofs: [roll], initial_motion: [0, 0, 0.1, 0, 0, 0]}\nwaves: "
     "{type: none}\nsolver: {end_time: 1}\n",
     ":1:", "ship.initial_motion", "holds at zero"},
    {"cargo heavier than the ship",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: none}\ntanks:\n  - {name: t, length: 10, "
     "breadth: 4, height: 4, filling: 0.8, cells: [1, 4, 10]}\nsolver: {end_time: 1}\n",
     ":4:", "tanks", "not lighter"},
    {"two tanks of one name",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: none}\ntanks:\n  - {name: t, length: 1, "
     "breadth: 1, height: 1, filling: 0.5, cells: [1, 4, 4]}\n  - {name: t, length: 1, breadth: 1, "
     "height: 1, filling: 0.5, cells: [1, 4, 4]}\nsolver: {end_time: 1}\n",
     ":5:", "tanks.1.name", "two tanks"},
    {"heading outside the database",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: regular, amplitude: 1, frequency: 1.0, heading: "
     "180}\nsolver: {end_time: 1}\n",
     ":2:", "waves.heading", "has headings 90.000000 to 90.000000 deg"},
    {"spreading beyond the database's headings",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: jonswap, hs: 1, tp: 6, spreading_exponent: "
     "2}\nsolver: {end_time: 1}\n",
     ":2:", "waves.spreading_exponent", "spreads the waves to heading"},
    {"direction bins without spreading",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: jonswap, hs: 1, tp: 6, directions: 9}\nsolver: "
     "{end_time: 1}\n",
     ":2:", "waves.directions", "needs waves.spreading_exponent"},
    {"unknown radiation memory",
     "ship: {hydro_case: hull.yaml, radiation: prony}\nwaves: {type: none}\nsolver: {end_time: "
     "1}\n",
     ":1:", "ship.radiation", "not one of"},
    {"state-space order out of range",
     "ship: {hydro_case: hull.yaml, radiation: state_space, state_space_order: 0}\nwaves: {type: "
     "none}\nsolver: {end_time: 1}\n",
     ":1:", "ship.state_space_order", "outside the allowed range"},
    {"negative station-keeping period",
     "ship: {hydro_case: hull.yaml, station_keeping_period: -300}\nwaves: {type: none}\nsolver: "
     "{end_time: 1}\n",
     ":1:", "ship.station_keeping_period", "outside the allowed range"},
    {"unknown mode",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: none}\nmodes: [frozen, liquid]\nsolver: "
     "{end_time: 1}\n",
     ":3:", "modes.1", "not one of"},
    {"misspelt key",
     "ship: {hydro_case: hull.yaml, roll_dampin: 0.1}\nwaves: {type: none}\nsolver: {end_time: "
     "1}\n",
     ":1:", "ship.roll_dampin", "roll_damping"},
    {"coupling step longer than the run",
     "ship: {hydro_case: hull.yaml}\nwaves: {type: none}\nsolver: {end_time: 1, dt: 0.8}\n",
     ":3:", "solver.dt", "half"},
};
} // namespace

namespace {
// Each row's case, written beside the given support files, must stop `shipslosh JOB` before any
// output with exit code 2 and one line naming the file, line and key.
void check_bad_cases(const std::string& job, const std::vector<BadRun>& table,
                     const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path root =
      fs::temp_directory_path() / ("shipslosh_bad_" + job + "_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  for (const auto& [name, text] : files)
    std::ofstream(root / name) << text;
  int index = 0;
  for (const auto& b : table) {
    DYNAMIC_SECTION(b.label) {
      const fs::path case_file = root / ("case" + std::to_string(index) + ".yaml");
      std::ofstream(case_file) << b.text;
      const fs::path out = root / ("out" + std::to_string(index));
      const fs::path err = root / ("stderr" + std::to_string(index) + ".txt");
      const std::string cmd = std::string(SHIPSLOSH_EXE) + " " + job + " " + case_file.string() +
                              " --out " + out.string() + " > /dev/null 2> " + err.string();
      const int status = std::system(cmd.c_str());
      const std::string message = slurp(err);
      INFO("message: " << message);
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 2);
      CHECK(message.find(case_file.string() + b.expect_line) != std::string::npos);
      CHECK(message.find(" " + b.expect_key + ": ") != std::string::npos);
      CHECK(message.find(b.expect_text) != std::string::npos);
      CHECK(std::count(message.begin(), message.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(out));
    }
    ++index;
  }
  fs::remove_all(root);
}
} // namespace

TEST_CASE("bad case files stop the run job with file, line and key", "[case][cli]") {
  check_bad_cases("run", run_table, {{"hull.yaml", run_hull}});
}

namespace {
// The `sweep` job's bad cases, over a valid run case of the box hull above.
const char* sweep_base =
    "job: run\nship: {hydro_case: hull.yaml}\nwaves: {type: regular, amplitude: 1, frequency: "
    "1.0}\n"
    "tanks:\n  - {name: t, length: 2, breadth: 2, height: 1, filling: 0.5, cells: [1, 4, 4]}\n"
    "solver: {end_time: 1}\n";
const std::vector<BadRun> sweep_table = {
    {"base case missing",
     "job: sweep\ncase: nowhere.yaml\nparameters:\n  - {key: waves.amplitude, values: [1]}\n",
     ":2:", "case", "no such file"},
    {"base case of another job",
     "job: sweep\ncase: hull.yaml\nparameters:\n  - {key: waves.amplitude, values: [1]}\n",
     ":2:", "case", "must be a `run` case"},
    {"no parameters", "job: sweep\ncase: base.yaml\n", ":1:", "parameters", "at least one"},
    {"empty value list",
     "job: sweep\ncase: base.yaml\nparameters:\n  - {key: waves.amplitude, values: []}\n",
     ":4:", "parameters.0.values", "non-empty list"},
    {"a key varied twice",
     "job: sweep\ncase: base.yaml\nparameters:\n  - {key: waves.amplitude, values: [1]}\n  - {key: "
     "waves.amplitude, values: [2]}\n",
     ":5:", "parameters.1.key", "varied twice"},
    {"zip of unequal lists",
     "job: sweep\ncase: base.yaml\ncombine: zip\nparameters:\n  - {key: waves.amplitude, values: "
     "[1, 2]}\n  - {key: tanks.0.filling, values: [0.3]}\n",
     ":6:", "parameters.1.values", "one length"},
    {"a value the run case refuses",
     "job: sweep\ncase: base.yaml\nparameters:\n  - {key: waves.amplitude, values: [1, 2]}\n  - "
     "{key: tanks.0.filling,\n     values: [0.3, 1.5]}\n",
     ":6:", "parameters.1.values.1", "sweep point 1 (waves.amplitude=1, tanks.0.filling=1.5)"},
    {"unknown key",
     "job: sweep\ncase: base.yaml\nparameters:\n  - {key: waves.amplitude, values: [1]}\ngird: 3\n",
     ":5:", "gird", "unknown key"},
};
} // namespace

TEST_CASE("bad sweep cases stop before any point runs, naming file, line and key", "[case][cli]") {
  check_bad_cases("sweep", sweep_table, {{"hull.yaml", run_hull}, {"base.yaml", sweep_base}});
}

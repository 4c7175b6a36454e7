// A property of every job over mutated cases: whatever a case file holds, shipslosh ends with
// exit 0 (ran), 2 (refused, with a message that names a file and line) or 3 (failed, with a
// message), never a crash; a run still going after its time is stopped by SIGTERM and must then
// end with exit 4. The mutations come from a fixed-seed generator over small valid cases of each
// job: a scalar replaced by a hostile value, a line dropped or doubled, a list emptied.
// SHIPSLOSH_MUTATIONS sets the number of cases per job (default 50).
#include "cli_runner.hpp"
#include "paths.hpp"

#include <catch2/catch_test_macros.hpp>

#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Small enough that a mutation that still runs finishes in a second or two.
const char* hull_case = R"(job: hydro
body:
  mesh: {generator: box, length: 10, breadth: 4, draft: 2, panels: [4, 2, 2]}
  centre_of_gravity: [0, 0, -0.5]
frequencies: {min: 0.5, max: 2.0, count: 3}
headings: {min: 90, max: 90, count: 1}
)";

const char* tank_case = R"(title: mutated tank
tank:
  length: 0.1
  breadth: 1.0
  height: 0.6
  filling: 0.5
  cells: [1, 20, 12]
  wave_probes:
    - {name: left, y: -0.45}
  pressure_probes:
    - {name: bottom, position: [0, -0.45, 0.02]}
  members:
    - {normal: y, at: 0.0, z: [0.0, 0.2]}
motion:
  harmonics:
    - {dof: sway, amplitude: 0.005, frequency: 4.5}
solver:
  end_time: 0.2
  cfl: 0.3
output:
  interval: 0.01
  snapshot_interval: 0.1
  checkpoint_interval: 1
)";

const char* run_case = R"(job: run
ship:
  hydro_case: hull.yaml
  roll_damping: 0.05
waves:
  type: regular
  amplitude: 0.5
  frequencies: {min: 0.6, max: 0.8, count: 2}
  heading: 90
  ramp_time: 2
tanks:
  - name: slack
    length: 4
    breadth: 3
    height: 1
    position: [0, 0, -1]
    filling: 0.5
    cells: [1, 8, 6]
modes: [frozen, coupled]
solver:
  end_time: 4
  dt: 0.1
output:
  interval: 0.5
  snapshot_interval: 2
)";

const char* sweep_case = R"(job: sweep
case: run.yaml
parameters:
  - key: tanks.0.filling
    values: [0.4, 0.6]
  - {key: waves.amplitude, values: [0.5]}
)";

const std::vector<std::string> hostile = {"-1",
                                          "0",
                                          "1e300",
                                          "-1e300",
                                          ".nan",
                                          ".inf",
                                          "-.inf",
                                          "2147483648",
                                          "9223372036854775808",
                                          "-2147483649",
                                          "1e-300",
                                          "abc",
                                          "[]",
                                          "{}",
                                          "''",
                                          "~",
                                          "[1, 2, 3, 4, 5]",
                                          "[0, 0, 0]",
                                          "\"\"",
                                          "0x7fffffff",
                                          "1.0e+309",
                                          "[[1]]",
                                          "{a: 1}",
                                          "&x 1",
                                          "!!binary AAAA"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// One mutation of `text`, chosen by `random`, and what it was (for the failure report).
std::string mutate(const std::string& text, std::uint64_t random, std::string& what) {
  auto next = [&random] {
    // splitmix64: the same stream on every platform, unlike std::uniform_int_distribution.
    random += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = random;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  std::vector<std::string> lines = lines_of(text);
  const std::size_t at = next() % lines.size();
  std::string& line = lines[at];
  const int kind = int(next() % 10);
  const std::regex scalar(R"(([:\[,{]\s*)(-?[0-9][0-9.e+-]*|[a-z_]+)(\s*[,\]}]|\s*$))");
  std::smatch m;
  if (kind < 6 && std::regex_search(line, m, scalar)) {
    // Replace the n-th scalar value of the line.
    std::vector<std::smatch> all;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), scalar);
         it != std::sregex_iterator(); ++it)
      all.push_back(*it);
    const auto& pick = all[next() % all.size()];
    const std::string value = hostile[next() % hostile.size()];
    what = "line " + std::to_string(at + 1) + ": '" + pick[2].str() + "' -> '" + value + "'";
    line = line.substr(0, std::size_t(pick.position(2))) + value +
           line.substr(std::size_t(pick.position(2) + pick.length(2)));
  } else if (kind < 7) {
    what = "line " + std::to_string(at + 1) + " dropped";
    lines.erase(lines.begin() + long(at));
  } else if (kind < 8) {
    what = "line " + std::to_string(at + 1) + " doubled";
    lines.insert(lines.begin() + long(at), line);
  } else if (kind < 9 && line.find('[') != std::string::npos &&
             line.find(']') != std::string::npos) {
    what = "line " + std::to_string(at + 1) + ": list emptied";
    line = line.substr(0, line.find('[') + 1) + line.substr(line.rfind(']'));
  } else {
    // The value of a key removed, leaving the key (null).
    const auto colon = line.find(": ");
    what = "line " + std::to_string(at + 1) + ": value removed";
    if (colon != std::string::npos)
      line = line.substr(0, colon + 1);
  }
  std::string out;
  for (const auto& l : lines)
    out += l + "\n";
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int cases_per_job() {
  const char* setting = std::getenv("SHIPSLOSH_MUTATIONS");
  return setting ? std::max(1, std::atoi(setting)) : 50;
}

// Runs every mutation of `base` (the case file of `job`, beside the unchanged `support` files).
void check_mutations(const std::string& job, const std::string& case_name, const std::string& base,
                     const std::vector<std::pair<std::string, std::string>>& support,
                     std::uint64_t seed) {
  const fs::path root =
      fs::temp_directory_path() / ("shipslosh_mutations_" + job + "_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  for (const auto& [name, text] : support)
    std::ofstream(root / name) << text;
  // The hull's database, computed once: a run or sweep whose hull case is unchanged finds it in
  // its output folder (keyed by the hull case) instead of computing it for every mutation.
  fs::path hull_database;
  if (job == "run" || job == "sweep") {
    const auto made = shipslosh::testing::run_cli("hydro " + (root / "hull.yaml").string() +
                                                  " --out " + (root / "hydro").string());
    REQUIRE(made.code == 0);
    hull_database = root / "hydro/hydro.h5";
  }
  const std::regex located(R"(\.ya?ml:[0-9]+:)");
  const int count = cases_per_job();
  int outcomes[5] = {0, 0, 0, 0, 0};
  for (int n = 0; n < count; ++n) {
    std::string what;
    const std::string text = mutate(base, seed * 1000003u + std::uint64_t(n), what);
    std::ofstream(root / case_name) << text;
    const fs::path out = root / ("out" + std::to_string(n));
    if (!hull_database.empty()) {
      fs::create_directories(out / "hydro");
      fs::copy_file(hull_database, out / "hydro/hydro.h5");
    }
    const fs::path log = root / "log.txt";
    const pid_t pid = shipslosh::testing::spawn_cli(
        job + " " + (root / case_name).string() + " --out " + out.string(), log.string());
    // Long enough for every valid mutation on an unloaded machine (sanitisers included).
    int code = shipslosh::testing::wait_cli_or_stop(pid, 60);
    const std::string message = slurp(log);
    INFO(job << " mutation " << n << ": " << what << "\n--- case:\n"
             << text << "--- output:\n"
             << message);
    CHECK((code == 0 || code == 2 || code == 3 || code == 4));
    if (code == 2)
      CHECK(std::regex_search(message, located));
    if (code == 3)
      CHECK(message.find("shipslosh: the run failed: ") != std::string::npos);
    if (code >= 0 && code <= 4)
      ++outcomes[code];
    if (std::getenv("SHIPSLOSH_MUTATIONS_VERBOSE"))
      std::printf("%s %d: exit %d, %s\n", job.c_str(), n, code, what.c_str());
    fs::remove_all(out);
  }
  std::printf(
      "%s: %d mutated cases: %d ran, %d refused, %d failed, %d stopped by SIGTERM after 60 s\n",
      job.c_str(), count, outcomes[0], outcomes[2], outcomes[3], outcomes[4]);
  fs::remove_all(root);
}

} // namespace

TEST_CASE("mutated tank cases end in exit 0, 2 or 3, never a crash", "[cli][mutations]") {
  check_mutations("tank", "case.yaml", tank_case, {}, 1);
}

TEST_CASE("mutated hydro cases end in exit 0, 2 or 3, never a crash", "[cli][mutations]") {
  check_mutations("hydro", "hull.yaml", hull_case, {}, 2);
}

TEST_CASE("mutated run cases end in exit 0, 2 or 3, never a crash", "[cli][mutations]") {
  check_mutations("run", "run.yaml", run_case, {{"hull.yaml", hull_case}}, 3);
}

TEST_CASE("mutated sweep cases end in exit 0, 2 or 3, never a crash", "[cli][mutations]") {
  check_mutations("sweep", "sweep.yaml", sweep_case,
                  {{"hull.yaml", hull_case}, {"run.yaml", run_case}}, 4);
}

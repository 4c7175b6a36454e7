// What a run does when the world around it fails: a stop signal, a full disk or file-size limit,
// a vanished or busy output folder, counts that would overflow, and damaged files of earlier runs
// (docs/output-format.md, "Exit codes and what survives").
#include "host/case/run_case.hpp"
#include "host/case/tank_case.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/sealed_file.hpp"

#include "cli_runner.hpp"
#include "paths.hpp"

#include <catch2/catch_test_macros.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace shipslosh;
using testing::run_cli;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("shipslosh_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string tank_job =
    "tank " + std::string(SHIPSLOSH_SOURCE_DIR) + "/cases/tank/sway_2d.yaml";
// Short enough to run whole in a test; a checkpoint at every sample.
const std::string short_run =
    " --set solver.end_time=0.4 --set tank.cells=[1,30,20]"
    " --set output.checkpoint_interval=1e-9 --set output.snapshot_interval=0.1";
// Long enough (minutes) that a signal sent while it runs finds it running.
const std::string long_run = " --set solver.end_time=1000 --set tank.cells=[1,100,60]";

// Every listed series of two result files, bit for bit.
void check_same_results(const fs::path& a_path, const fs::path& b_path) {
  io::H5File a = io::open_file_read(a_path.string());
  io::H5File b = io::open_file_read(b_path.string());
  for (const char* path : {"/time", "/tanks/tank/force", "/tanks/tank/moment", "/tanks/tank/volume",
                           "/tanks/tank/probes/wall_left", "/tanks/tank/snapshots/3/fraction"}) {
    INFO(path);
    std::vector<hsize_t> sa, sb;
    const auto va = io::read_dataset(a.get(), path, sa);
    const auto vb = io::read_dataset(b.get(), path, sb);
    CHECK(sa == sb);
    CHECK(va == vb);
  }
}

} // namespace

TEST_CASE("SIGTERM: the run checkpoints, says how to resume, exits 4 within seconds, and resumes",
          "[cli][signal]") {
  const fs::path root = fresh_dir("sigterm");
  const std::string out = (root / "run").string();
  testing::Child run(tank_job + " --out " + out + long_run, (root / "log1.txt").string());
  const pid_t pid = run.pid();
  REQUIRE(testing::wait_for([&] { return fs::exists(out + "/results.h5.partial"); }, 60));
  // A second run into the busy folder is refused before it writes anything, naming the holder.
  const std::string effective = slurp(out + "/case.effective.yaml");
  const auto busy = run_cli(tank_job + " --out " + out + " --set solver.end_time=3");
  INFO(busy.out);
  CHECK(busy.code == 2);
  CHECK(busy.out.find(out + " is in use by another run (process " + std::to_string(pid)) !=
        std::string::npos);
  CHECK(slurp(out + "/case.effective.yaml") == effective);

  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  const int code = run.wait(30);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  const std::string log = slurp(root / "log1.txt");
  INFO(log);
  CHECK(code == 4);
  CHECK(seconds < 10);
  CHECK(log.find("stopped by SIGTERM at t = ") != std::string::npos);
  CHECK(log.find("to continue: ") != std::string::npos);
  CHECK(log.find(" --resume") != std::string::npos);
  CHECK(fs::exists(out + "/checkpoint.h5"));
  CHECK(io::seal_problem(out + "/checkpoint.h5").empty());
  CHECK_FALSE(fs::exists(out + "/results.h5"));
  CHECK_FALSE(fs::exists(out + "/shipslosh.lock"));

  // The resumed run continues, and stops again on the next signal.
  testing::Child again(tank_job + " --out " + out + long_run + " --resume",
                       (root / "log2.txt").string());
  REQUIRE(testing::wait_for(
      [&] { return slurp(root / "log2.txt").find("resuming at t = ") != std::string::npos; }, 60));
  kill(again.pid(), SIGINT);
  const int second = again.wait(30);
  const std::string log2 = slurp(root / "log2.txt");
  INFO(log2);
  CHECK(second == 4);
  CHECK(log2.find("stopped by SIGINT") != std::string::npos);
  fs::remove_all(root);
}

TEST_CASE("a run stopped by a signal resumes bit for bit", "[cli][signal][resume]") {
  // The test hook raises SIGTERM at the 23rd sample: the stop goes through the handler and the
  // job loop, as an outside signal does, at a known place.
  const fs::path root = fresh_dir("signal_resume");
  REQUIRE(run_cli(tank_job + " --out " + (root / "whole").string() + short_run).code == 0);
  setenv("SHIPSLOSH_TEST_SIGNAL_AFTER_SAMPLES", "23", 1);
  const auto stopped = run_cli(tank_job + " --out " + (root / "split").string() + short_run);
  unsetenv("SHIPSLOSH_TEST_SIGNAL_AFTER_SAMPLES");
  INFO(stopped.out);
  REQUIRE(stopped.code == 4);
  CHECK(stopped.out.find("stopped by SIGTERM at t = 0.22 s (sample 22 of 40)") !=
        std::string::npos);
  const auto resumed =
      run_cli(tank_job + " --out " + (root / "split").string() + short_run + " --resume");
  INFO(resumed.out);
  REQUIRE(resumed.code == 0);
  CHECK(resumed.out.find("resuming at t = 0.22 s") != std::string::npos);
  check_same_results(root / "whole/results.h5", root / "split/results.h5");
  fs::remove_all(root);
}

TEST_CASE("a lock left by a killed run is taken over", "[cli][resume]") {
  const fs::path root = fresh_dir("stale_lock");
  const std::string out = (root / "run").string();
  setenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES", "10", 1);
  const auto killed = run_cli(tank_job + " --out " + out + short_run);
  unsetenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  CHECK(killed.code == 9);
  CHECK(fs::exists(out + "/shipslosh.lock")); // the file stays; its flock went with the process
  const auto resumed = run_cli(tank_job + " --out " + out + short_run + " --resume");
  INFO(resumed.out);
  CHECK(resumed.code == 0);
  CHECK_FALSE(fs::exists(out + "/shipslosh.lock"));
  fs::remove_all(root);
}

TEST_CASE("past the file-size limit a run ends with exit 3, names the file and the reason, and "
          "keeps its checkpoint",
          "[cli][disk]") {
  // RLIMIT_FSIZE (`ulimit -f`, 512-byte blocks in sh) as a stand-in for a full disk: the same
  // failed write(2), with EFBIG instead of ENOSPC.
  // The limit (200 KiB) passes the checkpoint (166 kB) and stops the results (about 310 kB with
  // a snapshot every 0.02 s) part-way.
  const fs::path root = fresh_dir("file_size");
  const std::string out = (root / "run").string();
  const std::string settings = short_run + " --set output.snapshot_interval=0.02";
  REQUIRE(run_cli(tank_job + " --out " + (root / "whole").string() + settings).code == 0);
  const std::string limited = "sh -c 'ulimit -f 400; exec " + std::string(SHIPSLOSH_EXE) + " " +
                              tank_job + " --out " + out + settings + "' 2>&1";
  std::FILE* p = popen(limited.c_str(), "r");
  std::string message;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, p))
    message.append(buffer, n);
  const int status = pclose(p);
  INFO(message);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  CHECK(message.find(out + "/") != std::string::npos);
  CHECK(message.find("File too large") != std::string::npos);
  CHECK_FALSE(fs::exists(out + "/results.h5"));
  // The last good checkpoint is whole, and so are the partial results up to it: the room for
  // each write is checked before it, so the run stops between two writes, not inside one. The
  // resumed run ends with the uninterrupted run's results.
  REQUIRE(fs::exists(out + "/checkpoint.h5"));
  CHECK(io::seal_problem(out + "/checkpoint.h5").empty());
  CHECK_FALSE(fs::exists(out + "/checkpoint.h5.partial"));
  CHECK(io::structure_problem(out + "/results.h5.partial").empty());
  const auto resumed = run_cli(tank_job + " --out " + out + settings + " --resume");
  INFO(resumed.out);
  REQUIRE(resumed.code == 0);
  check_same_results(root / "whole/results.h5", out + "/results.h5");
  fs::remove_all(root);
}

TEST_CASE("partial results damaged by a write that failed part-way are refused by --resume",
          "[cli][disk]") {
  // A write can still fail inside HDF5 (another process fills the disk between the check and the
  // write); HDF5 1.10 then leaves the file inconsistent. Simulated by damaging the partial file
  // of a killed run.
  const fs::path root = fresh_dir("damaged_partial");
  const std::string out = (root / "run").string();
  setenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES", "25", 1);
  REQUIRE(run_cli(tank_job + " --out " + out + short_run).code == 9);
  unsetenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  haddr_t offset = 0;
  {
    io::H5File f = io::open_file_read(out + "/results.h5.partial");
    io::H5Group g(H5Gopen2(f.get(), "/tanks/tank/snapshots", H5P_DEFAULT), "open the snapshots");
    H5O_info_t info;
    REQUIRE(H5Oget_info(g.get(), &info) >= 0);
    offset = info.addr;
  }
  {
    // Overwrite the group's object header.
    std::fstream f(out + "/results.h5.partial", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(offset));
    for (int i = 0; i < 64; ++i)
      f.put(char(0xff));
  }
  const auto resumed = run_cli(tank_job + " --out " + out + short_run + " --resume");
  INFO(resumed.out);
  CHECK(resumed.code == 2);
  CHECK(resumed.out.find(out + "/results.h5.partial: the partial results are damaged") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(out + "/results.h5"));
  fs::remove_all(root);
}

TEST_CASE("an output folder removed during a run ends it with exit 3 and a message",
          "[cli][disk]") {
  const fs::path root = fresh_dir("vanished");
  const std::string out = (root / "run").string();
  testing::Child run(tank_job + " --out " + out + long_run +
                         " --set output.checkpoint_interval=1e-9",
                     (root / "log.txt").string());
  REQUIRE(testing::wait_for([&] { return fs::exists(out + "/checkpoint.h5"); }, 60));
  // Moved away in one step (rename), as a removal would leave it while the run writes in it.
  fs::rename(out, root / "moved");
  const int code = run.wait(60);
  const std::string log = slurp(root / "log.txt");
  INFO(log);
  CHECK(code == 3);
  CHECK(log.find("No such file or directory") != std::string::npos);
  CHECK(log.find(out + "/") != std::string::npos);
  fs::remove_all(root);
}

TEST_CASE("counts derived from user numbers hold or are refused with a located error",
          "[case][counts]") {
  const std::string tank_case = std::string(SHIPSLOSH_SOURCE_DIR) + "/cases/tank/sway_2d.yaml";
  // interval 0.01 s: end_time = 2^31 intervals still counts exactly, in a 64-bit count.
  const auto at_2_31 = config::load_tank_case(
      tank_case, {"solver.end_time=21474836.48", "output.snapshot_interval=0"});
  CHECK(at_2_31.output.samples == 2147483648L);
  const auto at_2_53 = config::load_tank_case(
      tank_case, {"solver.end_time=90071992547409.92", "output.snapshot_interval=0"});
  CHECK(at_2_53.output.samples == 9007199254740992L);
  for (const char* end_time : {"1e300", "92233720368547758.08" /* 2^63 samples */}) {
    INFO(end_time);
    try {
      config::load_tank_case(tank_case, {std::string("solver.end_time=") + end_time});
      FAIL("accepted");
    } catch (const config::InputError& e) {
      CHECK(e.key_path() == "solver.end_time");
      CHECK(std::string(e.what()).find("more than 2^53") != std::string::npos);
    }
  }
  // The coupled run's steps (end_time / dt) likewise.
  const std::string run_case = std::string(SHIPSLOSH_SOURCE_DIR) + "/cases/art/art.yaml";
  const auto steps_2_31 = config::load_run_case(
      run_case, {"solver.end_time=107374182.4", "solver.dt=0.05", "output.snapshot_interval=0"});
  CHECK(steps_2_31.steps == 2147483648L);
  try {
    config::load_run_case(run_case, {"solver.end_time=1e300"});
    FAIL("accepted");
  } catch (const config::InputError& e) {
    CHECK(e.key_path() == "solver.end_time");
    CHECK(std::string(e.what()).find("coupling steps") != std::string::npos);
  }
  // Snapshots are numbered with an int: one per sample of 2^31 + 1 samples is refused.
  try {
    config::load_tank_case(tank_case,
                           {"solver.end_time=21474836.48", "output.snapshot_interval=0.01"});
    FAIL("accepted");
  } catch (const config::InputError& e) {
    CHECK(e.key_path() == "output.snapshot_interval");
  }
  // The CLI: exit 2 before any output, the message naming the line of the key.
  const fs::path root = fresh_dir("counts");
  const auto r =
      run_cli(tank_job + " --out " + (root / "run").string() + " --set solver.end_time=1e300");
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK(r.out.find("solver.end_time") != std::string::npos);
  CHECK_FALSE(fs::exists(root / "run"));
  fs::remove_all(root);
}

TEST_CASE("a truncated, damaged or foreign checkpoint is refused, never used", "[cli][resume]") {
  const fs::path root = fresh_dir("bad_checkpoint");
  const std::string out = (root / "run").string();
  setenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES", "10", 1);
  REQUIRE(run_cli(tank_job + " --out " + out + short_run).code == 9);
  unsetenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  const fs::path checkpoint = out + "/checkpoint.h5";
  const fs::path good = root / "good.h5";
  fs::copy_file(checkpoint, good);
  // Where the velocity field's bytes lie in the file, to damage one of them.
  haddr_t offset = 0;
  {
    io::H5File f = io::open_file_read(good.string());
    io::H5Dataset d(H5Dopen2(f.get(), "/state/u", H5P_DEFAULT), "open /state/u");
    offset = H5Dget_offset(d.get());
  }
  REQUIRE(offset != HADDR_UNDEF);
  struct Damage {
    const char* label;
    const char* expect;
  };
  for (const Damage& d : {Damage{"truncated", "truncated file"},
                          Damage{"one byte changed", "does not match its checksum"},
                          Damage{"foreign", "carries no checksum"}}) {
    DYNAMIC_SECTION(d.label) {
      fs::copy_file(good, checkpoint, fs::copy_options::overwrite_existing);
      if (std::string(d.label) == "truncated") {
        fs::resize_file(checkpoint, fs::file_size(checkpoint) / 2);
      } else if (std::string(d.label) == "one byte changed") {
        std::fstream f(checkpoint, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(std::streamoff(offset + 100));
        const char byte = char(f.get() ^ 0x10);
        f.seekp(std::streamoff(offset + 100));
        f.put(byte);
      } else {
        // Any HDF5 file not sealed by shipslosh: the run's own partial results.
        fs::copy_file(out + "/results.h5.partial", checkpoint,
                      fs::copy_options::overwrite_existing);
      }
      const auto r = run_cli(tank_job + " --out " + out + short_run + " --resume");
      INFO(r.out);
      CHECK(r.code == 2);
      CHECK(r.out.find(checkpoint.string() + ": cannot resume from this checkpoint: ") !=
            std::string::npos);
      CHECK(r.out.find(d.expect) != std::string::npos);
      CHECK_FALSE(fs::exists(out + "/results.h5"));
    }
  }
  fs::remove_all(root);
}

TEST_CASE("a damaged hull database is computed again, not used", "[cli][hydro]") {
  const fs::path root = fresh_dir("bad_hydro");
  const std::string hydro = "hydro " + std::string(SHIPSLOSH_SOURCE_DIR) +
                            "/cases/hemisphere/hemisphere.yaml --set body.mesh.divisions=4"
                            " --set frequencies.count=2 --out " +
                            (root / "h").string();
  REQUIRE(run_cli(hydro).code == 0);
  const fs::path db = root / "h/hydro.h5";
  const std::string original = slurp(db);
  REQUIRE(run_cli(hydro).out.find("is up to date") != std::string::npos);
  fs::resize_file(db, fs::file_size(db) - 100);
  const auto r = run_cli(hydro);
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK(r.out.find("truncated file") != std::string::npos);
  CHECK(r.out.find("computed again") != std::string::npos);
  CHECK(io::seal_problem(db.string()).empty());
  fs::remove_all(root);
}

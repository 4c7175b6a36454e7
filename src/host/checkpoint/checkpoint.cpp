#include "host/checkpoint/checkpoint.hpp"

#include "host/case/yaml_reader.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/sealed_file.hpp"
#include "host/version.hpp"

#include <cmath>
#include <filesystem>

namespace shipslosh::checkpoint {

namespace {

std::string join(const std::string& group, const std::string& name) {
  return (group.empty() || group == "/" ? std::string() : group) + "/" + name;
}

} // namespace

Writer::Writer(hid_t file, std::string group) : file_(file), group_(std::move(group)) {}

Writer Writer::at(const std::string& subgroup) const {
  return Writer(file_, join(group_, subgroup));
}

void Writer::put(const std::string& name, const std::vector<double>& values) const {
  put(name, values.data(), values.size());
}

// A dataset cannot be empty in every HDF5 tool, so an empty record is stored as one zero and the
// "count" attribute says how many values are real.
void Writer::put(const std::string& name, const double* values, std::size_t count) const {
  const std::string path = join(group_, name);
  const double none = 0;
  io::write_dataset(file_, path, {hsize_t(count == 0 ? 1 : count)}, count == 0 ? &none : values,
                    "-");
  io::H5Dataset ds(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  io::write_real_attribute(ds.get(), "count", double(count));
}

Reader::Reader(hid_t file, std::string file_name, std::string group)
    : file_(file), file_name_(std::move(file_name)), group_(std::move(group)) {}

Reader Reader::at(const std::string& subgroup) const {
  return Reader(file_, file_name_, join(group_, subgroup));
}

std::vector<double> Reader::list(const std::string& name) const {
  const std::string path = join(group_, name);
  if (!io::exists(file_, path))
    throw config::InputError(
        file_name_, "",
        "cannot resume: it has no record '" + path +
            "' (written by another version of shipslosh); run again without --resume");
  std::vector<hsize_t> shape;
  std::vector<double> values = io::read_dataset(file_, path, shape);
  io::H5Dataset ds(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  const double count = io::read_real_attribute(ds.get(), "count");
  if (!(count >= 0 && count <= double(values.size())))
    throw config::InputError(file_name_, "",
                             "cannot resume: record '" + path + "' is inconsistent");
  values.resize(std::size_t(count));
  return values;
}

void Reader::into(const std::string& name, double* out, std::size_t count) const {
  const std::vector<double> values = list(name);
  if (values.size() != count)
    throw config::InputError(file_name_, "",
                             "cannot resume: record '" + join(group_, name) + "' holds " +
                                 std::to_string(values.size()) + " values, not " +
                                 std::to_string(count) +
                                 " (written by another version of shipslosh or for another case)");
  std::copy(values.begin(), values.end(), out);
}

double Reader::scalar(const std::string& name) const {
  double v = 0;
  into(name, &v, 1);
  return v;
}

long Reader::integer(const std::string& name) const { return std::lround(scalar(name)); }

void write_file(const std::string& path, const std::string& case_yaml,
                const std::function<void(const Writer&)>& fill) {
  io::write_sealed_file(path, [&](hid_t file) {
    io::H5Group root = io::require_group(file, "/");
    io::write_string_attribute(root.get(), "case", case_yaml);
    io::write_string_attribute(root.get(), "shipslosh_version", project_version);
    fill(Writer(file, "/"));
  });
}

struct File::Handle {
  io::H5File file;
};

File::File(const std::string& path) : handle_(new Handle{io::open_file_read(path)}), path_(path) {
  io::H5Group root = io::require_group(handle_->file.get(), "/");
  case_yaml_ = io::read_string_attribute(root.get(), "case");
}

File::~File() = default;
File::File(File&&) noexcept = default;
File& File::operator=(File&&) noexcept = default;

Reader File::root() const { return Reader(handle_->file.get(), path_, "/"); }

void require_checkpoint(const std::string& checkpoint_path, const std::string& result_file) {
  if (!std::filesystem::exists(checkpoint_path))
    throw config::InputError(checkpoint_path, "",
                             std::filesystem::exists(result_file)
                                 ? "no checkpoint: the run in this directory is complete"
                                 : "no checkpoint to resume from; run without --resume");
  const std::string problem = io::seal_problem(checkpoint_path);
  if (!problem.empty())
    throw config::InputError(checkpoint_path, "",
                             "cannot resume from this checkpoint: " + problem +
                                 "; run without --resume to start over");
}

void require_resumable(const std::string& checkpoint_path, const std::string& result_file,
                       const std::string& checkpoint_case, const std::string& case_yaml) {
  if (checkpoint_case != case_yaml)
    throw config::InputError(checkpoint_path, "",
                             "the case differs from the one this checkpoint was written for "
                             "(see case.effective.yaml); run without --resume to start over");
  if (!std::filesystem::exists(result_file + ".partial"))
    throw config::InputError(result_file + ".partial", "",
                             "the partial results to continue are missing");
  const std::string problem = io::structure_problem(result_file + ".partial");
  if (!problem.empty())
    throw config::InputError(
        result_file + ".partial", "",
        "the partial results are damaged (" + problem +
            "), as a write that failed part-way (a full disk) leaves them; the checkpoint "
            "cannot be continued without them: run without --resume to start over");
}

void save(const Writer& out, const slosh::SloshState& s) {
  out.put("u", s.u);
  out.put("v", s.v);
  out.put("w", s.w);
  out.put("fraction", s.fraction);
  out.put("pressure", s.pressure);
  out.put("pressure_prev", s.pressure_prev);
  out.put("pressure_prev2", s.pressure_prev2);
  out.put("kinematics", s.kinematics);
  out.put("load_step", s.load_step);
  out.put("load_prev", s.load_prev);
  out.put("preconditioner", s.preconditioner);
  std::vector<double> substeps;
  for (std::size_t b = 0; b < s.dt_step.size(); ++b)
    substeps.insert(substeps.end(), {s.dt_step[b], s.dt_prev[b], s.dt_prev2[b]});
  out.put("substeps", substeps);
  out.put("sweep_parity", std::vector<double>(s.sweep_parity.begin(), s.sweep_parity.end()));
  out.put("steps", {s.time, double(s.total_steps), double(s.total_iterations)});
}

void load(const Reader& in, slosh::SloshState& s) {
  s.u = in.list("u");
  s.v = in.list("v");
  s.w = in.list("w");
  s.fraction = in.list("fraction");
  s.pressure = in.list("pressure");
  s.pressure_prev = in.list("pressure_prev");
  s.pressure_prev2 = in.list("pressure_prev2");
  s.kinematics = in.list("kinematics");
  s.load_step = in.list("load_step");
  s.load_prev = in.list("load_prev");
  s.preconditioner = in.list("preconditioner");
  // Per tank: its last three sub-steps and its sweeps' order (each tank takes its own steps).
  const std::vector<double> parity = in.list("sweep_parity");
  std::vector<double> substeps(3 * parity.size());
  in.into("substeps", substeps.data(), substeps.size());
  s.dt_step.clear();
  s.dt_prev.clear();
  s.dt_prev2.clear();
  s.sweep_parity.clear();
  for (std::size_t b = 0; b < parity.size(); ++b) {
    s.dt_step.push_back(substeps[3 * b]);
    s.dt_prev.push_back(substeps[3 * b + 1]);
    s.dt_prev2.push_back(substeps[3 * b + 2]);
    s.sweep_parity.push_back(int(std::lround(parity[b])));
  }
  double steps[3];
  in.into("steps", steps, 3);
  s.time = steps[0];
  s.total_steps = std::lround(steps[1]);
  s.total_iterations = std::lround(steps[2]);
}

void save(const Writer& out, const ship::CumminsIntegrator::State& s) {
  out.put("x", s.x.data(), 6);
  out.put("v", s.v.data(), 6);
  out.put("a", s.a.data(), 6);
  out.put("memory", s.memory.data(), 6);
  std::vector<double> history;
  history.reserve(6 * s.history.size());
  for (const auto& x : s.history)
    history.insert(history.end(), x.data(), x.data() + 6);
  out.put("history", history);
  out.put("radiation_states", s.radiation_states);
  out.put("clock", {double(s.steps), s.t});
}

void load(const Reader& in, ship::CumminsIntegrator::State& s) {
  in.into("x", s.x.data(), 6);
  in.into("v", s.v.data(), 6);
  in.into("a", s.a.data(), 6);
  in.into("memory", s.memory.data(), 6);
  const std::vector<double> history = in.list("history");
  s.history.clear();
  for (std::size_t k = 0; k + 6 <= history.size(); k += 6)
    s.history.push_back(ship::Vector6(history.data() + k));
  s.radiation_states = in.list("radiation_states");
  double clock[2];
  in.into("clock", clock, 2);
  s.steps = std::size_t(std::lround(clock[0]));
  s.t = clock[1];
}

} // namespace shipslosh::checkpoint

#include "host/io/run_info.hpp"

#include "host/io/hdf5.hpp"
#include "host/version.hpp"

#include "kernels/common/runtime.hpp"

#include <ctime>
#include <sstream>

namespace shipslosh::io {

std::string kokkos_version() { return shipslosh::kokkos_version(); }
std::string enabled_backends() { return shipslosh::enabled_backends(); }
std::string default_backend() { return backend_name(); }

std::string version_text() {
  std::ostringstream s;
  s << "shipslosh " << project_version << "\n"
    << "Kokkos " << kokkos_version() << " (backends: " << enabled_backends()
    << "; default: " << default_backend() << ")\n";
  return s.str();
}

void write_run_attributes(long file_id, const std::string& job, const std::string& case_yaml,
                          const std::string& case_file) {
  const hid_t id = static_cast<hid_t>(file_id);
  io::H5Group root = io::require_group(id, "/");
  io::write_string_attribute(root.get(), "job", job);
  io::write_string_attribute(root.get(), "case", case_yaml);
  io::write_string_attribute(root.get(), "case_file", case_file);
  io::write_string_attribute(root.get(), "shipslosh_version", project_version);
  io::write_string_attribute(root.get(), "kokkos_version", kokkos_version());
  io::write_string_attribute(root.get(), "backend", default_backend());
  io::write_string_attribute(root.get(), "backends_enabled", enabled_backends());
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  io::write_string_attribute(root.get(), "created", stamp);
}

} // namespace shipslosh::io

// What every output and `--version` report about the build: versions and enabled backends.
#pragma once

#include <string>

namespace shipslosh::io {

std::string kokkos_version();
std::string enabled_backends(); // e.g. "OpenMP Serial"
std::string default_backend();  // the execution space the kernels run on
std::string version_text();     // the full --version text
// Root attributes of a result file: case, version, Kokkos version, backend, job.
void write_run_attributes(long file_id, const std::string& job, const std::string& case_yaml,
                          const std::string& case_file);

} // namespace shipslosh::io

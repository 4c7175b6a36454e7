// Where the tests find the repository's files and the shipslosh executable: the build's own paths,
// unless SHIPSLOSH_SOURCE_DIR or SHIPSLOSH_EXE name others in the environment (a bundle of the
// binaries carried to another machine, scripts/gpu_bundle.sh).
#pragma once

#include "build_paths.hpp"

#include <cstdlib>
#include <string>

namespace shipslosh::testing {

inline std::string from_environment_or(const char* name, const char* built_in) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::string(value) : std::string(built_in);
}

inline std::string source_dir() {
  return from_environment_or("SHIPSLOSH_SOURCE_DIR", SHIPSLOSH_BUILD_SOURCE_DIR);
}
inline std::string shipslosh_exe() {
  return from_environment_or("SHIPSLOSH_EXE", SHIPSLOSH_BUILD_EXE);
}

} // namespace shipslosh::testing

#define SHIPSLOSH_SOURCE_DIR ::shipslosh::testing::source_dir()
#define SHIPSLOSH_EXE ::shipslosh::testing::shipslosh_exe()

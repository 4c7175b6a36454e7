#!/usr/bin/env bash
# The test suite: installs what is missing, builds with -Werror and runs ctest (unit and
# validation tests; `slow` ones are excluded). `scripts/test.sh asan` builds the AddressSanitizer
# + UBSan preset and runs the unit tests under it.
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_root"
preset=${1:-openmp}
bash scripts/setup.sh
bash scripts/build.sh "$preset" -DSHIPSLOSH_WERROR=ON
ctest --preset "$preset"

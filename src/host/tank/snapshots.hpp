// Snapshots of a tank's fields in a result file: its volume fraction and pressure over the
// interior cells as (nx, ny, nz) arrays under "<base>/snapshots/<index>", with their time.
#pragma once

#include "host/io/recorder.hpp"
#include "kernels/slosh/api.hpp"

#include <string>

namespace shipslosh::tank {

// Snapshot `index` of entry b of the solver's batch under `base` (e.g. "/tanks/<name>").
void write_snapshot(io::ResultFile& file, const slosh::TankBatch& solver, int b,
                    const std::string& base, int index, double time);

// Removes the snapshots from `first` on under `base`: on resuming, those written after the
// checkpoint are computed again.
void remove_snapshots_from(io::ResultFile& file, const std::string& base, long first);

} // namespace shipslosh::tank

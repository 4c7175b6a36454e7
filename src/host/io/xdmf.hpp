// XDMF description of the snapshots in a result file, so ParaView opens them as a time series
// of cell-centred fields on the tank's rectilinear grid.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace shipslosh::io {

struct SnapshotGrid {
  std::string tank;                // tank name in the HDF5 file
  std::array<int, 3> cells{};      // nx, ny, nz
  std::array<double, 3> origin{};  // lowest corner, tank frame [m]
  std::array<double, 3> spacing{}; // dx, dy, dz [m]
  std::vector<double> times;       // one per snapshot, snapshots numbered 0..n-1
  std::vector<std::string> fields; // datasets inside each snapshot group
};

// Writes `xdmf_path` describing `grid`; data live in `h5_name` (a path relative to the XDMF file).
void write_xdmf(const std::string& xdmf_path, const std::string& h5_name, const SnapshotGrid& grid);

} // namespace shipslosh::io

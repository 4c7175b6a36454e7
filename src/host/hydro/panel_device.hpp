// What the panel method keeps in the kernels' memory, for the files that drive the panel kernels
// (radiation.cpp, rankine_solver.cpp, the benchmarks and the kernel tests). Unlike radiation.hpp
// this header includes Kokkos: a file that includes it is compiled by Kokkos' compiler
// (docs/architecture.md, "Two compilers").
#pragma once

#include "host/hydro/radiation.hpp"
#include "kernels/common/types.hpp"
#include "kernels/panel/rankine.hpp"
#include "kernels/panel/wave_table.hpp"

namespace shipslosh::hydro {

struct FrequencySolver::Device {
  panel::PanelSet<MemSpace> panels;
  panel::DenseMatrix<MemSpace> rankine_image_s, rankine_image_d;
};

// The Gauss-Legendre rule (48 points) of the wave part's theta integral, in device memory.
void wave_part_rule(Vector<MemSpace>& nodes, Vector<MemSpace>& weights);

// The wave part's table (kernels/panel/wave_table.hpp), built on first use and kept for the
// process: Cartesian X in [0, 50], Y in [-16, 0] at h = 0.04; polar r in [1e-4, 2].
const panel::WaveTable<MemSpace>& wave_green_table();
// The same rule without grids: every evaluation direct (the reference the table is tested on).
panel::WaveTable<MemSpace> direct_wave_rule();

} // namespace shipslosh::hydro

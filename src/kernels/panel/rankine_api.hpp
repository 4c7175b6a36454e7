// Host-callable entry points of the panel kernels.
#pragma once

#include "kernels/panel/rankine.hpp"

namespace shipslosh::panel {

// S(i, j) = int_j 1/r dS and D(i, j) = int_j d(1/r)/dn_j dS at the centroid of panel i.
void assemble_rankine_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                               const DenseMatrix<MemSpace>& D, Real far_ratio = 4);

}  // namespace shipslosh::panel

// Launches of the panel kernels on the default execution space (the host calls these).
#include "kernels/panel/rankine_api.hpp"

namespace shipslosh::panel {

void assemble_rankine_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                               const DenseMatrix<MemSpace>& D, Real far_ratio) {
  assemble_rankine<ExecSpace>(panels, S, D, far_ratio);
}

}  // namespace shipslosh::panel

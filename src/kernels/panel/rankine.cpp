// Launches of the panel kernels on the default execution space (the host calls these).
#include "kernels/panel/rankine_api.hpp"

namespace shipslosh::panel {

void assemble_rankine_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                               const DenseMatrix<MemSpace>& D, Real far_ratio) {
  assemble_rankine<ExecSpace>(panels, S, D, far_ratio);
}

void assemble_rankine_image_matrices(const PanelSet<MemSpace>& panels,
                                     const DenseMatrix<MemSpace>& S, const DenseMatrix<MemSpace>& D,
                                     Real depth) {
  assemble_rankine_image<ExecSpace>(panels, S, D, depth);
}

void assemble_free_surface_matrices(const PanelSet<MemSpace>& panels, Real K, const FiniteDepth& fd,
                                    const WaveTable<MemSpace>& wave_table,
                                    const DenseMatrix<MemSpace>& rankine_image_s,
                                    const DenseMatrix<MemSpace>& rankine_image_d,
                                    const ComplexMatrices<MemSpace>& out, int first_lid, int rows) {
  assemble_free_surface<ExecSpace>(panels, K, fd, wave_table, rankine_image_s, rankine_image_d, out,
                                   first_lid, rows);
}

void assemble_field_matrices(const PanelSet<MemSpace>& panels,
                             const Kokkos::View<Real* [3], Kokkos::LayoutRight, MemSpace>& points,
                             Real K, const FiniteDepth& fd, const WaveTable<MemSpace>& wave_table,
                             int body_panels, const ComplexMatrices<MemSpace>& out) {
  assemble_field<ExecSpace>(panels, points, K, fd, wave_table, body_panels, out);
}

void build_wave_table_grids(WaveTable<MemSpace>& table) { build_wave_table<ExecSpace>(table); }

void build_parity_system_matrices(const ComplexMatrices<MemSpace>& m, int body_panels, int images,
                                  int parity_class, const ComplexMatrix<MemSpace>& A,
                                  const ComplexMatrix<MemSpace>& S) {
  build_parity_system<ExecSpace>(m, body_panels, images, parity_class, A, S);
}

void complex_matrix_vector(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& x,
                           const ComplexVector<MemSpace>& y) {
  complex_matvec<ExecSpace>(A, x, y);
}

GmresReport solve_gmres(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& b,
                        const ComplexVector<MemSpace>& x, Real tolerance, int restart,
                        int max_iterations) {
  return gmres<ExecSpace>(A, b, x, tolerance, restart, max_iterations);
}

void complex_matrix_block(const ComplexMatrix<MemSpace>& A, const ComplexBlock<MemSpace>& X,
                          const ComplexBlock<MemSpace>& Y) {
  complex_block_product<ExecSpace>(A, X, Y);
}

GmresReport solve_block_gmres(const ComplexMatrix<MemSpace>& A, const ComplexBlock<MemSpace>& B,
                              const ComplexBlock<MemSpace>& X, Real tolerance, int restart,
                              int max_iterations) {
  return block_gmres<ExecSpace>(A, B, X, tolerance, restart, max_iterations);
}

void assemble_infinite_frequency_matrices(const PanelSet<MemSpace>& panels,
                                          const DenseMatrix<MemSpace>& S,
                                          const DenseMatrix<MemSpace>& D, const FiniteDepth& fd) {
  assemble_infinite_frequency<ExecSpace>(panels, S, D, fd);
}

} // namespace shipslosh::panel

// Host-callable entry points of the panel kernels.
#pragma once

#include "kernels/panel/free_surface_green.hpp"
#include "kernels/panel/rankine.hpp"

namespace shipslosh::panel {

// S(i, j) = int_j 1/r dS and D(i, j) = int_j d(1/r)/dn_j dS at the centroid of panel i.
void assemble_rankine_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                               const DenseMatrix<MemSpace>& D, Real far_ratio = 4);

// The frequency-independent part of the free-surface Green function, 1/r + 1/r1, and in depth
// h > 0 (0: deep water) also the bottom's image 1/r2 (once per mesh).
void assemble_rankine_image_matrices(const PanelSet<MemSpace>& panels,
                                     const DenseMatrix<MemSpace>& S, const DenseMatrix<MemSpace>& D,
                                     Real depth = 0);

// The free-surface Green function at wavenumber K = omega^2/g: that part plus the deep-water
// wave part, from the table (or, where it has no grid, its direct rule), plus in finite depth
// (fd active, kernels/panel/finite_depth_green.hpp) the correction C. Panels from
// `first_lid` on are an interior lid on z = 0 (count() for none). Only the first `rows`
// collocation rows are assembled (out has that many rows).
void assemble_free_surface_matrices(const PanelSet<MemSpace>& panels, Real K, const FiniteDepth& fd,
                                    const WaveTable<MemSpace>& wave_table,
                                    const DenseMatrix<MemSpace>& rankine_image_s,
                                    const DenseMatrix<MemSpace>& rankine_image_d,
                                    const ComplexMatrices<MemSpace>& out, int first_lid, int rows);

// The Green function's source and dipole integrals over the first `body_panels` panels at field
// points (kernels/panel/free_surface_green.hpp, assemble_field); out is points x body_panels.
void assemble_field_matrices(const PanelSet<MemSpace>& panels,
                             const Kokkos::View<Real* [3], Kokkos::LayoutRight, MemSpace>& points,
                             Real K, const FiniteDepth& fd, const WaveTable<MemSpace>& wave_table,
                             int body_panels, const ComplexMatrices<MemSpace>& out);

// The system matrices of one parity class (kernels/panel/free_surface_green.hpp).
void build_parity_system_matrices(const ComplexMatrices<MemSpace>& m, int body_panels, int images,
                                  int parity_class, const ComplexMatrix<MemSpace>& A,
                                  const ComplexMatrix<MemSpace>& S);
// y = A x, and GMRES on A x = b (kernels/panel/dense_gmres.hpp).
void complex_matrix_vector(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& x,
                           const ComplexVector<MemSpace>& y);
GmresReport solve_gmres(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& b,
                        const ComplexVector<MemSpace>& x, Real tolerance, int restart,
                        int max_iterations);
// Y = A X, and GMRES on every column of A X = B at once, sharing the products with A (X and B
// n x k, k <= max_block_columns).
void complex_matrix_block(const ComplexMatrix<MemSpace>& A, const ComplexBlock<MemSpace>& X,
                          const ComplexBlock<MemSpace>& Y);
GmresReport solve_block_gmres(const ComplexMatrix<MemSpace>& A, const ComplexBlock<MemSpace>& B,
                              const ComplexBlock<MemSpace>& X, Real tolerance, int restart,
                              int max_iterations);

// Fills the table's grids (its rule and sizes set) on the default execution space.
void build_wave_table_grids(WaveTable<MemSpace>& table);

// The infinite-frequency Green function 1/r - 1/r1, in finite depth (fd: the infinite-
// frequency parameters) with 1/r2 and the correction.
void assemble_infinite_frequency_matrices(const PanelSet<MemSpace>& panels,
                                          const DenseMatrix<MemSpace>& S,
                                          const DenseMatrix<MemSpace>& D,
                                          const FiniteDepth& fd = FiniteDepth{});

} // namespace shipslosh::panel

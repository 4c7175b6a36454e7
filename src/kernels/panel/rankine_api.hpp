// Host-callable entry points of the panel kernels.
#pragma once

#include "kernels/panel/free_surface_green.hpp"
#include "kernels/panel/rankine.hpp"

namespace shipslosh::panel {

// S(i, j) = int_j 1/r dS and D(i, j) = int_j d(1/r)/dn_j dS at the centroid of panel i.
void assemble_rankine_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                               const DenseMatrix<MemSpace>& D, Real far_ratio = 4);

// The frequency-independent part of the free-surface Green function, 1/r + 1/r1 (once per mesh).
void assemble_rankine_image_matrices(const PanelSet<MemSpace>& panels, const DenseMatrix<MemSpace>& S,
                                     const DenseMatrix<MemSpace>& D);

// The deep-water free-surface Green function at wavenumber K = omega^2/g: that part plus the
// wave part, from the table (or, where it has no grid, its direct rule). Panels from
// `first_lid` on are an interior lid on z = 0 (count() for none). Only the first `rows`
// collocation rows are assembled (out has that many rows).
void assemble_free_surface_matrices(const PanelSet<MemSpace>& panels, Real K, const WaveTable<MemSpace>& wave_table,
                                    const DenseMatrix<MemSpace>& rankine_image_s,
                                    const DenseMatrix<MemSpace>& rankine_image_d,
                                    const ComplexMatrices<MemSpace>& out, int first_lid, int rows);

// The infinite-frequency Green function 1/r - 1/r1.
// The system matrices of one parity class (kernels/panel/free_surface_green.hpp).
void build_parity_system_matrices(const ComplexMatrices<MemSpace>& m, int body_panels, int images, int parity_class,
                                  const ComplexMatrix<MemSpace>& A, const ComplexMatrix<MemSpace>& S);
// y = A x, and GMRES on A x = b (kernels/panel/dense_gmres.hpp).
void complex_matrix_vector(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& x,
                           const ComplexVector<MemSpace>& y);
GmresReport solve_gmres(const ComplexMatrix<MemSpace>& A, const ComplexVector<MemSpace>& b,
                        const ComplexVector<MemSpace>& x, Real tolerance, int restart, int max_iterations);

// Fills the table's grids (its rule and sizes set) on the default execution space.
void build_wave_table_grids(WaveTable<MemSpace>& table);

void assemble_infinite_frequency_matrices(const PanelSet<MemSpace>& panels,
                                          const DenseMatrix<MemSpace>& S,
                                          const DenseMatrix<MemSpace>& D);

}  // namespace shipslosh::panel

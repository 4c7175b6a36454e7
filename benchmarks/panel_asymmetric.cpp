// The panel method on a body without symmetry (docs/benchmarks.md, "The panel method without
// symmetry"): floating hemispheres of about 2048 and 8192 panels moved off both planes of
// symmetry, ka = 1, six modes and one heading, deep water. Per frequency: where the time goes
// (the wave part's assembly, the systems, the potentials, the rest), for GMRES and, up to 2048
// panels, the LU; beside it the limits measured in the same run: a complex LU and a product of
// the matrix with seven vectors at the BLAS rate (OpenBLAS, loaded at run time when installed:
// scripts/setup.sh --bench). Capytaine's direct solver took about 2.9 such LUs per frequency
// (docs/references.md §2), which gives the ratio to the peer.
// `bench_panel_asymmetric [divisions ...] [--json FILE]` (divisions 26 and 52 by default:
// 2028 and 8112 panels).
#include "host/hydro/panel_device.hpp"
#include "host/hydro/radiation.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <Kokkos_Core.hpp>

#include <dlfcn.h>

#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace shipslosh;
using Complex = std::complex<double>;

template <class Work> double seconds_of(const Work& f) {
  Kokkos::fence();
  const auto start = std::chrono::steady_clock::now();
  f();
  Kokkos::fence();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// OpenBLAS's LAPACK LU and BLAS product, when the library is there.
class Blas {
public:
  Blas() {
    for (const char* name : {"libopenblas.so.0", "libopenblasp.so.0"})
      if ((library_ = dlopen(name, RTLD_NOW | RTLD_LOCAL)))
        break;
    if (!library_)
      return;
    getrf_ = reinterpret_cast<Getrf>(dlsym(library_, "zgetrf_"));
    gemm_ = reinterpret_cast<Gemm>(dlsym(library_, "zgemm_"));
  }
  bool available() const { return getrf_ && gemm_; }

  // Seconds of the LU of a random, diagonally dominant n x n matrix.
  double lu_seconds(int n) const {
    std::vector<Complex> a = random_matrix(n, n);
    for (int i = 0; i < n; ++i)
      a[std::size_t(i) * n + i] += double(n);
    std::vector<int> pivots(std::size_t(n), 0);
    int info = 0;
    return seconds_of([&] { getrf_(&n, &n, a.data(), &n, pivots.data(), &info); });
  }

  // Seconds of C = A B, A n x n, B n x columns.
  double product_seconds(int n, int columns) const {
    const std::vector<Complex> a = random_matrix(n, n), b = random_matrix(n, columns);
    std::vector<Complex> c(std::size_t(n) * columns);
    const Complex one(1, 0), zero(0, 0);
    const char no = 'N';
    return seconds_of([&] {
      gemm_(&no, &no, &n, &columns, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1,
            1);
    });
  }

private:
  using Getrf = void (*)(const int*, const int*, Complex*, const int*, int*, int*);
  using Gemm = void (*)(const char*, const char*, const int*, const int*, const int*,
                        const Complex*, const Complex*, const int*, const Complex*, const int*,
                        const Complex*, Complex*, const int*, std::size_t, std::size_t);
  static std::vector<Complex> random_matrix(int rows, int columns) {
    std::mt19937_64 generator(7);
    std::uniform_real_distribution<double> uniform(-1, 1);
    std::vector<Complex> m(std::size_t(rows) * columns);
    for (auto& x : m)
      x = {uniform(generator), uniform(generator)};
    return m;
  }
  void* library_ = nullptr;
  Getrf getrf_ = nullptr;
  Gemm gemm_ = nullptr;
};

// Best of `repeats` solves of one frequency, with the stages of the best (the first solve also
// allocates the frequency matrices and touches their pages).
struct FrequencyFigures {
  double seconds = 1e300;
  hydro::FrequencySolver::Timings stages;
  int gmres_iterations = 0;
};

FrequencyFigures time_frequency(const hydro::FrequencySolver& solver, int repeats) {
  FrequencyFigures f;
  for (int r = 0; r < repeats; ++r) {
    const double s = seconds_of([&] { solver.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
    if (s < f.seconds) {
      f.seconds = s;
      f.stages = solver.last_timings();
      f.gmres_iterations = solver.last_gmres_iterations();
    }
  }
  return f;
}

std::string figures_json(const FrequencyFigures& f) {
  std::ostringstream s;
  s << "{\"seconds\": " << f.seconds << ", \"assembly\": " << f.stages.assembly
    << ", \"systems\": " << f.stages.systems << ", \"potentials\": " << f.stages.potentials
    << ", \"rest\": " << f.stages.rest << ", \"gmres_iterations\": " << f.gmres_iterations << "}";
  return s.str();
}

void print_figures(const char* what, const FrequencyFigures& f, double capytaine) {
  std::printf("  %-6s %7.3f s per frequency: assembly %.3f, systems %.3f, potentials %.3f "
              "(GMRES iterations %d), rest %.3f",
              what, f.seconds, f.stages.assembly, f.stages.systems, f.stages.potentials,
              f.gmres_iterations, f.stages.rest);
  if (capytaine > 0)
    std::printf("; %.2fx Capytaine", capytaine / f.seconds);
  std::printf("\n");
}

} // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  std::vector<int> divisions;
  std::string json_file;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--json" && a + 1 < argc)
      json_file = argv[++a];
    else
      divisions.push_back(std::atoi(arg.c_str()));
  }
  if (divisions.empty())
    divisions = {26, 52};
  const Blas blas;
  std::printf("backend %s, %d threads; OpenBLAS %s\n", Kokkos::DefaultExecutionSpace::name(),
              Kokkos::DefaultExecutionSpace().concurrency(),
              blas.available() ? "found" : "not found (scripts/setup.sh --bench)");
  const double table_seconds = seconds_of([] { hydro::wave_green_table(); });
  std::printf("wave table: %.2f s, once per process\n", table_seconds);
  std::ostringstream json;
  json << "{\"threads\": " << Kokkos::DefaultExecutionSpace().concurrency()
       << ", \"table_seconds\": " << table_seconds << ", \"bodies\": [";
  for (std::size_t d = 0; d < divisions.size(); ++d) {
    mesh::PanelMesh body = mesh::cubed_hemisphere(1.0, divisions[d]);
    for (auto& v : body.vertices) { // off both planes of symmetry
      v[0] += 0.31;
      v[1] += 0.17;
    }
    const int n = int(body.size());
    std::optional<hydro::FrequencySolver> built;
    const double rankine_seconds = seconds_of([&] { built.emplace(body); });
    const hydro::FrequencySolver lu_solver = *built; // shares the Rankine-image part
    hydro::FrequencySolver gmres_solver = *built;
    gmres_solver.use_gmres(1e-10);
    std::printf("%d panels (%d unknowns per system): Rankine-image part %.3f s, once per mesh\n", n,
                gmres_solver.system_size(), rankine_seconds);
    const double lu_seconds = blas.available() ? blas.lu_seconds(n) : 0;
    const double product_seconds = blas.available() ? blas.product_seconds(n, 7) : 0;
    const double capytaine = 2.9 * lu_seconds;
    if (blas.available())
      std::printf("  limits: OpenBLAS complex LU %.3f s (Capytaine about %.3f s), matrix times 7 "
                  "vectors %.4f s; %.1f M wave-part pairs\n",
                  lu_seconds, capytaine, product_seconds, 1e-6 * double(n) * n);
    const FrequencyFigures gmres = time_frequency(gmres_solver, n <= 4096 ? 3 : 2);
    print_figures("GMRES", gmres, capytaine);
    FrequencyFigures lu;
    if (n <= 4096) {
      lu = time_frequency(lu_solver, 1);
      print_figures("LU", lu, capytaine);
    }
    json << (d ? ", " : "") << "{\"panels\": " << n << ", \"rankine_seconds\": " << rankine_seconds
         << ", \"blas_lu_seconds\": " << lu_seconds
         << ", \"blas_product_7_seconds\": " << product_seconds
         << ", \"gmres\": " << figures_json(gmres) << ", \"lu\": " << figures_json(lu) << "}";
  }
  json << "]}\n";
  if (!json_file.empty())
    std::ofstream(json_file) << json.str();
  return 0;
}

#include "host/tank/snapshots.hpp"

#include "host/io/hdf5.hpp"

#include <vector>

namespace shipslosh::tank {

void write_snapshot(io::ResultFile& file, const slosh::TankBatch& solver, int b,
                    const std::string& base, int index, double time) {
  const auto& g = solver.shape();
  std::vector<double> fv, pv;
  solver.interior_fields(b, fv, pv);
  file.require_room((fv.size() + pv.size()) * sizeof(double));
  const std::string at = base + "/snapshots/" + std::to_string(index);
  const std::vector<hsize_t> shape{hsize_t(g.nx), hsize_t(g.ny), hsize_t(g.nz)};
  io::write_dataset(file.id(), at + "/fraction", shape, fv.data(), "1");
  io::write_dataset(file.id(), at + "/pressure", shape, pv.data(), "Pa");
  io::H5Group group = io::require_group(file.id(), at);
  io::write_real_attribute(group.get(), "time", time);
}

void remove_snapshots_from(io::ResultFile& file, const std::string& base, long first) {
  for (long k = first;; ++k) {
    const std::string path = base + "/snapshots/" + std::to_string(k);
    if (!io::exists(file.id(), path))
      break;
    io::check(H5Ldelete(file.id(), path.c_str(), H5P_DEFAULT), "delete " + path);
  }
}

} // namespace shipslosh::tank

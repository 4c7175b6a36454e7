#include "host/io/xdmf.hpp"

#include "host/io/files.hpp"

#include <sstream>

namespace shipslosh::io {

void write_xdmf(const std::string& xdmf_path, const std::string& h5_name, const SnapshotGrid& g) {
  {
    std::ostringstream out;
    out.precision(17);
    // XDMF orders dimensions slowest first: our arrays are (x, y, z) with z fastest, so the
    // topology is given as nx+1 ny+1 nz+1 nodes and origin/spacing in the same (x, y, z) order.
    const auto& n = g.cells;
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"" << g.tank
        << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t s = 0; s < g.times.size(); ++s) {
      out << "   <Grid Name=\"snapshot " << s << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << g.times[s] << "\"/>\n"
          << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << n[0] + 1 << " "
          << n[1] + 1 << " " << n[2] + 1 << "\"/>\n"
          << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
          << "     <DataItem Dimensions=\"3\" Format=\"XML\">" << g.origin[0] << " " << g.origin[1]
          << " " << g.origin[2] << "</DataItem>\n"
          << "     <DataItem Dimensions=\"3\" Format=\"XML\">" << g.spacing[0] << " "
          << g.spacing[1] << " " << g.spacing[2] << "</DataItem>\n"
          << "    </Geometry>\n";
      for (const auto& f : g.fields)
        out << "    <Attribute Name=\"" << f << "\" Center=\"Cell\">\n"
            << "     <DataItem Dimensions=\"" << n[0] << " " << n[1] << " " << n[2]
            << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/tanks/"
            << g.tank << "/snapshots/" << s << "/" << f << "</DataItem>\n    </Attribute>\n";
      out << "   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
    write_text_file(xdmf_path, out.str());
  }
}

} // namespace shipslosh::io

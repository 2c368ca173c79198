// Snapshots and the XDMF index, see field_output.hpp.
#include "cosim/flow/field_output.hpp"

#include <cstdio>
#include <fstream>

namespace cosim::flow {

FieldWriter::FieldWriter(Recorder& r) : recorder_(r) {
  const std::string& f = r.file();
  std::size_t slash = f.find_last_of('/');
  h5_name_ = slash == std::string::npos ? f : f.substr(slash + 1);
  std::size_t dot = f.find_last_of('.');
  xdmf_path_ =
      (dot == std::string::npos || (slash != std::string::npos && dot < slash) ? f : f.substr(0, dot)) + ".xdmf";
}

static std::string group_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/fields/%04d", k);
  return buf;
}

void FieldWriter::write(const AleFlowSolver& s, double t) {
  const StructuredGrid& g = s.grid();
  const std::string group = group_name(count());
  const std::size_t rows = g.ni + 1, cols = g.nj + 1;
  recorder_.write_matrix(group + "/x", "m", g.x, rows, cols, "vertex radial coordinate");
  recorder_.write_matrix(group + "/y", "m", g.y, rows, cols, "vertex axial coordinate");
  recorder_.write_matrix(group + "/u", "m/s", s.vertex_field(s.u()), rows, cols, "radial velocity (lab frame)");
  recorder_.write_matrix(group + "/v", "m/s", s.vertex_field(s.v()), rows, cols, "axial velocity (lab frame)");
  recorder_.write_matrix(group + "/p", "Pa", s.vertex_field(s.p()), rows, cols, "pressure relative to the far field");
  if (!s.nu_tilde().empty())
    recorder_.write_matrix(group + "/eddy_viscosity", "m^2/s", s.vertex_field(s.eddy_viscosity()), rows, cols,
                           "Spalart-Allmaras eddy viscosity nu_t");
  recorder_.write_attribute(group, "time", t);
  times_.push_back(t);
  recorder_.flush();
  write_xdmf(g.ni, g.nj);
}

void FieldWriter::archive(StateArchive& a, int ni, int nj) {
  a.field("snapshot_times_s", times_);
  if (a.saving()) return;
  for (int k = count(); recorder_.exists(group_name(k)); ++k) recorder_.remove(group_name(k));
  recorder_.flush();
  write_xdmf(ni, nj);
}

void FieldWriter::write_xdmf(int ni, int nj) const {
  std::ofstream x(xdmf_path_);
  const std::string dims = std::to_string(ni + 1) + " " + std::to_string(nj + 1);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int k = 0; k < count(); ++k) {
    const std::string group = group_name(k);
    auto item = [&](const char* name) {  // written into x: no temporary strings
      x << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name_
        << ":" << group << "/" << name << "</DataItem>";
    };
    x << "   <Grid Name=\"" << group.substr(8) << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times_[k] << "\"/>\n"
      << "    <Topology TopologyType=\"2DSMesh\" Dimensions=\"" << dims << "\"/>\n"
      << "    <Geometry GeometryType=\"X_Y\">";
    item("x"), item("y");
    x << "</Geometry>\n";
    for (const char* a : {"u", "v", "p", "eddy_viscosity"}) {
      if (!recorder_.exists(group + "/" + a)) continue;  // eddy_viscosity: turbulent runs only
      x << "    <Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Node\">";
      item(a);
      x << "</Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
}

}  // namespace cosim::flow

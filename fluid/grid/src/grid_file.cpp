#include "cosim/grid/grid_file.hpp"

#include "cosim/common/h5_handle.hpp"

#include <stdexcept>
#include <vector>

namespace cosim::grid {

struct GridFile::Impl {
  std::string name;
  // Closed in reverse order of declaration: the datasets, then the group and the file.
  H5Handle file, group;
  H5Handle x, y;
  H5Handle series[6];  // time, iterations, min_jacobian, wall angle, skewness, aspect
  hsize_t frames = 0, ni1 = 0, nj1 = 0;

  void check(herr_t status, const char* what) const {
    if (status < 0) throw std::runtime_error(name + ": HDF5 error while " + what);
  }
  H5Handle create(const char* path, int rank, const hsize_t* dims, const char* unit) {
    hsize_t start[3] = {0, dims[1], rank > 2 ? dims[2] : 0}, maxd[3] = {H5S_UNLIMITED, dims[1], start[2]};
    hsize_t chunk[3] = {static_cast<hsize_t>(rank == 1 ? 256 : 1), dims[1], rank > 2 ? dims[2] : 0};
    H5Handle space = h5_space(H5Screate_simple(rank, start, maxd));
    H5Handle plist = h5_plist(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(plist, rank, chunk);
    H5Handle set = h5_dataset(H5Dcreate2(group, path, H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT));
    if (!set.valid()) throw std::runtime_error(name + ": cannot create /grid/" + path);
    attribute(set, "unit", unit);
    return set;
  }
  void attribute(hid_t obj, const char* key, const std::string& value) {
    H5Handle type = h5_type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type, value.size() + 1);
    H5Handle space = h5_space(H5Screate(H5S_SCALAR));
    H5Handle a = h5_attribute(H5Acreate2(obj, key, type, space, H5P_DEFAULT, H5P_DEFAULT));
    check(H5Awrite(a, type, value.c_str()), "writing an attribute");
  }
  void attribute(hid_t obj, const char* key, long value) {
    H5Handle space = h5_space(H5Screate(H5S_SCALAR));
    H5Handle a = h5_attribute(H5Acreate2(obj, key, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT));
    check(H5Awrite(a, H5T_NATIVE_LONG, &value), "writing an attribute");
  }
  void append(hid_t set, int rank, const double* data) {
    hsize_t dims[3] = {frames + 1, ni1, nj1};
    check(H5Dset_extent(set, dims), "extending a dataset");
    H5Handle file_space = h5_space(H5Dget_space(set));
    hsize_t offset[3] = {frames, 0, 0}, count[3] = {1, ni1, nj1};
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, offset, nullptr, count, nullptr);
    H5Handle mem = h5_space(H5Screate_simple(rank, count, nullptr));
    check(H5Dwrite(set, H5T_NATIVE_DOUBLE, mem, file_space, H5P_DEFAULT, data), "writing a frame");
  }
};

GridFile::GridFile(const std::string& file, const SurfaceLayout& layout, int nj) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.name = file;
  m.ni1 = layout.ni + 1;
  m.nj1 = nj + 1;
  m.file = h5_file(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!m.file.valid()) throw std::runtime_error(file + ": cannot create the grid file");
  m.group = h5_group(H5Gcreate2(m.file, "grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!m.group.valid()) throw std::runtime_error(file + ": cannot create the group /grid");
  m.attribute(m.group, "ni", static_cast<long>(layout.ni));
  m.attribute(m.group, "nj", static_cast<long>(nj));
  m.attribute(m.group, "surface_cells", static_cast<long>(layout.surface_cells));
  m.attribute(m.group, "body", layout.body == BodyKind::Solid ? "solid" : "thin_shell");
  const hsize_t d3[3] = {0, m.ni1, m.nj1}, d1[3] = {0, 0, 0};
  m.x = m.create("x", 3, d3, "m");
  m.y = m.create("y", 3, d3, "m");
  const char* names[6] = {"time", "iterations", "min_jacobian", "worst_wall_angle", "max_skewness", "max_aspect_ratio"};
  const char* units[6] = {"s", "1", "m2", "deg", "1", "1"};
  for (int k = 0; k < 6; ++k) m.series[k] = m.create(names[k], 1, d1, units[k]);
}

GridFile::~GridFile() = default;

void GridFile::append(double time, const StructuredGrid& g, int iterations, const QualityReport& q) {
  Impl& m = *impl_;
  if (static_cast<hsize_t>(g.ni) + 1 != m.ni1 || static_cast<hsize_t>(g.nj) + 1 != m.nj1)
    throw std::invalid_argument(m.name + ": grid size differs from the file's");
  m.append(m.x, 3, g.x.data());
  m.append(m.y, 3, g.y.data());
  const double values[6] = {time,           static_cast<double>(iterations),
                            q.min_jacobian, q.worst_wall_angle_deg,
                            q.max_skewness, q.max_aspect_ratio};
  for (int k = 0; k < 6; ++k) m.append(m.series[k], 1, &values[k]);
  ++m.frames;
  m.check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flushing");
}

}  // namespace cosim::grid

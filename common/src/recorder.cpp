#include "cosim/common/recorder.hpp"

#include "cosim/common/h5_handle.hpp"

#include <algorithm>
#include <stdexcept>

namespace cosim {
namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void attach_string(hid_t object, const std::string& key, const std::string& value) {
  H5Handle type = h5_type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  H5Handle space = h5_space(H5Screate(H5S_SCALAR));
  if (H5Aexists(object, key.c_str()) > 0) H5Adelete(object, key.c_str());
  H5Handle attr = h5_attribute(H5Acreate2(object, key.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT));
  check(H5Awrite(attr, type, value.empty() ? "" : value.c_str()), "writing attribute " + key);
}

}  // namespace

struct Recorder::Series {
  std::string path;
  std::size_t width;
  H5Handle dataset;
  hsize_t written = 0;
  std::vector<double> pending;
};

// Destroyed in reverse order: the datasets, then the file.
struct Recorder::Impl {
  H5Handle file;
  std::vector<Series> series;
};

Recorder::Recorder(const std::string& file, int flush_every)
    : file_(file), impl_(std::make_unique<Impl>()), flush_every_(flush_every) {
  if (flush_every < 1) throw std::invalid_argument("Recorder: flush_every must be >= 1");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by our checks
  impl_->file = h5_file(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!impl_->file.valid()) throw std::runtime_error("cannot create HDF5 file '" + file + "'");
  // Until its first flush a new file on disk is a bare superblock that claims
  // more than was written ("truncated file"): a participant killed during the
  // handshake would leave an unreadable file.
  check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flushing " + file_);
}

Recorder::Recorder(const std::string& file, int flush_every, const RowCounts& rows)
    : file_(file),
      impl_(std::make_unique<Impl>()),
      flush_every_(flush_every),
      flushed_rows_(true),
      continuing_(true),
      continue_rows_(rows) {
  if (flush_every < 1) throw std::invalid_argument("Recorder: flush_every must be >= 1");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  impl_->file = h5_file(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (!impl_->file.valid()) throw std::runtime_error("cannot open the records '" + file + "' to continue them");
}

Recorder::~Recorder() {
  try {
    flush();
  } catch (...) {}
}

void Recorder::ensure_parent_groups(const std::string& path) {
  for (std::size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1)) {
    std::string group = path.substr(0, pos);
    if (H5Lexists(impl_->file, group.c_str(), H5P_DEFAULT) <= 0) {
      H5Handle g = h5_group(H5Gcreate2(impl_->file, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
      if (!g.valid()) throw std::runtime_error("HDF5: cannot create group " + group + " in " + file_);
    }
  }
}

Recorder::SeriesId Recorder::series(const std::string& path, const std::string& unit, std::size_t width,
                                    const std::string& description) {
  ensure_parent_groups(path);
  if (continuing_ && H5Lexists(impl_->file, path.c_str(), H5P_DEFAULT) > 0) {
    auto kept = continue_rows_.find(path);
    if (kept == continue_rows_.end())
      throw std::runtime_error("continuing " + file_ + ": the checkpoint has no row count for " + path);
    H5Handle dataset = h5_dataset(H5Dopen2(impl_->file, path.c_str(), H5P_DEFAULT));
    if (!dataset.valid()) throw std::runtime_error("HDF5: cannot open dataset " + path + " in " + file_);
    hsize_t extent[2] = {kept->second, width};
    check(H5Dset_extent(dataset, extent), "cutting " + path + " to its rows at the checkpoint");
    impl_->series.push_back(Series{path, width, std::move(dataset), kept->second, {}});
    return impl_->series.size() - 1;
  }
  int rank = width == 0 ? 1 : 2;
  hsize_t dims[2] = {0, width}, maxdims[2] = {H5S_UNLIMITED, width};
  hsize_t chunk[2] = {width == 0 ? 1024u : std::max<hsize_t>(1, 8192 / std::max<std::size_t>(width, 1)), width};
  H5Handle space = h5_space(H5Screate_simple(rank, dims, maxdims));
  H5Handle props = h5_plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(props, rank, chunk);
  H5Handle dataset =
      h5_dataset(H5Dcreate2(impl_->file, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT));
  if (!dataset.valid()) throw std::runtime_error("HDF5: cannot create dataset " + path + " in " + file_);
  attach_string(dataset, "unit", unit);
  if (!description.empty()) attach_string(dataset, "description", description);
  impl_->series.push_back(Series{path, width, std::move(dataset), 0, {}});
  return impl_->series.size() - 1;
}

void Recorder::append(SeriesId id, double value) { append(id, &value, 1); }

void Recorder::append(SeriesId id, const std::vector<double>& row) { append(id, row.data(), row.size()); }

void Recorder::append(SeriesId id, const double* row, std::size_t width) {
  Series& s = impl_->series.at(id);
  if (width != std::max<std::size_t>(s.width, 1))
    throw std::invalid_argument("Recorder: row of " + std::to_string(width) + " values for " + s.path + " of width " +
                                std::to_string(s.width));
  s.pending.insert(s.pending.end(), row, row + width);
}

void Recorder::end_step() {
  // The first row is written at once, with the structure of the file (its
  // datasets and fixed data): a kill at any later step leaves a readable file.
  if (++steps_since_flush_ >= flush_every_ || !flushed_rows_) flush();
}

void Recorder::write_pending(Series& s) {
  std::size_t width = std::max<std::size_t>(s.width, 1);
  hsize_t rows = s.pending.size() / width;
  if (rows == 0) return;
  int rank = s.width == 0 ? 1 : 2;
  hsize_t extent[2] = {s.written + rows, s.width};
  check(H5Dset_extent(s.dataset, extent), "extending " + s.path);
  H5Handle file_space = h5_space(H5Dget_space(s.dataset));
  hsize_t start[2] = {s.written, 0}, count[2] = {rows, s.width};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  H5Handle mem_space = h5_space(H5Screate_simple(rank, count, nullptr));
  herr_t status = H5Dwrite(s.dataset, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, s.pending.data());
  check(status, "writing " + s.path);
  s.written += rows;
  s.pending.clear();
}

void Recorder::flush() {
  for (auto& s : impl_->series) write_pending(s);
  flushed_rows_ = flushed_rows_ || steps_since_flush_ > 0;
  check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flushing " + file_);
  steps_since_flush_ = 0;
}

Recorder::RowCounts Recorder::rows() {
  flush();
  RowCounts counts;
  for (const auto& s : impl_->series) counts[s.path] = s.written;
  return counts;
}

bool Recorder::exists(const std::string& path) { return H5Lexists(impl_->file, path.c_str(), H5P_DEFAULT) > 0; }

void Recorder::remove(const std::string& path) {
  if (exists(path)) check(H5Ldelete(impl_->file, path.c_str(), H5P_DEFAULT), "removing " + path);
}

void Recorder::write_matrix(const std::string& path, const std::string& unit, const std::vector<double>& values,
                            std::size_t rows, std::size_t cols, const std::string& description) {
  if (values.size() != rows * std::max<std::size_t>(cols, 1))
    throw std::invalid_argument("Recorder::write_matrix: size mismatch for " + path);
  ensure_parent_groups(path);
  if (continuing_) remove(path);
  hsize_t dims[2] = {rows, cols};
  H5Handle space = h5_space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr));
  H5Handle dataset =
      h5_dataset(H5Dcreate2(impl_->file, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!dataset.valid()) throw std::runtime_error("HDF5: cannot create dataset " + path + " in " + file_);
  check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "writing " + path);
  attach_string(dataset, "unit", unit);
  if (!description.empty()) attach_string(dataset, "description", description);
}

void Recorder::create_group(const std::string& path) { ensure_parent_groups(path + "/"); }

void Recorder::write_attribute(const std::string& path, const std::string& key, const std::string& value) {
  H5Handle object = h5_object(H5Oopen(impl_->file, path.c_str(), H5P_DEFAULT));
  if (!object.valid()) throw std::runtime_error("HDF5: no object " + path + " in " + file_);
  attach_string(object, key, value);
}

void Recorder::write_attribute(const std::string& path, const std::string& key, double value) {
  H5Handle object = h5_object(H5Oopen(impl_->file, path.c_str(), H5P_DEFAULT));
  if (!object.valid()) throw std::runtime_error("HDF5: no object " + path + " in " + file_);
  H5Handle space = h5_space(H5Screate(H5S_SCALAR));
  if (H5Aexists(object, key.c_str()) > 0) H5Adelete(object, key.c_str());
  H5Handle attr = h5_attribute(H5Acreate2(object, key.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT));
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "writing attribute " + key);
}

std::vector<double> read_dataset(const std::string& file, const std::string& path, std::vector<std::size_t>& dims) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle f = h5_file(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) throw std::runtime_error("cannot open HDF5 file '" + file + "'");
  H5Handle d = h5_dataset(H5Dopen2(f, path.c_str(), H5P_DEFAULT));
  if (!d.valid()) throw std::runtime_error(file + ": no dataset '" + path + "'");
  H5Handle space = h5_space(H5Dget_space(d));
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> h(std::max(rank, 0));
  H5Sget_simple_extent_dims(space, h.data(), nullptr);
  dims.assign(h.begin(), h.end());
  std::size_t n = 1;
  for (auto v : h) n *= v;
  std::vector<double> data(n);
  herr_t status = n ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) : 0;
  if (status < 0) throw std::runtime_error(file + ": cannot read '" + path + "' as float64");
  return data;
}

}  // namespace cosim

// HDF5 recording of a run: extendible time-series datasets, buffered and
// flushed every N steps, so a run that stops early leaves a readable file.
// The new file is flushed at once, and again at the first recorded step (the
// file's datasets and fixed data with the first row), so that a participant
// killed at any point leaves a file readable up to its last flushed block.
//
// Each series is a dataset of shape (steps,) or (steps, width) with attributes
// "unit" and "description". Rows are kept in memory and written in blocks at
// every flush; the file is flushed to disk after each block.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cosim {

class Recorder {
 public:
  using SeriesId = std::size_t;

  // Rows of each series by path (rows()).
  using RowCounts = std::map<std::string, unsigned long long>;

  // Creates (truncates) `file`. Rows are written every `flush_every` end_step()s.
  Recorder(const std::string& file, int flush_every);
  // Restart (docs/restart.md): opens the existing `file` to continue it from a
  // checkpoint that had `rows`. A series declared again is cut to its rows
  // there (a series the checkpoint does not name is an error), fixed data
  // written again replaces the old, and the rows after the checkpoint are gone.
  Recorder(const std::string& file, int flush_every, const RowCounts& rows);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Declares a series; `path` like "/payload/y". width 0 means one value a row.
  SeriesId series(const std::string& path, const std::string& unit, std::size_t width = 0,
                  const std::string& description = "");
  void append(SeriesId id, double value);
  void append(SeriesId id, const std::vector<double>& row);
  void append(SeriesId id, const double* row, std::size_t width);

  // Counts a recorded step; writes the buffered rows every flush_every steps.
  void end_step();
  void flush();
  // Flushes, then the rows of every series (a checkpoint's record of the file).
  RowCounts rows();
  // Removes a dataset or group, when it exists (records after a checkpoint).
  void remove(const std::string& path);
  bool exists(const std::string& path);

  // Fixed data and metadata.
  void write_matrix(const std::string& path, const std::string& unit, const std::vector<double>& values,
                    std::size_t rows, std::size_t cols, const std::string& description = "");
  // Creates the group `path` ("/air") and its parents when missing, for attributes.
  void create_group(const std::string& path);
  void write_attribute(const std::string& path, const std::string& key, const std::string& value);
  void write_attribute(const std::string& path, const std::string& key, double value);

  const std::string& file() const { return file_; }

 private:
  struct Series;
  struct Impl;  // the HDF5 handles (recorder.cpp): hdf5.h stays out of this header
  void ensure_parent_groups(const std::string& path);
  void write_pending(Series& s);

  std::string file_;
  std::unique_ptr<Impl> impl_;
  int flush_every_;
  int steps_since_flush_ = 0;
  bool flushed_rows_ = false;  // the first recorded step is on disk
  bool continuing_ = false;
  RowCounts continue_rows_;
};

// Reads a whole float64 dataset; dims receives its shape. Throws std::runtime_error
// naming the file and dataset when it is missing or not numeric.
std::vector<double> read_dataset(const std::string& file, const std::string& path, std::vector<std::size_t>& dims);

}  // namespace cosim

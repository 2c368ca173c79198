// A solver's state as named binary entries, for restart checkpoints
// (docs/restart.md). One class saves and loads: a part lists its members once,
//
//   void archive_state(StateArchive& a) { a.field("t", t_); a.field("u", u_); ... }
//
// and the same code writes them (a.saving()) or reads them back. Names nest
// with scopes ("fluid/solver/u"). A loaded entry that is missing or of another
// type is an error naming the entry and the file: the state was written by a
// program that saved something else.
//
// File (little-endian): "COSIMSTA", uint32 format version, uint64 header
// length, the header (JSON text), then the entries, each
//   uint32 name length, name, uint8 type, uint64 count, count values
// (type 1 float64, 2 int64, 3 bytes of a string), and last the FNV-1a 64 hash
// of everything before it. The file is written to NAME.tmp, fsync'd, renamed
// over NAME and its directory fsync'd: a crash leaves the old file or the new
// one, never a torn one (and a torn one fails the hash).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cosim {

class StateArchive {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;

  // An empty archive that fields() fill.
  static StateArchive for_saving();
  // Reads `file` whole; throws std::runtime_error when it is not a state file,
  // is of another format version or fails its hash.
  static StateArchive load(const std::string& file);
  // Only the header of `file` (cheap: the entries are not read).
  static nlohmann::json read_header(const std::string& file);

  bool saving() const { return saving_; }
  nlohmann::json& header() { return header_; }
  const nlohmann::json& header() const { return header_; }
  const std::string& file() const { return file_; }

  void field(const std::string& name, double& v);
  void field(const std::string& name, long& v);
  void field(const std::string& name, int& v);
  void field(const std::string& name, bool& v);
  void field(const std::string& name, std::size_t& v);
  void field(const std::string& name, std::vector<double>& v);
  void field(const std::string& name, std::vector<int>& v);
  void field(const std::string& name, std::vector<long>& v);
  void field(const std::string& name, std::string& v);
  bool has(const std::string& name) const { return entries_.count(scoped(name)) > 0; }

  // Names inside a scope get its prefix: { auto s = a.scope("grid"); a.field("x", x); } -> "grid/x".
  class Scope {
   public:
    Scope(StateArchive& a, const std::string& name);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StateArchive& a_;
    std::size_t length_;
  };
  Scope scope(const std::string& name) { return Scope(*this, name); }

  // Writes the archive atomically (above) with its header.
  void write(const std::string& file) const;

 private:
  enum class Type : std::uint8_t { Real = 1, Integer = 2, Text = 3 };
  struct Entry {
    Type type;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
    std::string text;
  };
  StateArchive() = default;
  std::string scoped(const std::string& name) const { return prefix_ + name; }
  const Entry& find(const std::string& name, Type type) const;
  void integers(const std::string& name, std::vector<std::int64_t>& v);
  template <class T>
  void integer_vector(const std::string& name, std::vector<T>& v);

  bool saving_ = true;
  std::string file_, prefix_;
  nlohmann::json header_ = nlohmann::json::object();
  std::map<std::string, Entry> entries_;
};

// FNV-1a, 64 bit, of a byte range (continuing from `hash`).
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash = 14695981039346656037ull);
// Writes `bytes` to `file` atomically: NAME.tmp, fsync, rename, fsync of the directory.
void write_file_atomically(const std::string& file, const std::string& bytes);

}  // namespace cosim

#include "cosim/common/state_archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace cosim {
namespace {

constexpr char kMagic[8] = {'C', 'O', 'S', 'I', 'M', 'S', 'T', 'A'};

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

class Cursor {
 public:
  Cursor(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}
  template <class T>
  T take() {
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string take_bytes(std::uint64_t n) {
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::size_t at() const { return at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error(file_ + ": truncated state file");
  }
  const std::string& bytes_;
  const std::string& file_;
  std::size_t at_ = 0;
};

std::string read_all(const std::string& file, std::size_t limit = std::string::npos) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read state file " + file);
  if (limit == std::string::npos)
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::string s(limit, '\0');
  in.read(s.data(), static_cast<std::streamsize>(limit));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

// Magic, format version and header; leaves the cursor at the first entry.
nlohmann::json parse_header(Cursor& c, const std::string& bytes, const std::string& file) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(file + " is not a state file");
  c.take_bytes(sizeof kMagic);
  const auto format = c.take<std::uint32_t>();
  if (format != StateArchive::kFormatVersion)
    throw std::runtime_error(file + " is of state-file format " + std::to_string(format) +
                             ", this build reads format " + std::to_string(StateArchive::kFormatVersion));
  const auto length = c.take<std::uint64_t>();
  nlohmann::json header = nlohmann::json::parse(c.take_bytes(length), nullptr, false);
  if (!header.is_object()) throw std::runtime_error(file + ": the state file's header is not a JSON object");
  return header;
}

void sync_directory(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

void write_file_atomically(const std::string& file, const std::string& bytes) {
  const std::string temp = file + ".tmp";
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + temp + ": " + std::strerror(errno));
  for (std::size_t done = 0; done < bytes.size();) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + temp + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error("cannot sync " + temp + ": " + std::strerror(errno));
  std::filesystem::rename(temp, file);
  sync_directory(std::filesystem::path(file).parent_path().string());
}

StateArchive StateArchive::for_saving() { return StateArchive(); }

StateArchive StateArchive::load(const std::string& file) {
  StateArchive a;
  a.saving_ = false;
  a.file_ = file;
  const std::string bytes = read_all(file);
  if (bytes.size() < 8 + sizeof(std::uint64_t)) throw std::runtime_error(file + " is not a state file");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (fnv1a64(bytes.data(), bytes.size() - sizeof stored) != stored)
    throw std::runtime_error(file + " is damaged: its hash does not match its contents");
  Cursor c(bytes, file);
  a.header_ = parse_header(c, bytes, file);
  while (c.at() < bytes.size() - sizeof stored) {
    const std::string name = c.take_bytes(c.take<std::uint32_t>());
    Entry e;
    e.type = static_cast<Type>(c.take<std::uint8_t>());
    const auto count = c.take<std::uint64_t>();
    if (e.type == Type::Real) {
      e.reals.resize(count);
      std::string raw = c.take_bytes(count * sizeof(double));
      std::memcpy(e.reals.data(), raw.data(), raw.size());
    } else if (e.type == Type::Integer) {
      e.integers.resize(count);
      std::string raw = c.take_bytes(count * sizeof(std::int64_t));
      std::memcpy(e.integers.data(), raw.data(), raw.size());
    } else if (e.type == Type::Text) {
      e.text = c.take_bytes(count);
    } else {
      throw std::runtime_error(std::string(file).append(": entry '").append(name).append("' of unknown type"));
    }
    a.entries_.emplace(name, std::move(e));
  }
  return a;
}

nlohmann::json StateArchive::read_header(const std::string& file) {
  const std::string bytes = read_all(file, 1 << 16);
  Cursor c(bytes, file);
  return parse_header(c, bytes, file);
}

void StateArchive::write(const std::string& file) const {
  std::string out(kMagic, sizeof kMagic);
  put(out, kFormatVersion);
  const std::string header = header_.dump();
  put(out, static_cast<std::uint64_t>(header.size()));
  out += header;
  for (const auto& [name, e] : entries_) {
    put(out, static_cast<std::uint32_t>(name.size()));
    out += name;
    put(out, static_cast<std::uint8_t>(e.type));
    if (e.type == Type::Real) {
      put(out, static_cast<std::uint64_t>(e.reals.size()));
      out.append(reinterpret_cast<const char*>(e.reals.data()), e.reals.size() * sizeof(double));
    } else if (e.type == Type::Integer) {
      put(out, static_cast<std::uint64_t>(e.integers.size()));
      out.append(reinterpret_cast<const char*>(e.integers.data()), e.integers.size() * sizeof(std::int64_t));
    } else {
      put(out, static_cast<std::uint64_t>(e.text.size()));
      out += e.text;
    }
  }
  put(out, fnv1a64(out.data(), out.size()));
  write_file_atomically(file, out);
}

const StateArchive::Entry& StateArchive::find(const std::string& name, Type type) const {
  auto it = entries_.find(scoped(name));
  if (it == entries_.end())
    throw std::runtime_error(file_ + " has no entry '" + scoped(name) +
                             "': it was written by a program that saves other state");
  if (it->second.type != type) throw std::runtime_error(file_ + ": entry '" + scoped(name) + "' is of another type");
  return it->second;
}

void StateArchive::field(const std::string& name, std::vector<double>& v) {
  if (saving_) {
    entries_[scoped(name)] = Entry{Type::Real, v, {}, {}};
    return;
  }
  v = find(name, Type::Real).reals;
}

void StateArchive::field(const std::string& name, double& v) {
  std::vector<double> one{v};
  field(name, one);
  if (one.size() != 1) throw std::runtime_error(file_ + ": entry '" + scoped(name) + "' is not one number");
  v = one[0];
}

void StateArchive::integers(const std::string& name, std::vector<std::int64_t>& v) {
  if (saving_) {
    entries_[scoped(name)] = Entry{Type::Integer, {}, v, {}};
    return;
  }
  v = find(name, Type::Integer).integers;
}

template <class T>
void StateArchive::integer_vector(const std::string& name, std::vector<T>& v) {
  std::vector<std::int64_t> wide(v.begin(), v.end());
  integers(name, wide);
  if (!saving_) v.assign(wide.begin(), wide.end());
}

void StateArchive::field(const std::string& name, std::vector<int>& v) { integer_vector(name, v); }
void StateArchive::field(const std::string& name, std::vector<long>& v) { integer_vector(name, v); }

void StateArchive::field(const std::string& name, long& v) {
  std::vector<long> one{v};
  field(name, one);
  if (one.size() != 1) throw std::runtime_error(file_ + ": entry '" + scoped(name) + "' is not one integer");
  v = one[0];
}

void StateArchive::field(const std::string& name, int& v) {
  long wide = v;
  field(name, wide);
  v = static_cast<int>(wide);
}

void StateArchive::field(const std::string& name, bool& v) {
  long wide = v ? 1 : 0;
  field(name, wide);
  v = wide != 0;
}

void StateArchive::field(const std::string& name, std::size_t& v) {
  long wide = static_cast<long>(v);
  field(name, wide);
  v = static_cast<std::size_t>(wide);
}

void StateArchive::field(const std::string& name, std::string& v) {
  if (saving_) {
    entries_[scoped(name)] = Entry{Type::Text, {}, {}, v};
    return;
  }
  v = find(name, Type::Text).text;
}

StateArchive::Scope::Scope(StateArchive& a, const std::string& name) : a_(a), length_(a.prefix_.size()) {
  a_.prefix_ += name + "/";
}

StateArchive::Scope::~Scope() { a_.prefix_.resize(length_); }

}  // namespace cosim

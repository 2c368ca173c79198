#include "run_directory.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace cosim::launcher {

std::string default_run_dir(const std::string& case_file) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return (fs::path("runs") / (fs::path(case_file).stem().string() + "-" + stamp)).string();
}

void create_run_dir(const std::string& dir, bool overwrite) {
  fs::path p(dir);
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(p, ec));
  if (exists && !fs::is_directory(p, ec))
    throw std::runtime_error("run directory '" + dir + "' exists and is not a directory");
  if (exists) {
    const bool holds_run = fs::symlink_status(p / "case.json", ec).type() != fs::file_type::not_found;
    if (!holds_run && !fs::is_empty(p, ec))
      throw std::runtime_error("'" + dir +
                               "' is not empty and holds no run (no case.json): choose an empty or new --out");
    if (holds_run && !overwrite)
      throw std::runtime_error("run directory '" + dir +
                               "' already holds a run; choose another --out or add --overwrite");
  }
  fs::create_directories(p, ec);
  if (ec) throw std::runtime_error("cannot create run directory '" + dir + "': " + ec.message());
  // The files a run writes are removed, never written through: a symbolic link
  // among them (to a file elsewhere) goes, its target stays untouched.
  for (const char* stale : {"case.json", "fluid.h5", "structure.h5", "fluid.log", "structure.log", "processes.json"}) {
    fs::remove(p / stale, ec);
    if (ec) throw std::runtime_error("cannot remove " + (p / stale).string() + ": " + ec.message());
  }
  // The old run's restart checkpoints would continue the old run, not this one
  // (remove_all removes links inside, it does not follow them).
  fs::remove_all(p / "checkpoints", ec);
  if (ec) throw std::runtime_error("cannot remove " + (p / "checkpoints").string() + ": " + ec.message());
}

std::string make_scratch_dir() {
  std::string pattern = (fs::temp_directory_path() / "cosim-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory for the sockets");
  return pattern;
}

void remove_scratch_dir(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
}

std::string make_run_token() {
  std::ifstream random("/dev/urandom", std::ios::binary);
  unsigned char bytes[16];
  if (!random.read(reinterpret_cast<char*>(bytes), sizeof bytes)) throw std::runtime_error("cannot read /dev/urandom");
  static const char* hex = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) token += {hex[b >> 4], hex[b & 15]};
  return token;
}

int free_tcp_port(const std::string& host) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = 0;
  if (fd < 0 || inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1 ||
      ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot find a free TCP port on " + host);
  }
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

void write_text_file(const std::string& path, const std::string& text) {
  // A new file only (O_EXCL), never through a symbolic link (O_NOFOLLOW).
  ::unlink(path.c_str());
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    data += n, left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

}  // namespace cosim::launcher

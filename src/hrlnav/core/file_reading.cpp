#include "hrlnav/core/file_reading.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "hrlnav/core/error.hpp"

namespace hrlnav {

namespace {

/// Owns a file descriptor for the length of one read.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(Descriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  Descriptor& operator=(Descriptor&&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string open_problem(int error) {
  switch (error) {
    case ENOENT: return "does not exist";
    case ELOOP: return "is a symbolic-link loop";
    case EACCES: return "cannot be read (permission denied)";
    default: return std::string("cannot open: ") + std::strerror(error);
  }
}

std::string kind_problem(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (pipe), not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

/// Opens without blocking (O_NONBLOCK: a FIFO with no writer must not hang us) and checks
/// the opened file itself, so that nothing can swap it between the check and the read.
Descriptor open_regular(const std::filesystem::path& path, std::size_t max_bytes, struct stat& st) {
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(path.string(), "file", open_problem(errno));
  if (::fstat(fd.get(), &st) != 0)
    throw InputError(path.string(), "file", std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(path.string(), "file", kind_problem(st.st_mode));
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw InputError(path.string(), "file",
                     "is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(max_bytes));
  }
  return fd;
}

}  // namespace

std::uintmax_t check_regular_file(const std::filesystem::path& path, std::size_t max_bytes) {
  struct stat st {};
  (void)open_regular(path, max_bytes, st);
  return static_cast<std::uintmax_t>(st.st_size);
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  struct stat st {};
  const Descriptor fd = open_regular(path, max_bytes, st);
  std::string bytes;
  bytes.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // A file that grows while we read is read up to the size it had (and the limit).
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path.string(), "file", std::string("read failed: ") + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace hrlnav

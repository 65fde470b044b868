#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "walkmate/core/error.hpp"

namespace walkmate::core {

namespace {

[[noreturn]] void io_fail(const std::string& file, const char* what, int err) {
  throw InputError(file, "", "", std::string(what) + ": " + std::strerror(err));
}

// Closes fd and removes the temporary file before reporting, so a failure leaves nothing behind.
[[noreturn]] void abandon(int fd, const std::string& tmp, const char* what) {
  const int e = errno;
  ::close(fd);
  std::remove(tmp.c_str());
  io_fail(tmp, what, e);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& data) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_fail(tmp, "cannot create", errno);
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon(fd, tmp, "cannot write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon(fd, tmp, "fsync failed");
  if (::close(fd) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    io_fail(tmp, "close failed", e);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    io_fail(path, "cannot rename the temporary file over", e);
  }
  // Make the rename itself durable (best effort: some file systems refuse a folder fsync).
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace walkmate::core

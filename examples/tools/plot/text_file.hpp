/// @brief A text file written whole and checked to the end: every write, the flush to disk and the close,
/// each failure an exception naming the path and the cause.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace plot {

/// Writes `text` to `path` (created or truncated), then fsync and close; throws std::runtime_error
/// "cannot write PATH: CAUSE" on the first that fails.
inline void write_text_file(const std::string& path, const std::string& text) {
  const auto fail = [&](int fd) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot write " + path + ": " + why);
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(fd);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      fail(fd);
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0) fail(fd);
  if (::close(fd) != 0) fail(-1);
}

}  // namespace plot

/// @brief A binary archive for checkpoints: a tagged, versioned, checksummed byte buffer, written to a
/// file atomically and read back with every size checked (docs/integrator.md).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dem2d {

/// A checkpoint that cannot be read: the message names the file and what is wrong.
struct checkpoint_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
/// FNV-1a, 64 bits: detects a damaged payload (not an adversary).
inline std::uint64_t fnv1a(const char* data, std::size_t n) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ std::uint8_t(data[k])) * 0x100000001b3ull;
  return h;
}
}  // namespace detail

/// File layout: magic (8 bytes), version (u32), payload size (u64), payload checksum (u64), payload.
/// The payload is what `operator()` appended: trivially copyable values as their bytes, vectors
/// and strings as a u64 count then their elements. Same machine, same build: no byte-order handling.
class ArchiveWriter {
 public:
  static constexpr bool saving = true;

  template <class X>
  ArchiveWriter& operator()(const X& x) {
    if constexpr (std::is_trivially_copyable_v<X>) {
      bytes_.append(reinterpret_cast<const char*>(&x), sizeof x);
    } else {
      fields(*this, const_cast<X&>(x));  // by argument-dependent lookup; writing only reads x
    }
    return *this;
  }
  template <class X>
  ArchiveWriter& operator()(const std::vector<X>& v) {
    (*this)(std::uint64_t(v.size()));
    if constexpr (std::is_trivially_copyable_v<X>) {
      bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(X));
    } else {
      for (const X& x : v) (*this)(x);
    }
    return *this;
  }
  ArchiveWriter& operator()(const std::string& s) {
    (*this)(std::uint64_t(s.size()));
    bytes_.append(s);
    return *this;
  }

  /// Writes the archive to `path` through `path.tmp`, flushed to disk, then renamed over `path`:
  /// a reader finds the previous file or this one, never a part.
  void write(const std::string& path, const std::array<char, 8>& magic, std::uint32_t version) const {
    std::string file(magic.data(), magic.size());
    const std::uint64_t size = bytes_.size(), sum = detail::fnv1a(bytes_.data(), bytes_.size());
    file.append(reinterpret_cast<const char*>(&version), sizeof version);
    file.append(reinterpret_cast<const char*>(&size), sizeof size);
    file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    file += bytes_;
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw checkpoint_error(tmp + ": cannot create: " + std::strerror(errno));
    std::size_t done = 0;
    while (done < file.size()) {
      const ssize_t n = ::write(fd, file.data() + done, file.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw checkpoint_error(tmp + ": cannot write: " + why);
      }
      done += std::size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) throw checkpoint_error(tmp + ": cannot flush: " + std::strerror(errno));
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw checkpoint_error(tmp + ": cannot rename to " + path + ": " + std::strerror(errno));
  }

 private:
  std::string bytes_;
};

/// Reads what ArchiveWriter wrote; every read is bounds-checked, so a truncated, foreign or
/// damaged file gives a checkpoint_error naming the file, never garbage.
class ArchiveReader {
 public:
  static constexpr bool saving = false;

  /// Reads `path`: a regular file (not a folder, FIFO or device), no more than its header's size.
  ArchiveReader(const std::string& path, const std::array<char, 8>& magic, std::uint32_t version) : path_(path) {
    constexpr std::size_t header = 8 + 4 + 8 + 8;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // a FIFO does not block the open
    if (fd < 0) fail(std::string("cannot open it: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd);
      fail(S_ISDIR(st.st_mode) ? "it is a folder, not a file"
                               : "it is not a regular file (a FIFO, a device or a socket)");
    }
    const std::uint64_t on_disk = std::uint64_t(st.st_size);
    bytes_.resize(std::size_t(std::min<std::uint64_t>(on_disk, header)));
    const bool read = take_from(fd, 0, bytes_.size());
    if (read && bytes_.size() == header) {
      std::uint64_t size = 0;
      std::memcpy(&size, bytes_.data() + 12, sizeof size);
      if (size == on_disk - header) {  // else refused below as truncated or padded, unread
        bytes_.resize(header + std::size_t(size));
        if (!take_from(fd, header, std::size_t(size))) bytes_.resize(header);
      }
    }
    const int cause = errno;
    ::close(fd);
    if (!read) fail(std::string("cannot read it: ") + std::strerror(cause));
    if (bytes_.size() < header || std::memcmp(bytes_.data(), magic.data(), magic.size()) != 0)
      fail("not a checkpoint of this program (no '" + std::string(magic.data(), magic.size()) + "' tag)");
    std::uint32_t v = 0;
    std::uint64_t size = 0, sum = 0;
    std::memcpy(&v, bytes_.data() + 8, sizeof v);
    std::memcpy(&size, bytes_.data() + 12, sizeof size);
    std::memcpy(&sum, bytes_.data() + 20, sizeof sum);
    if (v != version) fail("format version " + std::to_string(v) + ", this build reads " + std::to_string(version));
    if (on_disk - header != size || bytes_.size() - header != size)
      fail("truncated or padded: " + std::to_string(on_disk - header) + " bytes of payload, the header says " +
           std::to_string(size));
    if (detail::fnv1a(bytes_.data() + header, size) != sum) fail("damaged: the checksum does not match");
    at_ = header;
  }

  template <class X>
  ArchiveReader& operator()(X& x) {
    if constexpr (std::is_trivially_copyable_v<X>) {
      take(&x, sizeof x, "a value");
    } else {
      fields(*this, x);
    }
    return *this;
  }
  template <class X>
  ArchiveReader& operator()(std::vector<X>& v) {
    std::uint64_t n = 0;
    (*this)(n);
    // Each element takes at least sizeof(X) bytes if stored whole, and at least one otherwise.
    constexpr std::size_t least = std::is_trivially_copyable_v<X> ? sizeof(X) : 1;
    if (n > (bytes_.size() - at_) / least) fail("a count beyond the end of the file");
    v.resize(std::size_t(n));
    if constexpr (std::is_trivially_copyable_v<X>) {
      take(v.data(), v.size() * sizeof(X), "an array");
    } else {
      for (X& x : v) (*this)(x);
    }
    return *this;
  }
  ArchiveReader& operator()(std::string& s) {
    std::uint64_t n = 0;
    (*this)(n);
    if (n > bytes_.size() - at_) fail("a string beyond the end of the file");
    s.assign(bytes_.data() + at_, std::size_t(n));
    at_ += std::size_t(n);
    return *this;
  }

  /// Checks that a recorded size matches this build's (e.g. sizeof a contact state).
  void expect(std::uint64_t recorded, std::uint64_t here, const char* what) const {
    if (recorded != here)
      fail(std::string("written by another build: ") + what + " is " + std::to_string(recorded) + ", here " +
           std::to_string(here));
  }
  /// Call after the last read: bytes left over mean the layout differs.
  void finish() const {
    if (at_ != bytes_.size()) fail(std::to_string(bytes_.size() - at_) + " bytes left unread: another layout");
  }
  [[noreturn]] void fail(const std::string& what) const { throw checkpoint_error("checkpoint " + path_ + ": " + what); }

 private:
  /// Reads `n` bytes at `offset` of `fd` into bytes_ at the same offset.
  bool take_from(int fd, std::size_t offset, std::size_t n) {
    for (std::size_t done = 0; done < n;) {
      const ssize_t got = ::pread(fd, bytes_.data() + offset + done, n - done, off_t(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        if (got == 0) errno = EIO;  // shorter than its size a moment ago
        return false;
      }
      done += std::size_t(got);
    }
    return true;
  }

  void take(void* to, std::size_t n, const char* what) {
    if (n > bytes_.size() - at_) fail(std::string("truncated while reading ") + what);
    if (n > 0) std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }

  std::string path_;
  std::string bytes_;
  std::size_t at_ = 0;
};

}  // namespace dem2d

/// @brief A manifest: what this program wrote in a folder, its run id and every file with its size. Only a
/// file a manifest lists, at the size it lists, is ever replaced or removed (docs/robustness.md).
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "text_file.hpp"

namespace biaxial {

namespace detail {
/// The size of the regular file `path`, or nothing (absent, or not a regular file).
inline std::optional<std::uint64_t> file_size(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  return std::uint64_t(st.st_size);
}

/// The names in `folder` but "." and "..", or nothing if it cannot be read.
inline std::optional<std::vector<std::string>> entries(const std::string& folder) {
  DIR* d = ::opendir(folder.c_str());
  if (!d) return std::nullopt;
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d))
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) names.emplace_back(e->d_name);
  ::closedir(d);
  return names;
}
}  // namespace detail

struct Manifest {
  std::string kind;    ///< its first line: what wrote the folder ("biaxial result set")
  std::string run_id;  ///< the run that wrote it
  std::vector<std::pair<std::string, std::uint64_t>> files;  ///< name in the folder, size in bytes

  /// Lists `names` of `folder` at their sizes on disk (a name not there is left out).
  static Manifest of(const std::string& kind, const std::string& run_id, const std::string& folder,
                     const std::vector<std::string>& names) {
    Manifest m{kind, run_id, {}};
    for (const std::string& n : names)
      if (const auto size = detail::file_size(folder + "/" + n)) m.files.emplace_back(n, *size);
    return m;
  }

  /// Writes it as `folder/file` (checked to the disk, plot::write_text_file).
  void write(const std::string& folder, const std::string& file) const {
    std::string text = kind + "\nrun_id " + run_id + "\n";
    for (const auto& [name, size] : files) text += "file " + std::to_string(size) + " " + name + "\n";
    plot::write_text_file(folder + "/" + file, text);
  }

  /// The manifest `folder/file` of `kind`, or nothing: absent, not a regular file, or not one.
  static std::optional<Manifest> read(const std::string& folder, const std::string& file, const std::string& kind) {
    const std::string path = folder + "/" + file;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) return std::nullopt;
    struct stat st {};
    std::string text;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < (1 << 20)) {
      text.resize(std::size_t(st.st_size));
      if (::read(fd, text.data(), text.size()) != ssize_t(text.size())) text.clear();
    }
    ::close(fd);
    Manifest m{kind, "", {}};
    std::size_t at = 0;
    const auto line = [&](std::string& to) {
      const std::size_t end = text.find('\n', at);
      if (end == std::string::npos) return false;
      to = text.substr(at, end - at);
      at = end + 1;
      return true;
    };
    std::string l;
    if (!line(l) || l != kind || !line(l) || l.rfind("run_id ", 0) != 0) return std::nullopt;
    m.run_id = l.substr(7);
    while (line(l)) {
      const std::size_t space = l.find(' ', 5);
      if (l.rfind("file ", 0) != 0 || space == std::string::npos) return std::nullopt;
      const std::string digits = l.substr(5, space - 5);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 19)
        return std::nullopt;
      m.files.emplace_back(l.substr(space + 1), std::stoull(digits));
    }
    return at == text.size() ? std::optional<Manifest>(m) : std::nullopt;
  }

  /// Whether `folder/name` is listed, and a regular file of the size listed.
  bool proves(const std::string& folder, const std::string& name) const {
    for (const auto& [n, size] : files)
      if (n == name) return detail::file_size(folder + "/" + name) == size;
    return false;
  }

  /// Why `folder` holds more than it lists: the first entry but `file` (the manifest) that it does not
  /// prove, or "" when it proves them all.
  std::string first_unproven(const std::string& folder, const std::string& file) const {
    const auto names = detail::entries(folder);
    if (!names) return "its entries cannot be read (" + std::string(std::strerror(errno)) + ")";
    for (const std::string& n : *names)
      if (n != file && !proves(folder, n))
        return "it holds '" + n + "', which its " + file + " does not list at its size";
    return "";
  }

  /// Removes the files of `folder` it proves, then `file` and the folder if nothing else is left.
  /// Returns whether the folder is gone.
  bool remove_proven(const std::string& folder, const std::string& file) const {
    for (const auto& [name, size] : files)
      if (proves(folder, name)) ::unlink((folder + "/" + name).c_str());
    ::unlink((folder + "/" + file).c_str());
    return ::rmdir(folder.c_str()) == 0;
  }
};

}  // namespace biaxial

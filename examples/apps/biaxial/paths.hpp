/// @brief The path options (--out, --export-lammps, --resume) resolved as the kernel resolves them, before
/// any work: a failure names the option (docs/robustness.md, the result-set protocol).
#pragma once

#include <limits.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "options.hpp"

namespace biaxial {

namespace detail {
/// The text of `path` before its last name ("." for none), and the last name.
inline std::pair<std::string, std::string> split_last(const std::string& path) {
  const std::size_t at = path.rfind('/');
  if (at == std::string::npos) return {".", path};
  return {at == 0 ? "/" : path.substr(0, at), path.substr(at + 1)};
}

/// Makes the folder `path` and the missing ones above it, each by the kernel (a link or ".." in it is
/// followed as the kernel follows it). Returns "" or why it cannot.
inline std::string make_folders(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return S_ISDIR(st.st_mode) ? "" : path + " is not a folder";
  if (errno != ENOENT) return path + ": " + std::strerror(errno);
  const std::string above = split_last(path).first;
  if (above != path) {
    const std::string why = make_folders(above);
    if (!why.empty()) return why;
  }
  if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) return "cannot make " + path + ": " + std::strerror(errno);
  return "";
}

/// The kernel's absolute path of the existing `path`.
inline std::string real_path(const std::string& option, const std::string& path) {
  char* r = ::realpath(path.c_str(), nullptr);
  if (!r) throw usage_error("option " + option + ": " + path + ": " + std::strerror(errno));
  std::string s = r;
  std::free(r);
  return s;
}
}  // namespace detail

/// Whether `path` is `folder` or inside it (both resolved).
inline bool is_within(const std::string& path, const std::string& folder) {
  return path == folder || path.rfind(folder == "/" ? folder : folder + "/", 0) == 0;
}

/// `path`, given to `option`, as the kernel resolves it: an existing path by realpath (a link is followed,
/// "sym/.." is the parent of the link's target); else realpath of its parent (made first when
/// `make_parent`) and its last name. Throws usage_error naming the option: a link to nothing, a parent
/// that is a file or cannot be made, a name too long for the file system.
inline std::string resolve_path(const std::string& option, std::string path, bool make_parent) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return detail::real_path(option, path);
  const int cause = errno;
  if (::lstat(path.c_str(), &st) == 0)
    throw usage_error("option " + option + ": " + path + " is a link to nothing that exists");
  if (cause != ENOENT) throw usage_error("option " + option + ": " + path + ": " + std::strerror(cause));
  const auto [parent, name] = detail::split_last(path);
  if (make_parent) {
    const std::string why = detail::make_folders(parent);
    if (!why.empty()) throw usage_error("option " + option + ": " + why);
  }
  const std::string real = detail::real_path(option, parent);
  if (::stat(real.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw usage_error("option " + option + ": " + parent + " is not a folder");
  // The run's own folder beside OUT adds ".partial-" and a run id of about 30 characters.
  if (name.size() + 48 > NAME_MAX)
    throw usage_error("option " + option + ": the name '" + name.substr(0, 40) + "...' (" +
                      std::to_string(name.size()) + " characters) is too long: a folder's name has at most " +
                      std::to_string(NAME_MAX - 48) + " here");
  return (real == "/" ? real : real + "/") + name;
}

}  // namespace biaxial

/// @brief The run's result set: complete or absent. Written in the run's own folder beside --out, locked by
/// the kernel for the run, listed in a manifest, then moved into place whole; only what a manifest proves
/// is ever replaced or removed (docs/robustness.md, the result-set protocol).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include "manifest.hpp"
#include "options.hpp"
#include "paths.hpp"
#include "text_file.hpp"

namespace biaxial {

/// Another run holds the folder: main() exits with status 4.
struct busy_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr const char* checkpoint_name = "checkpoint.bin";
inline constexpr const char* manifest_name = "manifest.txt";
inline constexpr const char* result_set_kind = "biaxial result set";

/// The shell form of `text`, quoted when it holds anything but [A-Za-z0-9_./=:+-].
inline std::string shell_quoted(const std::string& text) {
  if (!text.empty() &&
      text.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=:+-") ==
          std::string::npos)
    return text;
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Why `dir` cannot take a result set by a rename, or "": a mount point (the rename is refused:
/// "Device or resource busy") or the root.
inline std::string not_renameable(const std::string& dir) {
  struct stat at {
  }, parent{};
  if (::stat(dir.c_str(), &at) != 0) return "";
  const std::string up = detail::split_last(dir).first;
  if (dir == "/" || ::stat(up.c_str(), &parent) != 0) return "it is the root of the file system";
  if (at.st_dev != parent.st_dev || at.st_ino == parent.st_ino) return "it is a mount point";
  return "";
}

/// A run id: the start time (UTC) and the process id, e.g. 20261215T081500Z-4242.
inline std::string new_run_id() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char b[64];
  std::strftime(b, sizeof b, "%Y%m%dT%H%M%SZ", &utc);
  return std::string(b) + "-" + std::to_string(getpid());
}

/// Why the existing `out` may not be replaced by a result set, or "". Replaced: absent, an empty folder,
/// or a folder whose manifest.txt (of a result set) lists every other file in it at its size.
inline std::string not_a_result_set(const std::string& out) {
  struct stat st {};
  if (::lstat(out.c_str(), &st) != 0) return errno == ENOENT ? "" : std::strerror(errno);
  if (!S_ISDIR(st.st_mode)) return "it is not a folder";
  auto names = detail::entries(out);
  if (!names) return "its entries cannot be read (" + std::string(std::strerror(errno)) + ")";
  if (names->empty()) return "";
  const auto manifest = Manifest::read(out, manifest_name, result_set_kind);
  std::sort(names->begin(), names->end());
  if (!manifest) return "it holds '" + names->front() + "' and no " + manifest_name + " of a result set";
  return manifest->first_unproven(out, manifest_name);
}

namespace detail {
/// Flushes the folder's entries (the renames and files made in it) to disk.
inline void sync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot flush the folder " + folder + ": " + why);
  }
  ::close(fd);
}

/// Adds the run id to a written file: an SVG comment after the XML declaration, a first CSV line `# run_id ID`.
inline void stamp(const std::string& file, const std::string& run_id) {
  std::string text;
  {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error("cannot read " + file + ": " + std::strerror(errno));
    char b[65536];
    ssize_t n;
    while ((n = ::read(fd, b, sizeof b)) > 0 || (n < 0 && errno == EINTR))
      if (n > 0) text.append(b, std::size_t(n));
    const int cause = errno;
    ::close(fd);
    if (n < 0) throw std::runtime_error("cannot read " + file + ": " + std::strerror(cause));
  }
  const bool svg = file.size() > 4 && file.compare(file.size() - 4, 4, ".svg") == 0;
  if (svg)
    text.insert(text.find('\n') + 1, "<!-- run_id " + run_id + " -->\n");
  else
    text.insert(0, "# run_id " + run_id + "\n");
  plot::write_text_file(file, text);
}
}  // namespace detail

/// One run's folder, OUT.partial-RUNID beside OUT. A new run checks that OUT can take a set, makes its
/// folder and holds an flock on it (on the open folder, for the run's life: no lock file; a crash
/// unlocks), and refuses to start while another run's folder beside OUT is locked. A resumed run locks
/// the interrupted run's folder and takes its id and OUT. commit() moves the folder into place.
class ResultSet {
 public:
  /// A new run into `out` (resolved, resolve_path); or, with `run_id`, the continuation of that run in
  /// its folder `partial` (resolved).
  explicit ResultSet(std::string out, std::string run_id = "", std::string partial = "")
      : out_(std::move(out)), run_id_(std::move(run_id)), dir_(std::move(partial)) {
    refuse_unless_replaceable();  // before the folder is made: a refused OUT leaves nothing
    if (run_id_.empty()) {
      run_id_ = new_run_id();
      dir_ = out_ + ".partial-" + run_id_;
      if (::mkdir(dir_.c_str(), 0755) != 0)
        throw usage_error("option --out: cannot make the run's folder " + dir_ + ": " + std::strerror(errno));
      made_ = true;
    }
    try {
      lock();
      refuse_while_another_runs();
    } catch (...) {
      abandon();
      throw;
    }
  }
  ResultSet(const ResultSet&) = delete;
  ResultSet& operator=(const ResultSet&) = delete;
  ~ResultSet() {
    if (lock_ >= 0) ::close(lock_);
  }

  const std::string& out() const noexcept { return out_; }
  const std::string& run_id() const noexcept { return run_id_; }
  /// The folder being written, OUT.partial-RUNID.
  const std::string& dir() const noexcept { return dir_; }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  /// The path of the output `name` in the run's folder: the manifest lists it at the commit.
  std::string output(const std::string& name) {
    if (std::find(outputs_.begin(), outputs_.end(), name) == outputs_.end()) outputs_.push_back(name);
    return file(name);
  }

  /// Removes the run's folder if this run made it and it is still empty (a new run stopped before it
  /// wrote anything).
  void abandon() {
    if (made_) ::rmdir(dir_.c_str());
  }

  /// Folders beside OUT named as this program names a run's folder, OUT.partial-*, but this run's: to be
  /// listed with advice, never removed. None is another run's (refuse_while_another_runs).
  std::vector<std::string> interrupted_runs() const {
    std::vector<std::string> found;
    const auto [parent, name] = detail::split_last(out_);
    for (const std::string& n : detail::entries(parent).value_or(std::vector<std::string>{})) {
      const std::string path = (parent == "/" ? parent : parent + "/") + n;
      struct stat st {};
      if (n.rfind(name + ".partial-", 0) == 0 && path != dir_ && ::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        found.push_back(path);
    }
    std::sort(found.begin(), found.end());
    return found;
  }

  /// Completes the set: stamps the outputs with the run id, writes summary.json (`summary`, which carries
  /// the id), then the manifest (the outputs and the checkpoint at their sizes), each flushed to disk;
  /// moves the folder to OUT in one rename (exchanged with an earlier set, which is then removed as far
  /// as its own manifest proves it), and only then drops the checkpoint. A stop at any moment leaves the
  /// checkpoint to resume from or the complete set in OUT; a refused rename leaves OUT as it was.
  void commit(const std::string& summary) {
    for (const std::string& name : outputs_)
      if (name.size() > 4 && name.compare(name.size() - 4, 4, ".json") != 0) detail::stamp(file(name), run_id_);
    plot::write_text_file(output("summary.json"), summary + '\n');
    ::unlink(file(std::string(checkpoint_name) + ".tmp").c_str());  // a stopped checkpoint write's, this run's
    std::vector<std::string> listed = outputs_;
    listed.push_back(checkpoint_name);
    Manifest::of(result_set_kind, run_id_, dir_, listed).write(dir_, manifest_name);
    detail::sync_folder(dir_);
    const std::string changed = not_a_result_set(out_);
    if (!changed.empty()) throw std::runtime_error(out_ + " changed during the run: " + changed + "; " + kept());
    struct stat st {};
    const bool replacing = ::lstat(out_.c_str(), &st) == 0;
    const unsigned flag = replacing ? RENAME_EXCHANGE : RENAME_NOREPLACE;
    if (::renameat2(AT_FDCWD, dir_.c_str(), AT_FDCWD, out_.c_str(), flag) != 0)
      throw std::runtime_error("cannot move " + dir_ + " into place as " + out_ + ": " + std::strerror(errno) + "; " +
                               kept());
    detail::sync_folder(detail::split_last(out_).first);
    ::unlink((out_ + "/" + checkpoint_name).c_str());
    if (!replacing) return;
    // dir_ is now the earlier set (or the empty folder OUT was).
    const auto earlier = Manifest::read(dir_, manifest_name, result_set_kind);
    if (!(earlier ? earlier->remove_proven(dir_, manifest_name) : ::rmdir(dir_.c_str()) == 0))
      left_ = dir_ + " (the earlier " + out_ + ") is left: it holds files no manifest of it lists";
  }

  /// After commit(): what was left of the earlier set, or "".
  const std::string& left() const noexcept { return left_; }

  /// After commit(): why the set on disk is not what the manifest says, or "" (read back from OUT).
  std::string verify() const {
    const auto m = Manifest::read(out_, manifest_name, result_set_kind);
    if (!m || m->run_id != run_id_) return out_ + "/" + manifest_name + " is not this run's";
    for (const auto& [name, size] : m->files)
      if (name != checkpoint_name && !m->proves(out_, name))
        return out_ + "/" + name + " is not on disk at the " + std::to_string(size) + " bytes written";
    return "";
  }

 private:
  std::string kept() const {
    return out_ + " is as it was; the run's folder " + dir_ + " keeps its outputs and checkpoint (biaxial --resume " +
           shell_quoted(dir_) + " writes them again)";
  }

  void refuse_unless_replaceable() const {
    std::string why = not_renameable(out_);
    if (!why.empty())
      throw usage_error("option --out: " + out_ + " cannot take a result set, as " + why +
                        " (a set is moved into place by a rename): give a folder inside it, e.g. " +
                        (out_ == "/" ? std::string("/biaxial") : out_ + "/biaxial"));
    why = not_a_result_set(out_);
    if (!why.empty())
      throw usage_error("option --out: " + out_ + " is kept, as " + why +
                        ": a run replaces only a result set of this program that its manifest proves whole "
                        "(choose another folder, or empty it)");
  }

  /// An exclusive flock on the open folder. Another run's brief look (refuse_while_another_runs) may
  /// hold it for a moment; a run that holds it for longer is a second run of the same folder.
  void lock() {
    lock_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (lock_ < 0) throw std::runtime_error("cannot open the run's folder " + dir_ + ": " + std::strerror(errno));
    for (int tries = 0; ::flock(lock_, LOCK_EX | LOCK_NB) != 0; ++tries) {
      if (errno != EWOULDBLOCK || tries == 100)
        throw busy_error(dir_ + " is being written by another run (it holds the folder's lock): wait for it to end");
      ::usleep(1000);
    }
  }

  void refuse_while_another_runs() const {
    for (const std::string& d : interrupted_runs()) {
      const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (fd < 0) continue;
      const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
      ::close(fd);
      if (held)
        throw busy_error(out_ + " is being written by another run (its folder " + d +
                         " is locked): wait for it to end, or choose another --out");
    }
  }

  std::string out_, run_id_, dir_, left_;
  std::vector<std::string> outputs_;
  bool made_ = false;
  int lock_ = -1;
};

}  // namespace biaxial

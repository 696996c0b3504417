/// @brief The run's result set: complete or absent. Written in a folder beside --out, stamped with the
/// run id, then moved into place whole; one run at a time per folder (docs/biaxial.md, result set).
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
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "options.hpp"

namespace biaxial {

/// Another run holds the folder: main() exits with status 4.
struct busy_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr const char* checkpoint_name = "checkpoint.bin";

/// `--out DIR` as an absolute path without a trailing separator. A link (the last component) is
/// followed: the set replaces the one in its target, and the link stays.
inline std::string normal_out(const std::string& out) {
  namespace fs = std::filesystem;
  fs::path p = fs::absolute(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(p, ec)) {
    const fs::path target = fs::canonical(p, ec);
    if (ec) throw usage_error(p.string() + " is a link to nothing that exists (" + ec.message() + ")");
    return target.string();
  }
  return p.string();
}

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
  const std::string up = std::filesystem::path(dir).parent_path().string();
  if (dir == "/" || up.empty() || ::stat(up.c_str(), &parent) != 0) return "it is the root of the file system";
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

namespace detail {
inline bool is_output(const std::filesystem::path& p) {
  const std::string e = p.extension().string();
  return e == ".csv" || e == ".svg" || e == ".json";
}

/// The first `lines` lines of `file` (at most 4 kB).
inline std::string head(const std::filesystem::path& file, int lines) {
  std::ifstream f(file, std::ios::binary);
  std::string text(4096, '\0');
  f.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(f.gcount()));
  std::size_t end = 0;
  for (int k = 0; k < lines; ++k) {
    end = text.find('\n', end);
    if (end == std::string::npos) return text;
    if (k + 1 < lines) ++end;
  }
  return text.substr(0, end);
}

/// The run id of summary.json in `dir`, or "".
inline std::string summary_run_id(const std::filesystem::path& dir) {
  const std::string text = head(dir / "summary.json", 3);
  const std::string key = "\"run_id\": \"";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return "";
  const std::size_t end = text.find('"', at + key.size());
  return end == std::string::npos ? "" : text.substr(at + key.size(), end - at - key.size());
}

/// Whether `file` starts with the checkpoint's magic (checkpoint.hpp).
inline bool is_checkpoint(const std::filesystem::path& file) { return head(file, 1).rfind("BIAXIALC", 0) == 0; }

/// Why `dir` may not be replaced by a result set, or "". Replaced: absent, empty, or one of this
/// program's sets: a summary.json with a run id, and besides it only CSV and SVG files stamped with
/// that id (stamp()), and the checkpoint a kill during the commit may leave.
inline std::string not_a_result_set(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return "it is not a folder";
  const std::string id = summary_run_id(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const fs::path& p = e.path();
    const std::string name = p.filename().string(), kind = p.extension().string();
    if (!e.is_regular_file() || !is_output(p)) {
      if (e.is_regular_file() && (name == "checkpoint.bin" || name == "checkpoint.bin.tmp") && !id.empty() &&
          is_checkpoint(p))
        continue;
      return "it holds '" + name + "', which no result set has";
    }
    if (name == "summary.json") continue;
    if (id.empty()) return "it holds '" + name + "' but no summary.json of a result set";
    const bool stamped = kind == ".csv"   ? head(p, 1) == "# run_id " + id
                         : kind == ".svg" ? head(p, 2).find("<!-- run_id " + id + " -->") != std::string::npos
                                          : false;
    if (!stamped)
      return "it holds '" + name + "', which is not a file of the result set " + id + " (not stamped with its run id)";
  }
  if (fs::exists(fs::path(dir) / "summary.json") && id.empty()) return "its summary.json is not a result set's";
  return "";
}

/// Adds the run id to a written file: an SVG comment after the XML declaration, a first CSV line `# run_id ID`.
inline void stamp(const std::filesystem::path& file, const std::string& run_id) {
  std::string text;
  {
    std::ifstream f(file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  if (file.extension() == ".svg") {
    const std::size_t line = text.find('\n') + 1;
    text.insert(line, "<!-- run_id " + run_id + " -->\n");
  } else if (file.extension() == ".csv") {
    text.insert(0, "# run_id " + run_id + "\n");
  }
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + file.string());
}
}  // namespace detail

/// Refuses --export-lammps DIR at OUT or inside it, where the commit of the set would remove it.
inline void refuse_export_inside(const std::string& out, const std::string& export_dir) {
  const std::string o = normal_out(out), e = normal_out(export_dir);
  if (e == o || e.rfind(o + "/", 0) == 0)
    throw usage_error("option --export-lammps: " + e + " is inside --out " + o +
                      ", which a run replaces whole with its result set: give a folder beside it");
}

/// One run's folder. A new run checks that OUT can take a set (not a mount point; absent, empty or an
/// earlier result set), locks OUT (flock on OUT.lock, which records the holder's pid), checks again
/// under the lock, and writes into OUT.partial-RUNID beside it; commit() moves that folder into place,
/// replacing the earlier set whole. A resumed run takes the interrupted run's folder, id and OUT. The
/// lock goes with the process.
class ResultSet {
 public:
  /// A new run (`run_id` empty) or the continuation of `run_id`, whose folder is `partial`.
  explicit ResultSet(const std::string& out, std::string run_id = "", std::string partial = "")
      : out_(normal_out(out)), run_id_(std::move(run_id)), dir_(partial.empty() ? "" : normal_out(partial)) {
    namespace fs = std::filesystem;
    refuse_unless_replaceable();  // before the lock file is made: a refused OUT leaves nothing
    fs::create_directories(fs::path(out_).parent_path());
    lock();
    refuse_unless_replaceable();
    if (run_id_.empty()) {
      run_id_ = new_run_id();
      dir_ = out_ + ".partial-" + run_id_;
      fs::create_directory(dir_);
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

  /// Removes the folder being written (a new run that stops before it has anything to keep).
  void abandon() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }

  /// Folders OUT.partial-* and OUT.old-* of earlier runs into OUT, left beside it. No other process
  /// writes them: this one holds OUT's lock.
  std::vector<std::string> interrupted_runs() const {
    namespace fs = std::filesystem;
    std::vector<std::string> found;
    const std::string name = fs::path(out_).filename().string();
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(out_).parent_path())) {
      const std::string n = e.path().filename().string();
      if ((n.rfind(name + ".partial-", 0) == 0 || n.rfind(name + ".old-", 0) == 0) && e.is_directory() &&
          e.path().string() != dir_)
        found.push_back(e.path().string());
    }
    std::sort(found.begin(), found.end());
    return found;
  }

  /// Completes the set: stamps every file with the run id, writes summary.json (`summary`, which
  /// carries the id) last, then moves the folder to OUT (an earlier set there is swapped out in one
  /// rename and removed) and only then drops the checkpoint: a kill at any moment leaves either the
  /// checkpoint to resume from or the complete set in OUT.
  void commit(const std::string& summary) {
    namespace fs = std::filesystem;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_))
      if (detail::is_output(e.path())) detail::stamp(e.path(), run_id_);
    {
      std::ofstream f(file("summary.json"));
      f << summary << '\n';
      if (!f) throw std::runtime_error("cannot write " + file("summary.json"));
    }
    const auto drop_checkpoint = [&] {
      fs::remove(out_ + "/" + checkpoint_name);
      fs::remove(out_ + "/" + checkpoint_name + ".tmp");
    };
    if (!fs::exists(out_)) {
      fs::rename(dir_, out_);
      drop_checkpoint();
      return;
    }
    if (::renameat2(AT_FDCWD, dir_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without the exchange: OUT is absent for a moment, never partial.
      const std::string old = out_ + ".old-" + run_id_;
      fs::rename(out_, old);
      fs::rename(dir_, out_);
      drop_checkpoint();
      fs::remove_all(old);
      return;
    }
    drop_checkpoint();
    fs::remove_all(dir_);  // now the earlier set
  }

 private:
  void refuse_unless_replaceable() const {
    std::string why = not_renameable(out_);
    if (!why.empty())
      throw usage_error("option --out: " + out_ + " cannot take a result set, as " + why +
                        " (a set is moved into place by a rename): give a folder inside it, e.g. " +
                        (out_ == "/" ? std::string("/biaxial") : out_ + "/biaxial"));
    why = detail::not_a_result_set(out_);
    if (!why.empty())
      throw usage_error("option --out: " + out_ + " is kept, as " + why +
                        ": a run replaces only an earlier result set of this program (choose another folder, "
                        "or empty it)");
  }

  void lock() {
    const std::string path = out_ + ".lock";
    lock_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_ < 0) throw std::runtime_error("cannot open the lock file " + path + ": " + std::strerror(errno));
    if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
      std::string pid;
      std::ifstream(path) >> pid;
      throw busy_error(out_ + " is being written by another run (pid " + (pid.empty() ? "unknown" : pid) + ", lock " +
                       path + "): wait for it to end, or choose another --out");
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    if (::ftruncate(lock_, 0) != 0 || ::pwrite(lock_, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
      throw std::runtime_error("cannot write the lock file " + path + ": " + std::strerror(errno));
  }

  std::string out_, run_id_, dir_;
  int lock_ = -1;
};

}  // namespace biaxial

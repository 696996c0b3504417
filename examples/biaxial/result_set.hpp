/// @brief The run's result set: complete or absent. Written in a folder beside --out, stamped with the
/// run id, then moved into place whole; one run at a time per folder (docs/biaxial.md, result set).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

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

/// `--out DIR` as an absolute path without a trailing separator.
inline std::string normal_out(const std::string& out) {
  std::filesystem::path p = std::filesystem::absolute(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.string();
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

/// Why `dir` may not be replaced by a result set, or "" (absent, empty, or a result set: summary.json
/// and files of the set's kinds only).
inline std::string not_a_result_set(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return "it is not a folder";
  bool any = false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    any = true;
    if (!e.is_regular_file() || !is_output(e.path()))
      return "it holds '" + e.path().filename().string() + "', which no result set has";
  }
  if (any && !fs::exists(fs::path(dir) / "summary.json")) return "it holds no summary.json";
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

/// One run's folder. A new run locks OUT (flock on OUT.lock, which records the holder's pid), checks
/// that OUT is absent, empty or an earlier result set, and writes into OUT.partial-RUNID beside it;
/// commit() moves that folder into place, replacing the earlier set whole. A resumed run takes the
/// interrupted run's folder, id and OUT. The lock goes with the process.
class ResultSet {
 public:
  /// A new run (`run_id` empty) or the continuation of `run_id`, whose folder is `partial`.
  explicit ResultSet(const std::string& out, std::string run_id = "", std::string partial = "")
      : out_(normal_out(out)), run_id_(std::move(run_id)), dir_(partial.empty() ? "" : normal_out(partial)) {
    namespace fs = std::filesystem;
    fs::create_directories(fs::path(out_).parent_path());
    lock();
    const std::string why = detail::not_a_result_set(out_);
    if (!why.empty())
      throw usage_error("option --out: " + out_ + " is kept, as " + why +
                        ": a run replaces only an earlier result set (choose another folder, or empty it)");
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

  /// Folders of earlier interrupted runs into OUT, left beside it (they can be resumed).
  std::vector<std::string> interrupted_runs() const {
    namespace fs = std::filesystem;
    std::vector<std::string> found;
    const std::string prefix = fs::path(out_).filename().string() + ".partial-";
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(out_).parent_path()))
      if (e.path().filename().string().rfind(prefix, 0) == 0 && e.path().string() != dir_)
        found.push_back(e.path().string());
    return found;
  }

  /// Completes the set: drops the checkpoint, stamps every file with the run id, writes summary.json
  /// (`summary`, which carries the id) last, then moves the folder to OUT; an earlier set there is
  /// swapped out in one rename and removed.
  void commit(const std::string& summary) {
    namespace fs = std::filesystem;
    fs::remove(file(checkpoint_name));
    fs::remove(file(std::string(checkpoint_name) + ".tmp"));
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) detail::stamp(e.path(), run_id_);
    {
      std::ofstream f(file("summary.json"));
      f << summary << '\n';
      if (!f) throw std::runtime_error("cannot write " + file("summary.json"));
    }
    if (!fs::exists(out_)) {
      fs::rename(dir_, out_);
      return;
    }
    if (::renameat2(AT_FDCWD, dir_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without the exchange: OUT is absent for a moment, never partial.
      const std::string old = out_ + ".old-" + run_id_;
      fs::rename(out_, old);
      fs::rename(dir_, out_);
      fs::remove_all(old);
      return;
    }
    fs::remove_all(dir_);  // now the earlier set
  }

 private:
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

/// @brief SIGINT, SIGTERM, SIGHUP and SIGPIPE: during the shearing they ask for a checkpoint and a clean
/// exit; before it there is nothing to keep, and the process ends at once. A SIGPIPE that the process's
/// own write raised (progress text to a closed pipe) is not a stop: the write fails, the run goes on
/// (docs/robustness.md, signals).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace biaxial {

/// Thrown once a checkpoint has been written after a signal: main() exits with 128 + the signal.
struct interrupted : std::runtime_error {
  int signal;
  interrupted(int s, const std::string& what) : std::runtime_error(what), signal(s) {}
};

namespace interruption {
namespace detail {
inline volatile std::sig_atomic_t requested = 0;
inline volatile std::sig_atomic_t deferred = 0;  ///< 1 once the shearing (which checkpoints) has begun
inline char message[4096] = {};
inline std::size_t message_length = 0;
inline char empty_folder[4096] = {};

extern "C" inline void handle(int s, siginfo_t* info, void*) {
  if (s == SIGPIPE && info->si_pid == ::getpid()) return;  // raised by a write of this process
  requested = s;
  if (deferred) return;
  // Preparation: nothing is written yet; only async-signal-safe calls here.
  const ssize_t ignored = ::write(STDERR_FILENO, message, message_length);
  (void)ignored;
  if (empty_folder[0] != '\0') ::rmdir(empty_folder);
  ::_exit(128 + s);
}

inline void copy(char* to, std::size_t size, const std::string& from) {
  std::strncpy(to, from.c_str(), size - 1);
  to[size - 1] = '\0';
}
}  // namespace detail

/// The signals that stop a run.
inline constexpr int signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

/// Installs the handlers. Until defer() a signal ends the process at once, printing that the earlier
/// results in `out` are untouched, and removes `folder` (the run's, still empty).
inline void arm(const std::string& out, const std::string& folder) {
  detail::copy(detail::message, sizeof detail::message,
               "biaxial: interrupted before the shearing: nothing to resume; " + out + " is as it was\n");
  detail::message_length = std::strlen(detail::message);
  detail::copy(detail::empty_folder, sizeof detail::empty_folder, folder);
  struct sigaction a {};
  a.sa_sigaction = detail::handle;
  a.sa_flags = SA_SIGINFO;
  sigemptyset(&a.sa_mask);
  for (const int s : signals) sigaction(s, &a, nullptr);
}
/// From now on a signal is only recorded, for the shearing loop to see (requested()).
inline void defer() { detail::deferred = 1; }
/// The signal received since defer(), or 0.
inline int requested() { return detail::requested; }
inline const char* name(int s) {
  return s == SIGINT    ? "SIGINT"
         : s == SIGTERM ? "SIGTERM"
         : s == SIGHUP  ? "SIGHUP"
         : s == SIGPIPE ? "SIGPIPE"
                        : "a signal";
}
}  // namespace interruption

}  // namespace biaxial

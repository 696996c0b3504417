/// @brief Progress on stderr: a bar when stderr is a terminal, plain periodic lines otherwise (docs/biaxial.md).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace biaxial {

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Progress(bool terminal = isatty(STDERR_FILENO) != 0) : terminal_(terminal) {}

  /// Starts a stage: its name is shown on each line.
  void stage(const std::string& name) {
    finish_line();
    stage_ = name;
    stage_start_ = Clock::now();
    last_ = stage_start_ - std::chrono::hours(1);
  }

  /// `fraction` of the stage done (0..1, or < 0 if unknown), `steps` taken in this stage so far.
  /// Cheap to call every step: it reads the clock only every 256 calls.
  void update(double fraction, std::uint64_t steps, double strain) {
    if ((++calls_ & 255u) != 0) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < (terminal_ ? 0.2 : 10.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
    const double rate = elapsed > 0 ? double(steps) / elapsed : 0;
    char left[32] = "?";
    if (fraction > 0.001) std::snprintf(left, sizeof left, "%.0f s", elapsed * (1 - fraction) / fraction);
    if (terminal_) {
      const int width = 30;
      const int full = fraction < 0 ? 0 : int(fraction * width + 0.5);
      std::string bar(std::size_t(std::min(full, width)), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\r%-13s [%s] %5.1f %%  strain %6.3f %%  %8.0f steps/s  left %-8s", stage_.c_str(),
                   bar.c_str(), fraction < 0 ? 0.0 : 100 * fraction, 100 * strain, rate, left);
      open_line_ = true;
    } else {
      std::fprintf(stderr, "biaxial: %s %.1f %% done, strain %.3f %%, %llu steps, %.0f steps/s, left %s\n",
                   stage_.c_str(), fraction < 0 ? 0.0 : 100 * fraction, 100 * strain,
                   static_cast<unsigned long long>(steps), rate, left);
    }
    std::fflush(stderr);
  }

  /// A message on its own line.
  void note(const std::string& text) {
    finish_line();
    std::fprintf(stderr, "biaxial: %s\n", text.c_str());
  }

  ~Progress() { finish_line(); }

 private:
  void finish_line() {
    if (open_line_) std::fputc('\n', stderr);
    open_line_ = false;
  }

  bool terminal_;
  bool open_line_ = false;
  std::string stage_;
  Clock::time_point stage_start_ = Clock::now(), last_ = Clock::now();
  unsigned calls_ = 0;
};

}  // namespace biaxial

#pragma once
// Progress of a long run on stderr: what has been reached, the rate, and an estimate of the
// time left. At most one line per `interval` seconds, so it costs nothing in a tight loop.

#include <chrono>
#include <cstdio>
#include <string>

namespace fj::protocol {

class Progress {
 public:
  Progress(std::string what, double total, double interval_seconds = 10.0, std::FILE* out = stderr)
      : what_(std::move(what)), total_(total), interval_(interval_seconds), out_(out),
        start_(Clock::now()), last_(start_) {}

  // `done` of `total` units of work; `detail` is appended to the line (e.g. "phi = 0.8412").
  void update(double done, const std::string& detail = "") {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_ || out_ == nullptr) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = total_ > 0.0 ? done / total_ : 0.0;
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(out_, "[%s] %5.1f%%  %s  elapsed %.0f s, ETA %.0f s\n", what_.c_str(),
                 100.0 * fraction, detail.c_str(), elapsed, eta);
    std::fflush(out_);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_;
  double total_, interval_;
  std::FILE* out_;
  Clock::time_point start_, last_;
};

}  // namespace fj::protocol

#pragma once
// Running gnuplot on one script, without a shell: gnuplot from PATH, an argv array, the
// script's inputs passed as gnuplot variables with -e (scriptdir, datadir, outfile, terminal).
// Paths must be plain ([A-Za-z0-9_./-]) because they are pasted into gnuplot string literals.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fj::figures {

struct GnuplotJob {
  std::filesystem::path script;
  std::filesystem::path datadir;  // the figure's data tables
  std::filesystem::path outfile;  // what gnuplot writes
  std::string terminal;           // "pdf" or "png": style.gp picks the cairo terminal
};

// gnuplot exited non-zero or was killed: what() holds its stderr.
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs gnuplot and waits; returns its stderr (warnings) when it exits 0; throws GnuplotError
// otherwise, std::invalid_argument for a path that is not plain (pipeline/paths/PlainPath.h).
std::string run_gnuplot(const GnuplotJob& job);

}  // namespace fj::figures

#pragma once
// Bad input that is not a params error (a missing or unreadable input artifact, an artifact of
// the wrong kind): the stages exit with code 2 on it (pipeline/cli/StageCli.h). Its own header, so
// that the artifact schemas and the figure tables that throw it need not include the command
// line (CLI11) and the engine.

#include <stdexcept>

namespace fj::pipeline {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fj::pipeline

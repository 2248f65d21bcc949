#pragma once
// A number on a stage's command line is read by the params rule (params/Number.h: the whole text
// must be the number, and it must be finite) and checked against a stated range, which --help
// shows: all before any work, so a bad option logs no event. One mechanism for every numeric
// option, because CLI11's own checks pass nan and inf (NonNegativeNumber, PositiveNumber) and its
// integer conversion reads 010 as octal 8.
//
//   app.add_option("--mu", mu, "friction")->check(pipeline::real_in(pipeline::range_of("compress.mu")));

#include <CLI/CLI.hpp>

#include <string>

#include "params/Schema.h"

namespace fj::pipeline {

// A finite real in `range`.
CLI::Validator real_in(const params::Range& range);
// A decimal integer in `range` (digits only, no leading zeros: what CLI11 reads is what was meant).
CLI::Validator integer_in(const params::Range& range);

// The range of a stage's params key (params/PipelineSchema.cpp), for an option that stands for
// it, so an option and its key refuse the same values: compress --mu is one of compress.mu.
const params::Range& range_of(const std::string& key);

}  // namespace fj::pipeline

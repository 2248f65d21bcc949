#pragma once
// A state sheared (SPEC §4) and measured: the record, G and G'' of every complete cycle, the
// reported cycle's stress-strain loop. One function for the two stages that shear (shear, and
// find_phic's dynamic method), so that which G a shear gives is decided in one place
// (analysis::reported_cycle).

#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/Moduli.h"
#include "protocol/ShearRun.h"

namespace fj::pipeline {

struct ShearMeasurement {
  protocol::ShearRecord record;
  std::vector<analysis::CycleModuli> cycles;
  analysis::StressStrainLoop loop;  // of the reported cycle
  const analysis::CycleModuli& reported() const { return analysis::reported_cycle(cycles); }
};

ShearMeasurement shear_and_measure(
    const dem::SystemState& state, const protocol::ShearSpec& spec,
    const std::function<void(std::uint64_t step, std::uint64_t total)>& progress = {});

}  // namespace fj::pipeline

#include "protocol/Compress.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fj::protocol {

std::vector<long> grid_steps(double phi_initial, double delta_phi, const std::vector<double>& save) {
  if (!(delta_phi > 0.0)) throw std::invalid_argument("compress: delta_phi must be > 0");
  std::vector<long> steps;
  for (double phi : save) {
    const double k = (phi - phi_initial) / delta_phi;
    const long kk = std::lround(k);
    if (kk < 0 || std::fabs(phi - (phi_initial + static_cast<double>(kk) * delta_phi)) > 1e-9) {
      std::ostringstream msg;
      msg << "compress: save phi " << phi << " is not on the grid phi_I + k delta_phi (phi_I = "
          << phi_initial << ", delta_phi = " << delta_phi << ")";
      throw std::invalid_argument(msg.str());
    }
    steps.push_back(kk);
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

void compress(const dem::SystemState& start, const CompressSpec& spec,
              const std::function<void(double, const dem::SystemState&)>& saved,
              const std::function<void(double)>& progress) {
  const double phi_initial = start.packing_fraction();
  const std::vector<long> steps = grid_steps(phi_initial, spec.delta_phi, spec.save);
  if (steps.empty()) return;
  dem::Simulation sim(start, spec.law, dem::ShearProtocol{}, spec.integrator);
  std::size_t next = 0;
  if (steps[0] == 0) {  // the start itself, relaxed once with friction on
    dem::relax(sim, spec.relax);
    saved(phi_initial, sim.state());
    ++next;
  }
  for (long k = 1; next < steps.size(); ++k) {
    const double phi = phi_initial + static_cast<double>(k) * spec.delta_phi;
    dem::compress_to(sim, phi);
    dem::relax(sim, spec.relax);
    if (progress) progress(phi);
    if (k == steps[next]) {
      saved(phi, sim.state());
      ++next;
    }
  }
}

}  // namespace fj::protocol

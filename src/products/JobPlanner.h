#pragma once
// What a product's plan (ProductSpec::plan, in the product's own file) asks of the planner: the
// preset's params, checks that name the key, and the job of each artifact a group holds,
// returned as its key. The planner (src/dag/Plan.cpp) makes each job once, its inputs before
// it, under the key its stage computes (pipeline/cli/StageKeys.h), so two products asking for
// one artifact share one job.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "params/Params.h"
#include "pipeline/files/Manifest.h"
#include "products/Chain.h"

namespace fj::products {

class JobPlanner {
 public:
  virtual ~JobPlanner() = default;

  virtual const params::Params& params() const = 0;
  virtual std::size_t samples() const = 0;     // generate.seeds: samples 0 .. samples() - 1
  virtual std::int64_t disks() const = 0;      // generate.N
  // A ParamError "<file>: <key>: <what>", for a value the plan cannot use.
  virtual params::ParamError error(const std::string& key, const std::string& what) const = 0;

  // The list of mu at `key`, each checked to be in compress.mu; one mu.
  virtual std::vector<double> mus(const std::string& key) = 0;
  virtual void require_mu(double mu, const std::string& key) = 0;
  // The list of phi at `key`, each checked to be a saved state of the compression; one phi.
  virtual std::vector<double> phis(const std::string& key) = 0;
  virtual void require_saved_phi(double phi, const std::string& key) = 0;

  // The chain of sample `sample` at friction mu (Chain{}: the preset's own).
  virtual std::string compress(double mu, std::size_t sample, const Chain& chain) = 0;
  virtual std::string linear(double mu, std::size_t sample, const Chain& chain) = 0;
  virtual std::string find_phic(double mu, std::size_t sample, const Chain& chain) = 0;
  // A shear of the preset's chain at a saved phi, or at the sample's own phi_c + dphi.
  virtual std::string shear_at_phi(double mu, std::size_t sample, double phi, double gamma0,
                                   const ShearProtocol& protocol) = 0;
  virtual std::string shear_at_dphi(double mu, std::size_t sample, double dphi, double gamma0,
                                    const ShearProtocol& protocol) = 0;
  // The fits over shears, phi_c and linear artifacts (fit_g0_dz under the chain's params).
  virtual std::string fit_scaling(const std::vector<std::string>& shears,
                                  const std::vector<std::string>& phic,
                                  const std::vector<std::string>& linear) = 0;
  virtual std::string fit_g0_dz(const std::vector<std::string>& shears,
                                const std::vector<std::string>& phic,
                                const std::vector<std::string>& linear, const Chain& chain) = 0;

  // The (mu, sample) of every compression of the preset's own protocol asked for so far.
  virtual std::vector<std::pair<double, std::size_t>> preset_compressions() const = 0;
  // The manifests of the products planned before the one being planned, in plan order.
  virtual std::vector<const pipeline::Manifest*> planned() const = 0;
};

// The samples of a chain at another N than the preset's: the first finite_size.samples seeds
// (0: all of them).
std::size_t samples_at_other_n(const JobPlanner& jobs);

}  // namespace fj::products

// generate relaxes with the params' normal law (model.kn, model.eta_n, no friction): the law its
// key records is the law its physics used.

#include "StageTestUtil.h"
#include "params/Params.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "products/Registry.h"
#include "protocol/Generate.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

dem::SystemState generated(const fs::path& root, const std::vector<std::string>& sets) {
  std::vector<std::string> args = {"--seed", "1"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const RunResult r = stage(FJ_GENERATE_EXE, root, args);
  EXPECT_EQ(r.rc, 0) << r.err;
  return pipeline::generated_state(store::read_artifact(r.path()));
}

// The smoke preset's generate run, in process, with a given normal law.
dem::SystemState in_process(double kn, double eta_n) {
  const params::Params p = params::Params::load(FJ_SMOKE_PARAMS, {}, products::pipeline_schema());
  protocol::GenerateSpec spec;
  spec.n = static_cast<std::size_t>(p.integer("generate.N"));
  spec.phi_initial = p.real("generate.phi_I");
  spec.seed = 1;
  spec.kn = kn;
  spec.eta_n = eta_n;
  spec.integrator = {p.real("integrator.dt"), p.real("integrator.skin"), 1};
  spec.relax.criteria.temperature_threshold = p.real("relax.T_th");
  spec.relax.max_steps = static_cast<std::uint64_t>(p.integer("relax.max_steps"));
  return protocol::generate(spec);
}

TEST(GenerateStage, RelaxesWithTheParamsNormalLaw) {
  TempDir dir;
  const dem::SystemState smoke = generated(dir.root(), {});
  const dem::SystemState stiff = generated(dir.root(), {"model.kn=2"});
  const dem::SystemState soft_dashpot = generated(dir.root(), {"model.eta_n=0.5"});
  // The random placement overlaps, so the relaxation's trajectory depends on the law.
  EXPECT_NE(stiff.particles.x, smoke.particles.x) << "model.kn = 2 must change the physics";
  EXPECT_NE(soft_dashpot.particles.x, smoke.particles.x) << "so must model.eta_n = 0.5";
  EXPECT_EQ(stiff.particles.x, in_process(2.0, 1.0).particles.x) << "kn = 2 exactly";
  EXPECT_EQ(stiff.particles.px, in_process(2.0, 1.0).particles.px);
  EXPECT_EQ(soft_dashpot.particles.x, in_process(1.0, 0.5).particles.x);
  EXPECT_EQ(smoke.particles.x, in_process(1.0, 1.0).particles.x);
  // kt, eta_t and the tangential rule do not enter generate (no friction), nor its key.
  const RunResult r = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1", "--set", "model.kt=3"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(pipeline::generated_state(store::read_artifact(r.path())).particles.x,
            smoke.particles.x);
}

}  // namespace
}  // namespace fj::stages::test

#include "pipeline/artifacts/GenerateArtifact.h"

#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/cli/InputError.h"
#include "store/StateIO.h"

namespace fj::pipeline {

void put_generated(store::Content& content, const dem::SystemState& state) {
  store::put_state(content, state);
  set_layout(content, kGenerateLayout);
}

void put_converted(store::Content& content, const dem::SystemState& state) {
  store::put_state(content, state);
  set_layout(content, kConvertLayout);
}

dem::SystemState generated_state(const store::Artifact& a) {
  if (a.provenance.stage != "generate")
    throw InputError(a.file.string() + " is not a generate artifact but a " + a.provenance.stage +
                     " artifact");
  require_layout(a, kGenerateLayout);
  return store::get_state(a.content);
}

std::optional<double> generated_n(const store::Artifact& a) {
  return recorded_real(a, "generate.N");
}

}  // namespace fj::pipeline

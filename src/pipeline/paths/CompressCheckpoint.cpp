#include "pipeline/paths/CompressCheckpoint.h"

#include <cstdint>
#include <string>

#include "store/StateIO.h"

namespace fj::pipeline {

namespace {
const std::string kCursor = "cursor/";
const std::string kIndex = kCompressIndex;
// The artifact's layout plus a cursor. 2: the cursor's state keeps every spring
// (Simulation::resume_state()); a 1 had dropped those of pairs just come apart, so it cannot
// go on bitwise.
const std::string kCheckpointLayout = "compress-checkpoint 2";
}  // namespace

store::Content compress_checkpoint(const store::Content& states,
                                   const std::vector<CompressRow>& index,
                                   const protocol::CompressCursor& c) {
  store::Content out = states;
  if (!index.empty()) put_compress_index(out, index);
  out.put_scalar(kCursor + "k", static_cast<std::int64_t>(c.k));
  out.put_scalar(kCursor + "phase", static_cast<std::int64_t>(c.phase));
  out.put_scalar(kCursor + "fine_until", static_cast<std::int64_t>(c.fine_until.value_or(-1)));
  out.put_scalar(kCursor + "last_unjammed_k", static_cast<std::int64_t>(c.last_unjammed_k));
  store::put_state(out, c.state, kCursor + "state/");
  if (c.last_unjammed) store::put_state(out, *c.last_unjammed, kCursor + "last_unjammed/");
  out.set_layout(kCheckpointLayout);
  return out;
}

CompressSoFar read_compress_checkpoint(const store::Content& checkpoint) {
  if (checkpoint.layout() != kCheckpointLayout)
    throw std::runtime_error("checkpoint: layout '" + checkpoint.layout() + "', but this build reads '" +
                             kCheckpointLayout + "' (an older cursor cannot go on bitwise: remove "
                             "the checkpoint to run the compression from its start)");
  const auto integer = [&](const std::string& name) {
    const auto& v = checkpoint.get<std::int64_t>(kCursor + name);
    if (v.size() != 1) throw std::runtime_error("checkpoint: " + kCursor + name + " is not a scalar");
    return static_cast<long>(v[0]);
  };
  CompressSoFar s;
  protocol::CompressCursor& c = s.cursor;
  c.k = integer("k");
  const long phase = integer("phase");
  if (phase < 0 || phase > 2) throw std::runtime_error("checkpoint: cursor/phase out of range");
  c.phase = static_cast<protocol::CompressPhase>(phase);
  if (const long until = integer("fine_until"); until >= 0) c.fine_until = until;
  c.last_unjammed_k = integer("last_unjammed_k");
  c.state = store::get_state(checkpoint, kCursor + "state/");
  if (checkpoint.has(kCursor + "last_unjammed/particles/all/position"))
    c.last_unjammed = store::get_state(checkpoint, kCursor + "last_unjammed/");
  if (checkpoint.attribute(kIndex, "columns") != nullptr) s.index = get_compress_index(checkpoint);
  // The artifact so far: everything but the cursor and the index.
  const auto artifact_part = [&](const std::string& path) {
    return path.rfind(kCursor, 0) != 0 && path != kIndex && path.rfind(kIndex + "/", 0) != 0;
  };
  for (const auto& [path, data] : checkpoint.datasets())
    if (artifact_part(path)) s.states.put(path, data.data, data.shape);
  for (const auto& [path, attributes] : checkpoint.attributes())
    if (artifact_part(path))
      for (const auto& [name, value] : attributes) s.states.set_attribute(path, name, value);
  return s;
}

}  // namespace fj::pipeline

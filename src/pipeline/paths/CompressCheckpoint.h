#pragma once
// The compress stage's checkpoint (store/Checkpoint.h): the artifact as far as it has got, and
// where the compression stands, so that a rerun of the same key goes on from there and publishes
// the artifact a run that never stopped would have:
//
//   states/<k>/..., states/index   the saved states and their index rows so far, in the
//                                  artifact's own layout (CompressArtifact.h); no index before
//                                  the first save
//   cursor/k, cursor/phase, cursor/fine_until (-1: none), cursor/last_unjammed_k   i64 scalars
//   cursor/state/...               the relaxed state at step k (store/StateIO.h)
//   cursor/last_unjammed/...       the schedule's state to go back to, when there is one

#include <vector>

#include "pipeline/artifacts/CompressArtifact.h"
#include "protocol/Compress.h"
#include "store/Content.h"

namespace fj::pipeline {

struct CompressSoFar {
  store::Content states;            // states/<k>/... as put_compress_state wrote them
  std::vector<CompressRow> index;   // one row per saved state
  protocol::CompressCursor cursor;
};

store::Content compress_checkpoint(const store::Content& states,
                                   const std::vector<CompressRow>& index,
                                   const protocol::CompressCursor& cursor);
// The reader; std::runtime_error naming the dataset when the content is not such a checkpoint.
CompressSoFar read_compress_checkpoint(const store::Content& checkpoint);

}  // namespace fj::pipeline

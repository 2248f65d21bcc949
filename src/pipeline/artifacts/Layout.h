#pragma once
// The layout of an artifact kind, "<kind> <version>": written by the kind's one writer
// (store::Content::set_layout, the root attribute `layout`) and checked by its one reader, so a
// file of another layout is refused naming the file and both layouts instead of being misread.
// A file written before layouts were recorded has none and reads as version 1 of its kind.
// Bump a kind's version when its writer changes what or where it writes (docs/store.md, "Layouts").

#include <string>

#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

struct Layout {
  const char* kind;  // the stage that writes it: "compress", "shear", ...
  int version;
  // The oldest version this build's reader still reads (the reader branches on the version).
  int oldest_readable = version;

  std::string text() const;  // "compress 1"
};

// The writer's side: the content says its layout.
void set_layout(store::Content& content, const Layout& layout);

// The reader's side: the version of `artifact`'s layout (1 when it records none); throws
// InputError naming the file, its layout and the one this build reads when the kind differs or
// the version is outside [oldest_readable, version].
int require_layout(const store::Artifact& artifact, const Layout& layout);

// The same for a kind made from one compression (find_phic, shear): first, `artifact` must be of
// the layout's kind with its compress artifact as first input and at most one more (find_phic's
// linear, a shear's find_phic); InputError naming the file, its stage and inputs otherwise.
int require_layout_of_compress_child(const store::Artifact& artifact, const Layout& layout);

}  // namespace fj::pipeline

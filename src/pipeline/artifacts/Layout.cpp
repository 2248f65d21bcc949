#include "pipeline/artifacts/Layout.h"

#include <charconv>

#include "pipeline/cli/InputError.h"

namespace fj::pipeline {

std::string Layout::text() const { return std::string(kind) + " " + std::to_string(version); }

void set_layout(store::Content& content, const Layout& layout) { content.set_layout(layout.text()); }

int require_layout(const store::Artifact& a, const Layout& want) {
  const std::string& found = a.content.layout();
  const std::string readable =
      want.oldest_readable == want.version
          ? "'" + want.text() + "'"
          : "'" + std::string(want.kind) + " " + std::to_string(want.oldest_readable) + "' to '" +
                want.text() + "'";
  const auto refuse = [&](const std::string& what) {
    return InputError(a.file.string() + ": layout " + what + ", but this build reads " +
                      readable + " (docs/store.md, \"Layouts\")");
  };
  if (found.empty()) {  // written before layouts were recorded: the kind's first layout
    if (want.oldest_readable > 1) throw refuse("not recorded (so '" + std::string(want.kind) + " 1')");
    return 1;
  }
  const std::string prefix = std::string(want.kind) + " ";
  if (found.rfind(prefix, 0) != 0) throw refuse("'" + found + "'");
  int version = 0;
  const char* last = found.data() + found.size();
  if (std::from_chars(found.data() + prefix.size(), last, version).ptr != last)
    throw refuse("'" + found + "'");
  // One spelling per layout: "compress 01" or "compress 1 " is not "compress 1".
  if (found != prefix + std::to_string(version) || version < want.oldest_readable ||
      version > want.version)
    throw refuse("'" + found + "'");
  return version;
}

int require_layout_of_compress_child(const store::Artifact& a, const Layout& want) {
  if (a.provenance.stage != want.kind || a.provenance.input_keys.empty() ||
      a.provenance.input_keys.size() > 2)
    throw InputError(a.file.string() + " is not a " + want.kind + " artifact with its compress " +
                     "artifact as first input (stage " + a.provenance.stage + ", " +
                     std::to_string(a.provenance.input_keys.size()) + " inputs)");
  return require_layout(a, want);
}

}  // namespace fj::pipeline

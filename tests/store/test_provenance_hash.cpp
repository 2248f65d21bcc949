// The provenance hash (store/ProvenanceHash.h) against its documented byte format, computed
// independently: SHA-256 of "fricjam-provenance-hash 1\n", then for every provenance field in
// the artifact's order its name and its value, each preceded by its byte count (uint64, little
// endian); the input keys as their count and then one "input_key" field each, the Slurm fields
// empty outside Slurm, wall_seconds as the integer of its IEEE bits. The expected digest was
// computed with Python's hashlib from that description, not from this code.

#include <gtest/gtest.h>

#include "store/Artifact.h"
#include "store/ProvenanceHash.h"

namespace fj::store {
namespace {

Provenance example() {
  Provenance p;
  p.key = std::string(64, 'k');
  p.content_hash = std::string(64, 'c');
  p.stage = "shear";
  p.algorithm_version = 3;
  p.parameters = "model:\n  kn: 1\n";
  p.key_text = "text";
  p.input_keys = {"a1", "b2"};
  p.run = "run-7";
  p.git_commit = "0123abc";
  p.git_dirty = false;
  p.compiler = "GNU 12.2.0";
  p.flags = "-O3";
  p.build_type = "Release";
  p.threads = 2;
  p.execution = "threads: 2\n";
  p.host = "node1";
  p.start_time = "2026-12-18T17:00:00Z";
  p.end_time = "2026-12-18T17:00:01Z";
  p.wall_seconds = 1.5;
  p.executable = "/bin/shear";
  p.executable_sha256 = std::string(64, 'e');
  return p;
}

TEST(ProvenanceHash, FollowsItsDocumentedByteFormat) {
  EXPECT_EQ(provenance_hash(example()),
            "904dd4168c77db3624523f901b2a7c39fe5ea51ca2a9b80425c13e8038ca52bb");
}

TEST(ProvenanceHash, EveryFieldChangesIt) {
  const std::string base = provenance_hash(example());
  int fields = 0;
  const Provenance names = example();
  for_each_field(names, [&](const std::string& name, const auto&) {
    Provenance p = example();
    // Change the one field `name` through the same table, to a value it cannot already hold.
    for_each_field(p, [&](const std::string& other, auto& field) {
      if (other != name) return;
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, bool>) field = !field;
      else if constexpr (std::is_same_v<T, std::string>) field += "x";
      else if constexpr (std::is_same_v<T, std::vector<std::string>>) field.push_back("c3");
      else field += 1;
    });
    ++fields;
    EXPECT_NE(provenance_hash(p), base) << "the hash ignores " << name;
  });
  EXPECT_EQ(fields, 25);  // every member of Provenance, the placement as its four
}

}  // namespace
}  // namespace fj::store

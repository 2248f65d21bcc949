// convert: a state artifact to a LAMMPS data file and back (src/interchange/LammpsData.h).
//
//   build/bin/convert to-lammps --in <artifact or key> [--state states/3/] --out pack.data
//   build/bin/convert from-lammps --in pack.data --root results     (a `convert` artifact)

#include <fstream>
#include <iostream>
#include <sstream>

#include "interchange/LammpsData.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/files/ProductFiles.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/cli/StageCli.h"
#include "store/Sha256.h"
#include "store/StateIO.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"convert: a state artifact to a LAMMPS data file (2D, atom_style sphere, the "
               "box with its xy tilt), or a LAMMPS data file to a state artifact. Positions "
               "round-trip exactly; contact history is not carried (LAMMPS data files have no "
               "place for it).", "convert"};
  app.require_subcommand(1);
  std::string root = "results", input, output, prefix;
  auto* to = app.add_subcommand("to-lammps", "state artifact -> LAMMPS data file");
  to->add_option("--in", input, "state artifact: file or key")->required();
  to->add_option("--state", prefix,
                 "prefix of the state inside the artifact, e.g. " +
                     pipeline::compress_state_prefix(3) + " for a compress artifact, " +
                     pipeline::shear_final_prefix() +
                     " for a shear artifact (default: the artifact's only state)");
  to->add_option("--out", output, "LAMMPS data file to write")->required();
  to->add_option("--root", root, "results folder, to find an artifact by key")->capture_default_str();
  auto* from = app.add_subcommand("from-lammps", "LAMMPS data file -> state artifact in the store");
  from->add_option("--in", input, "LAMMPS data file")->required()->check(CLI::ExistingFile);
  from->add_option("--root", root, "results folder")->capture_default_str();

  return pipeline::stage_main(app, argc, argv, [&] {
    if (to->parsed()) {
      const store::Artifact in = pipeline::read_input(root, input, /*to_the_store=*/false);
      dem::SystemState s;
      try {
        s = store::get_state(in.content, prefix);
      } catch (const std::exception& e) {
        throw pipeline::InputError("no state under '" + prefix + "' in " + in.file.string() +
                                   " (a compress artifact holds " +
                                   pipeline::compress_state_prefix(0) + ", " +
                                   pipeline::compress_state_prefix(1) + ", ...; a shear "
                                   "artifact " + pipeline::shear_final_prefix() + "): " + e.what());
      }
      // Never over a file convert did not write (the event log, a params file, a device).
      std::ostringstream text;
      interchange::write_lammps_data(s, text);
      pipeline::ProductFiles::beside(output).write(output, text.str(), "--out");
      std::cout << output << "\n";
      return 0;
    }
    std::ifstream f(input);
    const dem::SystemState s = [&] {
      try {
        return interchange::read_lammps_data(f);
      } catch (const std::runtime_error& e) {  // a bad file is bad input: exit 2, named
        throw pipeline::InputError(input + ": " + e.what());
      }
    }();
    // The artifact is named by the file's content: the same data file gives the same key.
    YAML::Node key(YAML::NodeType::Map);
    key["lammps_data_sha256"] = store::Sha256::of_file(input);
    pipeline::StageOptions options;
    options.root = root;
    store::StageRun run(root, "convert", 1, key, {}, store::ExecutionSettings{});
    return pipeline::finish_stage_without_params(run, options, [&] {
      store::Content out;
      pipeline::put_converted(out, s);
      return out;
    });
  });
}

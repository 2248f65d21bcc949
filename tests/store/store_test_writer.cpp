// Helper process of the store tests (not a stage):
//   store_test_writer append LOG COUNT TAG GO_FILE
//       waits for GO_FILE, then appends COUNT events (COUNT/2 runs: started + failed), each
//       with writer = TAG and n = its index, to the event log LOG.
//   store_test_writer write ROOT PARTICLES [PAUSE_AFTER]
//       a stage run that writes a state of PARTICLES disks under ROOT; with PAUSE_AFTER (a
//       dataset path) it prints "paused" once that dataset is written and sleeps, so that the
//       test can SIGKILL it in the middle of the write.
//       Prints "key KEY" on success.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "store/EventLog.h"
#include "store/Sha256.h"
#include "store/StageRun.h"
#include "store/StateIO.h"

using namespace fj::store;

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "append" && argc == 6) {
    const EventLog log(argv[2]);
    const int count = std::stoi(argv[3]);
    const std::string tag = argv[4];
    while (!std::filesystem::exists(argv[5]))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    for (int n = 0; n < count; ++n) {
      const std::string run = tag + "-" + std::to_string(n / 2);
      const std::string key = Sha256::of(run);
      auto e = n % 2 == 0 ? events::started(run, "concurrency", key, 1, {}, "{}\n", "{}\n")
                          : events::failed(run, "concurrency", key, "test failure " + run);
      e["writer"] = tag;
      e["n"] = n;
      log.append(e);
    }
    return 0;
  }
  if (mode == "write" && (argc == 4 || argc == 5)) {
    const std::size_t n = std::stoul(argv[3]);
    const std::string pause_after = argc == 5 ? argv[4] : "";
    fj::dem::SystemState s;
    for (std::size_t k = 0; k < n; ++k)
      s.particles.add(static_cast<double>(k) * 1e-3, 0.5, k % 2 ? 1.0 : 1.0 / 1.4);
    s.box.L = 100.0;
    Content c;
    put_state(c, s);
    YAML::Node params;
    params["n"] = n;
    StageRun run(argv[2], "crash", 1, params, {});
    WriteOptions opts;
    opts.on_dataset = [&](const std::string& dataset) {
      if (dataset == pause_after) {
        std::cout << "paused" << std::endl;
        std::this_thread::sleep_for(std::chrono::seconds(60));
      }
    };
    run.finish(c, opts);
    std::cout << "key " << run.key() << std::endl;
    return 0;
  }
  std::cerr << "usage: store_test_writer append LOG COUNT TAG GO_FILE | write ROOT N [PAUSE]\n";
  return 2;
}

// Samples per second the run-file storage layer alone writes into SQLite (WAL, batched
// commits), for small lockstep-like payloads and for larger batches.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>

#include "recorder/sqlite_run_storage.h"

namespace skyroute {
namespace {

void BM_StorageWrite(benchmark::State& state) {
  const auto payload_bytes = static_cast<std::size_t>(state.range(0));
  const std::string path = "/tmp/skyroute_bench_storage_" + std::to_string(getpid()) + ".db";
  StoredSample sample;
  sample.topic = "skyroute_action";
  sample.type = "skyroute::msg::ActionBatch";
  // Pseudo-random bytes: they do not deflate, so large payloads measure the worst case.
  sample.payload.resize(payload_bytes);
  std::uint64_t x = 88172645463325252ULL;
  for (auto& b : sample.payload)
    b = static_cast<std::uint8_t>((x ^= x << 13, x ^= x >> 7, x ^= x << 17));
  sample.writer_guid = "01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33|0.0.1.3";
  long long written = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove(path);
    std::filesystem::remove(path + "-wal");
    std::filesystem::remove(path + "-shm");
    state.ResumeTiming();
    SqliteRunWriter writer(path);
    for (int i = 0; i < 100000; ++i) {
      sample.sequence = i;
      sample.receive_time_ns = i;
      writer.write(sample);
    }
    writer.finish();
    written += 100000;
  }
  std::filesystem::remove(path);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(written), benchmark::Counter::kIsRate);
  state.counters["MB_per_s"] =
      benchmark::Counter(static_cast<double>(written * static_cast<long long>(payload_bytes)) / 1e6,
                         benchmark::Counter::kIsRate);
}

BENCHMARK(BM_StorageWrite)
    ->Arg(56)
    ->Arg(1024)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace
}  // namespace skyroute

BENCHMARK_MAIN();

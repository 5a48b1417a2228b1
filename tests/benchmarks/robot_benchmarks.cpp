// SPDX-License-Identifier: Apache-2.0
// The robot's writing costs: the kinematic writer runs about a thousand times per learning
// generation; the simulated writer (Bullet arm + paper + camera) is the full path. One stroke
// per iteration, one core (the learner parallelises over strokes).

#include <benchmark/benchmark.h>

#include <string>

#include "robot/stroke_writer.h"
#include "trajectory/trajectory_json.h"

using namespace calligraphy;

namespace {

StrokeTrajectory fixture(const std::string& name) {
    return readTrajectoryFile(std::string(CALLIGRAPHY_SOURCE_DIR) + "/resources/trajectories/" +
                              name + ".json");
}

const char* const kFixtures[] = {"heng", "na", "shuwangou"};

void writeBenchmark(benchmark::State& state, WriterKind kind) {
    const StrokeTrajectory trajectory = fixture(kFixtures[state.range(0)]);
    const auto writer = makeStrokeWriter(kind);
    std::uint64_t seed = 1;
    for (auto _ : state) {
        benchmark::DoNotOptimize(writer->write(trajectory, seed++));
    }
    state.SetLabel(kFixtures[state.range(0)]);
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

static void BM_KinematicWrite(benchmark::State& state) {
    writeBenchmark(state, WriterKind::Kinematic);
}
BENCHMARK(BM_KinematicWrite)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

static void BM_SimulatedWrite(benchmark::State& state) {
    writeBenchmark(state, WriterKind::Simulated);
}
BENCHMARK(BM_SimulatedWrite)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

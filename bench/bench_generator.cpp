// Benchmark: one generator step (clamped top layer, one character, one core) on a bundled model,
// and the heap allocations made by steps once running (counted at the malloc level, Eigen
// included). Prints JSON.   ./build/bench/bench_generator [MODEL.tdbn]
#include <chrono>
#include <cstdio>

#include "support/allocation_counter.h"
#include "synthesis/gait_generator.h"

int main(int argc, char** argv) {
    const std::string path =
        argc > 1 ? argv[1] : std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn";
    auto model = tdbn::gait_model_load(path);
    if (!model) {
        std::fprintf(stderr, "%s\n", model.error().message.c_str());
        return 1;
    }
    tdbn::GaitGenerator g(model.value());
    for (int s = 0; s < 200; ++s) g.step(tdbn::GaitCommand::single(s % 2));  // warm up
    const long before = allocation_count();
    const int steps = 200000;
    double checksum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
        g.step(tdbn::GaitCommand::single((s / 150) % 2));
        checksum += g.frame()[5];
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long allocations = allocation_count() - before;
    std::printf(
        "{\n  \"benchmark\": \"generator_step\",\n  \"model\": \"%s\",\n  \"steps\": %d,\n  "
        "\"seconds\": %.4f,\n"
        "  \"microseconds_per_step\": %.3f,\n  \"allocations_while_stepping\": %ld,\n  "
        "\"checksum\": %.6f,\n  \"threads\": 1\n}\n",
        path.c_str(), steps, seconds, seconds / steps * 1e6, allocations, checksum);
    return allocations == 0 ? 0 : 2;
}

// Benchmark: wall time of layer-1 and layer-2 training for each variant on the reference split,
// and the process's peak resident memory. Prints JSON.
//   ./build/bench/bench_training [CMU_DIR] [THREADS]
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gait/gait_training.h"

using namespace tdbn;

static double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

int main(int argc, char** argv) {
    const std::string dir = (argc > 1 ? std::string(argv[1]) : std::string(TDBN_CMU_DIR_DEFAULT)) + "/35";
    const int threads = argc > 2 ? std::stoi(argv[2]) : 2;
    if (!std::filesystem::exists(dir + "/35.asf")) {
        std::fprintf(stderr, "bench_training: no CMU data at %s\n", dir.c_str());
        return 1;
    }
    const GaitConfig cfg;  // the reference configuration (equal to configs/paper.json)
    auto set = training_set_load(dir, cfg);
    if (!set) {
        std::fprintf(stderr, "%s\n", set.error().message.c_str());
        return 1;
    }
    const double rss_data = peak_rss_mb();
    std::printf("{\n  \"benchmark\": \"training\",\n  \"threads\": %d,\n  \"peak_rss_mb_after_loading\": %.1f,\n  \"variants\": [\n",
                threads, rss_data);
    const Variant variants[] = {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS};
    for (int i = 0; i < 4; ++i) {
        TrainingCurves curves;
        auto m = gait_train(set.value(), cfg, variants[i], 1, threads, nullptr, &curves);
        if (!m) {
            std::fprintf(stderr, "%s\n", m.error().message.c_str());
            return 1;
        }
        std::printf("    {\"variant\": \"%s\", \"layer1_seconds\": %.3f, \"layer2_seconds\": %.3f, \"total_seconds\": %.3f, "
                    "\"peak_rss_mb\": %.1f}%s\n",
                    variant_name(variants[i]), curves.layer1_seconds, curves.layer2_seconds,
                    curves.layer1_seconds + curves.layer2_seconds, peak_rss_mb(), i < 3 ? "," : "");
    }
    std::printf("  ]\n}\n");
    return 0;
}

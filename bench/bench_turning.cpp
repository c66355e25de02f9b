// Benchmark of a model with a learned turn (issue 24): the turns its data makes, and the heading
// rate it achieves when asked 0, +-30, +-60 and +-90 degrees per second (and beyond the data),
// gait by gait and style by style. Prints JSON.
//   ./build/bench/bench_turning MODEL.tdbn DATA_DIR
#include <cmath>
#include <cstdio>

#include "evaluation/turn_response.h"
#include "gait/gait_training.h"

using namespace tdbn;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_turning MODEL.tdbn DATA_DIR\n");
        return 1;
    }
    auto model = gait_model_load(argv[1]);
    if (!model) {
        std::fprintf(stderr, "bench_turning: %s\n", model.error().message.c_str());
        return 1;
    }
    const GaitModel& m = model.value();
    auto set = training_set_load(argv[2], m.config);
    if (!set) {
        std::fprintf(stderr, "bench_turning: %s\n", set.error().message.c_str());
        return 1;
    }
    std::printf("{\n  \"model\": \"%s\",\n  \"data_turn_rate\": {", argv[1]);
    for (int g = 0; g < m.gaits.count(); ++g) {
        const TurnRange r = turn_range(m, set.value().clips.of_gait(g));
        std::printf(
            "%s\n    \"%s\": {\"p05\": %.1f, \"p50\": %.1f, \"p95\": %.1f, \"largest\": %.1f, "
            "\"turning_share\": %.3f, \"turning_skating_m_s\": %.3f}",
            g ? "," : "", m.gaits.names[static_cast<std::size_t>(g)].c_str(), r.p05, r.p50, r.p95,
            r.largest, r.turning_share, r.turning_skating);
    }
    std::printf("\n  },\n  \"response\": [");
    const std::vector<double> rates = {-120, -90, -60, -30, 0, 30, 60, 90, 120};
    const int styles = std::max(m.styles.count(), 1);
    bool first = true;
    for (int g = 0; g < m.gaits.count(); ++g)
        for (int k = 0; k < styles; ++k) {
            auto trials = turn_response(m, GaitCommand::single(g, k), rates, 150, 600);
            if (!trials) {
                std::fprintf(stderr, "bench_turning: %s\n", trials.error().message.c_str());
                return 1;
            }
            for (const TurnTrial& t : trials.value()) {
                std::printf(
                    "%s\n    {\"gait\": \"%s\", \"style\": \"%s\", \"commanded\": %.0f, "
                    "\"achieved\": %.1f, \"wobble\": %.1f, \"speed_m_s\": %.2f, "
                    "\"skating_m_s\": %.3f, \"placed_skating_m_s\": %.3f}",
                    first ? "" : ",", m.gaits.names[static_cast<std::size_t>(g)].c_str(),
                    m.styles.count() ? m.styles.names[static_cast<std::size_t>(k)].c_str() : "",
                    t.commanded, t.achieved, t.wobble, t.speed, t.skating, t.placed_skating);
                first = false;
            }
        }
    std::printf("\n  ]\n}\n");
    return 0;
}

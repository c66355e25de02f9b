// Benchmark of a model of gaits and styles (issue 24): for every gait and style, the stride period
// and the path speed of the generated motion (400 steps under that command alone, the first 100
// left out, placed by the model's default travel) against the training clips of that cell. Path
// speed: the root's horizontal distance along its path per second (turning clips count what they
// walk). Prints JSON.
//   ./build/bench/bench_styles MODEL.tdbn DATA_DIR
#include <cmath>
#include <cstdio>

#include "evaluation/style_figures.h"
#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
#include "mocap/motion_convert.h"
#include "synthesis/script_generation.h"

using namespace tdbn;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_styles MODEL.tdbn DATA_DIR\n");
        return 1;
    }
    auto model = gait_model_load(argv[1]);
    if (!model) return std::fprintf(stderr, "bench_styles: %s\n", model.error().message.c_str()), 1;
    const GaitModel& m = model.value();
    auto set = training_set_load(argv[2], m.config);
    if (!set) return std::fprintf(stderr, "bench_styles: %s\n", set.error().message.c_str()), 1;
    const ClipSet& clips = set.value().clips;
    const int styles = std::max(m.styles.count(), 1);
    std::printf("{\n  \"model\": \"%s\",\n  \"cells\": [", argv[1]);
    int within = 0, cells = 0;
    for (int g = 0; g < m.gaits.count(); ++g)
        for (int k = 0; k < styles; ++k) {
            double period = 0, speed = 0;
            int n = 0;
            for (int i = 0; i < clips.size(); ++i) {
                if (clips.gait[static_cast<std::size_t>(i)] != g || clips.style_of(i) != k)
                    continue;
                const Motion at_rate = motion_resample(
                    m.skeleton, clips.motions[static_cast<std::size_t>(i)], m.step_rate());
                period += stride_period_steps(m.skeleton, at_rate);
                speed += path_speed(m.skeleton, at_rate, 0);
                ++n;
            }
            if (n == 0) continue;
            ScriptGenerationOptions o;
            o.commands =
                m.gaits.names[static_cast<std::size_t>(g)] +
                (m.styles.count() ? "+" + m.styles.names[static_cast<std::size_t>(k)] : "") + "@0";
            o.steps = 400;
            auto generated = script_generate(m, o, argv[1]);
            if (!generated)
                return std::fprintf(stderr, "bench_styles: %s\n",
                                    generated.error().message.c_str()),
                       1;
            Motion tail = generated.value().motion;
            tail.values = Eigen::MatrixXd(tail.values.rightCols(300));
            const double gen_period = stride_period_steps(m.skeleton, tail),
                         gen_speed = path_speed(m.skeleton, tail, 0);
            // No stride found (a body that stands still) has no period: null, and not within.
            const bool strides = gen_period > 0;
            const double pr = gen_period / (period / n), sr = gen_speed / (speed / n);
            const bool ok = strides && std::fabs(pr - 1) <= 0.15 && std::fabs(sr - 1) <= 0.15;
            within += ok, ++cells;
            char stride[64] = "null", ratio[64] = "null";
            if (strides) {
                std::snprintf(stride, sizeof stride, "%.1f", gen_period);
                std::snprintf(ratio, sizeof ratio, "%.2f", pr);
            }
            std::printf(
                "%s\n    {\"command\": \"%s\", \"clips\": %d, \"data_stride_steps\": %.1f, "
                "\"stride_steps\": %s, \"stride_ratio\": %s, \"data_speed_m_s\": %.2f, "
                "\"speed_m_s\": %.2f, \"speed_ratio\": %.2f, \"within_15_percent\": %s}",
                cells > 1 ? "," : "", o.commands.c_str(), n, period / n, stride, ratio, speed / n,
                gen_speed, sr, ok ? "true" : "false");
        }
    std::printf("\n  ],\n  \"cells_within_15_percent\": %d,\n  \"cell_count\": %d\n}\n", within,
                cells);
    return 0;
}

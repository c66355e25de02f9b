// Benchmark of a model of gaits and styles (issue 24): for every gait and style, the stride period
// and the path speed of the generated motion (400 steps under that command alone, the first 100
// left out, placed by the model's default travel) against the training clips of that cell. Path
// speed: the root's horizontal distance along its path per second (turning clips count what they
// walk). Prints JSON.
//   ./build/bench/bench_styles MODEL.tdbn DATA_DIR
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "evaluation/style_figures.h"
#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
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
    const std::vector<StyleCell> data = style_cells_of_data(
        m.skeleton, set.value().clips, m.gaits.count(), m.styles.count(), m.step_rate());
    // A figure, or null where there is none (no stride, a ratio of nothing).
    const auto number = [](double v, bool valid, int decimals) {
        return valid && std::isfinite(v)
                   ? nlohmann::json(std::round(v * std::pow(10, decimals)) / std::pow(10, decimals))
                   : nlohmann::json(nullptr);
    };
    nlohmann::json cells = nlohmann::json::array();
    int within = 0;
    for (const StyleCell& d : data) {
        ScriptGenerationOptions o;
        o.commands = style_cell_name(m, d.gait, d.style) + "@0";
        o.steps = 400;
        auto generated = script_generate(m, o, argv[1]);
        if (!generated)
            return std::fprintf(stderr, "bench_styles: %s\n", generated.error().message.c_str()), 1;
        Motion tail = generated.value().motion;
        tail.values = Eigen::MatrixXd(tail.values.rightCols(300));
        const double period = stride_period_steps(m.skeleton, tail),
                     speed = path_speed(m.skeleton, tail, 0);
        // No stride (a body that stands still, or data without one) has no period: null, and not
        // within.
        const bool strides = period > 0 && d.data_stride > 0;
        const double pr = period / d.data_stride, sr = speed / d.data_speed;
        const bool ok = strides && std::fabs(pr - 1) <= 0.15 && std::fabs(sr - 1) <= 0.15;
        within += ok;
        cells.push_back({{"command", o.commands},
                         {"clips", d.clips},
                         {"data_stride_steps", number(d.data_stride, d.data_stride > 0, 1)},
                         {"stride_steps", number(period, period > 0, 1)},
                         {"stride_ratio", number(pr, strides, 2)},
                         {"data_speed_m_s", number(d.data_speed, true, 2)},
                         {"speed_m_s", number(speed, true, 2)},
                         {"speed_ratio", number(sr, d.data_speed > 0, 2)},
                         {"within_15_percent", ok}});
    }
    const nlohmann::json out = {{"model", argv[1]},
                                {"cells", cells},
                                {"cells_within_15_percent", within},
                                {"cell_count", cells.size()}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

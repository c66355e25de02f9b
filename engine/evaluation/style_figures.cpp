#include "evaluation/style_figures.h"

#include <cmath>
#include <limits>

#include "analysis/gait_analysis.h"
#include "features/root_motion.h"
#include "metrics/gait_cycles.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"
#include "synthesis/script_generation.h"

namespace tdbn {
namespace {

constexpr int kCellSteps = 400, kCellSkipped = 100;  // generated per cell; the first left out
constexpr int kTurnSettle = 150, kTurnSteps = 600;
constexpr int kSkippedSteps = 10;  // of each held-out clip, as model_recognition_figures

Confusion confusion_empty(int n) {
    Confusion c;
    c.share.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
    c.steps.assign(static_cast<std::size_t>(n), 0);
    return c;
}

// Adds the steps from `first` on of `read` (per step, -1: none) under the truth `truth`.
void confusion_add(Confusion& c, int truth, const std::vector<int>& read, int first) {
    for (std::size_t s = static_cast<std::size_t>(std::max(first, 0)); s < read.size(); ++s) {
        const int r = read[s];
        if (r < 0 || r >= static_cast<int>(c.share.size())) continue;
        c.share[static_cast<std::size_t>(truth)][static_cast<std::size_t>(r)] += 1;
        ++c.steps[static_cast<std::size_t>(truth)];
    }
}

// Counts to shares, row by row.
void confusion_normalise(Confusion& c) {
    for (std::size_t t = 0; t < c.share.size(); ++t)
        for (double& v : c.share[t])
            v = c.steps[t] ? v / c.steps[t] : std::numeric_limits<double>::quiet_NaN();
}

// The model's analysis of `motion` (on its skeleton at its own rate `fps`).
GaitAnalysis analyse(const GaitModel& m, const Motion& motion) {
    const Motion at_rate = std::abs(motion.fps - m.fps) < 1e-9 * m.fps
                               ? motion
                               : motion_resample(m.skeleton, motion, m.fps);
    return gait_analyse(m, clip_observe_model_motion(m, at_rate));
}

std::string cell_command(const GaitModel& m, const StyleCell& c) {
    return style_cell_name(m, c.gait, c.style) + "@0";
}

}  // namespace

std::string style_cell_name(const GaitModel& m, int gait, int style) {
    return m.gaits.names[static_cast<std::size_t>(gait)] +
           (m.styles.count() ? "+" + m.styles.names[static_cast<std::size_t>(style)] : "");
}

bool style_figures_apply(const GaitConfig& config) {
    return !config.data.styles.empty() || config.turn_input;
}

double path_speed(const Skeleton& s, const Motion& m, int begin) {
    auto root = root_channels_find(s);
    if (!root || m.frame_count() - begin < 2) return 0;
    const int tx = root.value().tx, tz = root.value().tz;
    double path = 0;
    for (int f = begin + 1; f < m.frame_count(); ++f)
        path += std::hypot(m.values(tx, f) - m.values(tx, f - 1),
                           m.values(tz, f) - m.values(tz, f - 1));
    return path * s.metres_per_unit() * m.fps / (m.frame_count() - 1 - begin);
}

std::vector<StyleCell> style_cells_of_data(const Skeleton& s, const ClipSet& training, int gaits,
                                           int styles, double step_rate) {
    std::vector<StyleCell> cells;
    for (int g = 0; g < gaits; ++g)
        for (int k = 0; k < std::max(styles, 1); ++k) {
            StyleCell c;
            c.gait = g, c.style = k;
            int strided = 0;  // clips with a stride (not too short, hips swinging)
            for (int i = 0; i < training.size(); ++i) {
                if (training.gait[static_cast<std::size_t>(i)] != g || training.style_of(i) != k)
                    continue;
                const Motion at_rate =
                    motion_resample(s, training.motions[static_cast<std::size_t>(i)], step_rate);
                if (const double p = stride_period_steps(s, at_rate); p > 0)
                    c.data_stride += p, ++strided;
                c.data_speed += path_speed(s, at_rate, 0);
                ++c.clips;
            }
            if (c.clips == 0) continue;
            c.data_stride = strided ? c.data_stride / strided : -1;
            c.data_speed /= c.clips;
            cells.push_back(c);
        }
    return cells;
}

StyleFigures style_figures(const GaitModel& m, const std::vector<StyleCell>& data_cells,
                           const ClipSet& held_out) {
    StyleFigures out;
    const int styles = std::max(m.styles.count(), 1);
    out.generated_gait = out.heldout_gait = confusion_empty(m.gaits.count());
    out.generated_style = out.heldout_style = confusion_empty(styles);
    for (StyleCell c : data_cells) {
        ScriptGenerationOptions o;
        o.commands = cell_command(m, c);
        o.steps = kCellSteps;
        auto made = script_generate(m, o, "the model");
        if (!made) {  // not finite: the cell is kept (its columns by index), unmeasured
            c.stride = c.speed = c.gait_share = c.style_share =
                std::numeric_limits<double>::quiet_NaN();
            out.cells.push_back(c);
            continue;
        }
        Motion tail = made.value().motion;
        tail.values = Eigen::MatrixXd(tail.values.rightCols(kCellSteps - kCellSkipped));
        c.stride = stride_period_steps(m.skeleton, tail);
        if (!(c.stride > 0)) c.stride = std::numeric_limits<double>::quiet_NaN();  // no strides
        c.speed = path_speed(m.skeleton, tail, 0);
        // Read by the model's analysis on the generator's own frames (not placed).
        const GaitAnalysis a = analyse(m, generate_motion(m, made.value().commands));
        const auto skipped = static_cast<std::size_t>(kCellSkipped);
        const std::vector<int> gait(a.gait.begin() + skipped, a.gait.end()),
            style(a.style.begin() + skipped, a.style.end());
        int right_gait = 0, right_style = 0;
        for (std::size_t s = 0; s < gait.size(); ++s)
            right_gait += gait[s] == c.gait, right_style += style[s] == c.style;
        c.gait_share = static_cast<double>(right_gait) / static_cast<double>(gait.size());
        c.style_share = static_cast<double>(right_style) / static_cast<double>(style.size());
        confusion_add(out.generated_gait, c.gait, gait, 0);
        confusion_add(out.generated_style, c.style, style, 0);
        out.cells.push_back(c);
    }
    for (int i = 0; i < held_out.size(); ++i) {
        const GaitAnalysis a = analyse(m, held_out.motions[static_cast<std::size_t>(i)]);
        confusion_add(out.heldout_gait, held_out.gait[static_cast<std::size_t>(i)], a.gait,
                      kSkippedSteps);
        confusion_add(out.heldout_style, held_out.style_of(i), a.style, kSkippedSteps);
    }
    for (Confusion* c :
         {&out.generated_gait, &out.generated_style, &out.heldout_gait, &out.heldout_style})
        confusion_normalise(*c);
    if (m.config.turn_input && m.layout.has_root_motion())
        if (auto turns = turn_response(m, GaitCommand::single(0), kExperimentTurnRates, kTurnSettle,
                                       kTurnSteps))
            out.turns = std::move(turns).value();
    return out;
}

}  // namespace tdbn

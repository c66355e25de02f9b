#include "evaluation/analysis_figures.h"

#include <cmath>
#include <functional>

#include "analysis/clip_splice.h"
#include "analysis/gait_analysis.h"
#include "mocap/motion_convert.h"

namespace tdbn {
namespace {

constexpr int kSkippedSteps = 10;

// Labels per model step (-1: none) of a clip at the data's rate.
using Labeller = std::function<std::vector<int>(const Motion&)>;

RecognitionFigures figures(const ClipSet& held_out, int frame_step, const Labeller& label) {
    RecognitionFigures out;
    if (held_out.size() == 0) return out;
    int right = 0, counted = 0;
    for (int i = 0; i < held_out.size(); ++i) {
        const std::vector<int> labels = label(held_out.motions[static_cast<std::size_t>(i)]);
        for (std::size_t s = kSkippedSteps; s < labels.size(); ++s)
            if (labels[s] >= 0)
                right += labels[s] == held_out.gait[static_cast<std::size_t>(i)], ++counted;
    }
    out.accuracy = counted ? static_cast<double>(right) / counted : std::nan("");
    double sum = 0, worst = 0;
    for (int a = 0; a < held_out.size(); ++a)
        for (int b = 0; b < held_out.size(); ++b) {
            const int to = held_out.gait[static_cast<std::size_t>(b)];
            if (held_out.gait[static_cast<std::size_t>(a)] == to) continue;
            const Motion& first = held_out.motions[static_cast<std::size_t>(a)];
            const int join = first.frame_count() / 2;
            const int delay = switch_detection_delay(
                label(motion_splice(first, join, held_out.motions[static_cast<std::size_t>(b)])),
                splice_step(join, frame_step), to);
            ++out.splices;
            if (delay == kSwitchNotDetected) {
                ++out.missed;
                continue;
            }
            sum += std::abs(delay);
            worst = std::max(worst, static_cast<double>(std::abs(delay)));
        }
    if (out.splices > out.missed)
        out.delay_mean = sum / (out.splices - out.missed), out.delay_max = worst;
    return out;
}

}  // namespace

RecognitionFigures model_recognition_figures(const GaitModel& model, const ClipSet& held_out) {
    return figures(held_out, model.network.top.frame_step, [&](const Motion& m) {
        return gait_analyse(model, clip_observe_model_motion(model, m)).gait;
    });
}

RecognitionFigures centroid_recognition_figures(const GaitRecogniser& recogniser,
                                                const Skeleton& skeleton, const ClipSet& held_out,
                                                double step_rate) {
    const int frame_step =
        held_out.size() > 0
            ? static_cast<int>(std::lround(held_out.motions.front().fps / step_rate))
            : 1;
    return figures(held_out, frame_step, [&](const Motion& m) {
        return gait_recognise(recogniser, motion_resample(skeleton, m, step_rate));
    });
}

}  // namespace tdbn

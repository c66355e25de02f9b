#include "evaluation/model_recogniser.h"

#include <algorithm>

#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"

namespace tdbn {
namespace {

// Steps 100..399 of the model holding one gait: past the start from the seed.
Motion steady_gait(const GaitModel& m, int gait) {
    const Motion all = generate_motion(m, std::vector<GaitCommand>(400, GaitCommand::single(gait)));
    Motion tail;
    tail.fps = all.fps;
    tail.values = all.values.rightCols(300);
    return tail;
}

}  // namespace

Result<ModelRecogniser> model_recogniser_fit(const GaitModel& m, const std::string& data_dir) {
    std::vector<std::vector<Motion>> per_gait(static_cast<std::size_t>(m.gaits.count()));
    ModelRecogniser out;
    if (!data_dir.empty())
        if (auto set = training_set_load(data_dir, m.config);
            set && set.value().skeleton.channel_count() == m.skeleton.channel_count()) {
            const ClipSet& clips = set.value().clips;
            for (int i = 0; i < clips.size(); ++i)
                per_gait[static_cast<std::size_t>(clips.gait[static_cast<std::size_t>(i)])]
                    .push_back(motion_resample(set.value().skeleton,
                                               clips.motions[static_cast<std::size_t>(i)],
                                               m.step_rate()));
            out.source = "fitted on the training clips in " + data_dir;
        }
    if (out.source.empty()) {
        for (int g = 0; g < m.gaits.count(); ++g)
            per_gait[static_cast<std::size_t>(g)].push_back(steady_gait(m, g));
        out.source = "fitted on the model's own steady " + m.gaits.listed() +
                     " (its training clips were not found)";
    }
    std::vector<double> periods;
    for (const auto& clips : per_gait) {
        std::vector<double> p;
        for (const Motion& c : clips) p.push_back(stride_period_steps(m.skeleton, c));
        std::sort(p.begin(), p.end());
        periods.push_back(p.empty() ? -1 : p[p.size() / 2]);
    }
    auto r = gait_recogniser_fit(m.skeleton, per_gait, cadence_rules(periods).recogniser_window, {},
                                 m.gaits.names);
    if (!r) return r.error();
    out.recogniser = std::move(r).value();
    return out;
}

}  // namespace tdbn

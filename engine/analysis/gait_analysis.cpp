#include "analysis/gait_analysis.h"

#include <cmath>
#include <limits>

#include "analysis/switching_filter.h"

namespace tdbn {

std::vector<double> GaitAnalysis::gait_shares() const {
    std::vector<double> share(static_cast<std::size_t>(posterior.rows()), 0.0);
    int n = 0;
    for (int g : gait)
        if (g >= 0) share[static_cast<std::size_t>(g)] += 1, ++n;
    for (double& s : share) s /= std::max(n, 1);
    return share;
}

double GaitAnalysis::mean_prediction_error() const {
    double sum = 0;
    int n = 0;
    for (double e : prediction_error)
        if (std::isfinite(e)) sum += e, ++n;
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

Status gait_analysis_options_validate(const GaitAnalysisOptions& o) {
    if (o.rollout_steps < 1 || o.rollout_steps > 1000)
        return Error{"--rollout: the rollout length must be 1 to 1000 steps"};
    if (!(o.switch_probability >= 0 && o.switch_probability < 1))
        return Error{"--switch-probability: must be in [0, 1)"};
    if (!(o.evidence_scale > 0) || !std::isfinite(o.evidence_scale))
        return Error{"--evidence-scale: must be a positive number"};
    return Ok{};
}

double gait_analysis_cost(int steps, int gaits, const GaitAnalysisOptions& o) {
    return static_cast<double>(steps) * gaits * o.rollout_steps;
}

GaitAnalysis gait_analyse(const GaitModel& m, const ObservedClip& clip,
                          const GaitAnalysisOptions& o) {
    const int gaits = m.gaits.count();
    Mat controls(gaits - 1, gaits);
    Vec u(gaits - 1);
    for (int g = 0; g < gaits; ++g) {
        gait_command_controls(GaitCommand::single(g), gaits, u);
        controls.col(g) = u;
    }
    GaitAnalysis a;
    a.step_rate = clip.step_rate;
    a.first_step = m.network.top.history;
    a.latency_steps = o.rollout_steps - 1;
    a.evidence = gait_evidence(m.network.top, clip.hidden, controls,
                               m.config.generation.temperature, o.rollout_steps);
    a.posterior =
        switching_filter(-o.evidence_scale * a.evidence.rollout_error, o.switch_probability);
    const int steps = clip.steps();
    a.gait.assign(static_cast<std::size_t>(steps), -1);
    a.prediction_error.assign(static_cast<std::size_t>(steps),
                              std::numeric_limits<double>::quiet_NaN());
    for (int s = a.first_step; s < steps; ++s) {
        int best = 0;
        a.posterior.col(s).maxCoeff(&best);
        a.gait[static_cast<std::size_t>(s)] = best;
        a.prediction_error[static_cast<std::size_t>(s)] = a.evidence.one_step_error(best, s);
        if (s > a.first_step && best != a.gait[static_cast<std::size_t>(s - 1)])
            a.switches.push_back({s, a.gait[static_cast<std::size_t>(s - 1)], best});
    }
    return a;
}

double gait_analysis_accuracy(const GaitAnalysis& a, const std::vector<int>& truth, int begin) {
    int right = 0, n = 0;
    for (int s = std::max(begin, a.first_step); s < a.steps() && s < static_cast<int>(truth.size());
         ++s) {
        if (truth[static_cast<std::size_t>(s)] < 0) continue;
        ++n;
        right += a.gait[static_cast<std::size_t>(s)] == truth[static_cast<std::size_t>(s)];
    }
    return n ? static_cast<double>(right) / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tdbn

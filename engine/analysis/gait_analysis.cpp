#include "analysis/gait_analysis.h"

#include <cmath>
#include <limits>

#include "analysis/switching_filter.h"

namespace tdbn {

namespace {

std::vector<double> shares(const std::vector<int>& label, Eigen::Index count) {
    std::vector<double> share(static_cast<std::size_t>(count), 0.0);
    int n = 0;
    for (int g : label)
        if (g >= 0) share[static_cast<std::size_t>(g)] += 1, ++n;
    for (double& s : share) s /= std::max(n, 1);
    return share;
}

double accuracy(const std::vector<int>& label, const std::vector<int>& truth, int begin) {
    int right = 0, n = 0;
    for (std::size_t s = static_cast<std::size_t>(std::max(begin, 0));
         s < label.size() && s < truth.size(); ++s) {
        if (truth[s] < 0 || label[s] < 0) continue;
        ++n;
        right += label[s] == truth[s];
    }
    return n ? static_cast<double>(right) / n : std::numeric_limits<double>::quiet_NaN();
}

// Where `label` changes, from step `first` on.
std::vector<GaitSwitch> changes(const std::vector<int>& label, int first) {
    std::vector<GaitSwitch> out;
    for (int s = first + 1; s < static_cast<int>(label.size()); ++s) {
        const int from = label[static_cast<std::size_t>(s - 1)],
                  to = label[static_cast<std::size_t>(s)];
        if (from >= 0 && to != from) out.push_back({s, from, to});
    }
    return out;
}

}  // namespace

std::vector<double> GaitAnalysis::gait_shares() const { return shares(gait, posterior.rows()); }

std::vector<double> GaitAnalysis::style_shares() const {
    return style_posterior.rows() ? shares(style, style_posterior.rows()) : std::vector<double>{};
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

double gait_analysis_cost(int steps, int hypotheses, const GaitAnalysisOptions& o) {
    return static_cast<double>(steps) * hypotheses * o.rollout_steps;
}

int gait_analysis_hypotheses(const GaitModel& m) {
    return m.gaits.count() * std::max(m.styles.count(), 1);
}

Mat clip_turn_controls(const GaitModel& m, const ObservedClip& clip) {
    if (clip.turn_rate.empty()) return {};
    Mat out(m.control_count(), static_cast<Eigen::Index>(clip.turn_rate.size()));
    Vec u(m.control_count());
    GaitCommand turn;  // no weight on any gait or style: the turn's channel alone
    for (std::size_t s = 0; s < clip.turn_rate.size(); ++s) {
        turn.turn_rate = clip.turn_rate[s];
        m.command_controls(turn, u);
        out.col(static_cast<Eigen::Index>(s)) = u;
    }
    return out;
}

GaitAnalysis gait_analyse(const GaitModel& m, const ObservedClip& clip,
                          const GaitAnalysisOptions& o) {
    const int gaits = m.gaits.count(), styles = std::max(m.styles.count(), 1);
    const int hypotheses = gaits * styles;
    Mat controls(m.control_count(), hypotheses);
    Vec u(m.control_count());
    for (int h = 0; h < hypotheses; ++h) {
        m.command_controls(GaitCommand::single(h / styles, h % styles), u);
        controls.col(h) = u;
    }
    GaitAnalysis a;
    a.step_rate = clip.step_rate;
    a.first_step = m.network.top.history;
    a.latency_steps = o.rollout_steps - 1;
    a.evidence =
        gait_evidence(m.network.top, clip.hidden, controls, m.config.generation.temperature,
                      o.rollout_steps, clip_turn_controls(m, clip));
    const Eigen::MatrixXd joint =
        switching_filter(-o.evidence_scale * a.evidence.rollout_error, o.switch_probability);
    const int steps = clip.steps();
    a.posterior = Eigen::MatrixXd::Zero(gaits, steps);
    a.style_posterior = Eigen::MatrixXd::Zero(m.styles.count(), steps);
    for (int h = 0; h < hypotheses; ++h) {
        a.posterior.row(h / styles) += joint.row(h);
        if (m.styles.count() > 0) a.style_posterior.row(h % styles) += joint.row(h);
    }
    a.gait.assign(static_cast<std::size_t>(steps), -1);
    a.style.assign(static_cast<std::size_t>(steps), -1);
    a.prediction_error.assign(static_cast<std::size_t>(steps),
                              std::numeric_limits<double>::quiet_NaN());
    for (int s = a.first_step; s < steps; ++s) {
        int gait = 0, style = 0;
        a.posterior.col(s).maxCoeff(&gait);
        if (m.styles.count() > 0) a.style_posterior.col(s).maxCoeff(&style);
        a.gait[static_cast<std::size_t>(s)] = gait;
        a.style[static_cast<std::size_t>(s)] = style;
        a.prediction_error[static_cast<std::size_t>(s)] =
            a.evidence.one_step_error(gait * styles + style, s);
    }
    a.switches = changes(a.gait, a.first_step);
    if (m.styles.count() > 0) a.style_switches = changes(a.style, a.first_step);
    return a;
}

double gait_analysis_accuracy(const GaitAnalysis& a, const std::vector<int>& truth, int begin) {
    return accuracy(a.gait, truth, std::max(begin, a.first_step));
}

double style_analysis_accuracy(const GaitAnalysis& a, const std::vector<int>& truth, int begin) {
    return accuracy(a.style, truth, std::max(begin, a.first_step));
}

}  // namespace tdbn

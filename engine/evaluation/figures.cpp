#include "evaluation/figures.h"

namespace tdbn {
namespace {

const RunResult* first_run(const ExperimentResults& r, Variant v) {
    for (const RunResult& run : r.runs)
        if (run.variant == v && !run.root_motion) return &run;
    return nullptr;
}

// Mean over the RBMs of one per-epoch figure.
std::vector<double> rbm_mean(const RunResult& run, double EpochStats::*field) {
    std::vector<double> out(run.curves.rbm.empty() ? 0 : run.curves.rbm.front().size(), 0.0);
    for (const auto& part : run.curves.rbm)
        for (std::size_t e = 0; e < out.size() && e < part.size(); ++e)
            out[e] += part[e].*field / static_cast<double>(run.curves.rbm.size());
    return out;
}

std::vector<double> top_curve(const RunResult& run, double EpochStats::*field) {
    std::vector<double> out;
    for (const auto& s : run.curves.top) out.push_back(s.*field);
    return out;
}

std::vector<double> iota(std::size_t n, double start = 0) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = start + static_cast<double>(i);
    return x;
}

// Two charts side by side, one series per variant from `curve`.
FigureData training_figure(const ExperimentResults& r, const std::string& file,
                           const std::string& caption, ChartData left, ChartData right,
                           std::vector<double> (*left_curve)(const RunResult&),
                           std::vector<double> (*right_curve)(const RunResult&)) {
    for (int i = 0; i < 4; ++i)
        if (const RunResult* run = first_run(r, kAllVariants[i])) {
            const auto a = left_curve(*run), b = right_curve(*run);
            left.series.push_back({variant_label(kAllVariants[i]), i, iota(a.size()), a});
            right.series.push_back({variant_label(kAllVariants[i]), i, iota(b.size()), b});
        }
    left.x = 0, left.y = 0, left.width = 700, left.height = 560;
    right.x = 700, right.y = 0, right.width = 700, right.height = 560;
    return {file, caption, 1400, 560, "", {left, right}};
}

FigureData transition_figure(const ExperimentResults& r, const std::string& channel) {
    const int c = r.skeleton.find_channel(channel);
    ChartData chart{channel + " around the " + r.gaits.names[0] + "-to-" + r.gaits.names[1] +
                        " command at step 100 (seed 1)",
                    "model step",
                    channel + " (degrees)",
                    {},
                    {100.0},
                    false,
                    0,
                    0,
                    1000,
                    560};
    for (int i = 0; i < 4 && c >= 0; ++i)
        if (const RunResult* run = first_run(r, kAllVariants[i])) {
            std::vector<double> x, y;
            for (int t = 50; t < 200 && t < run->forward_motion.frame_count(); ++t) {
                x.push_back(t);
                y.push_back(run->forward_motion.values(c, t));
            }
            chart.series.push_back({variant_label(kAllVariants[i]), i, x, y});
        }
    return {"fig8_rhand_rz_transition.png",
            "Figure 8, " + channel + " around the " + r.gaits.names[0] + "-to-" + r.gaits.names[1] +
                " command",
            1000,
            560,
            "",
            {chart}};
}

FigureData channels_figure(const ExperimentResults& r, int i) {
    const RunResult* run = first_run(r, kAllVariants[i]);
    FigureData f{std::string("channels_") + variant_name(kAllVariants[i]) + ".png",
                 std::string("The 11 channels, ") + variant_label(kAllVariants[i]),
                 1500,
                 1150,
                 std::string("Variant ") + variant_label(kAllVariants[i]) +
                     ", seed 1: " + r.forward_name() + " test, " + r.gaits.names[1] +
                     " commanded over steps 100-199 (dashed lines)",
                 {}};
    const auto channels = table1_channels(r.skeleton);
    for (std::size_t k = 0; k < channels.size() && run; ++k) {
        const int c = r.skeleton.find_channel(channels[k]);
        std::vector<double> y;
        for (int t = 0; t < run->forward_motion.frame_count() && c >= 0; ++t)
            y.push_back(run->forward_motion.values(c, t));
        f.charts.push_back({channels[k],
                            "model step",
                            "degrees",
                            {{channels[k], i, iota(y.size()), y}},
                            {100.0, 200.0},
                            false,
                            static_cast<int>(k % 3) * 500,
                            30 + static_cast<int>(k / 3) * 280,
                            500,
                            280});
    }
    return f;
}

}  // namespace

std::vector<FigureData> experiment_figures(const ExperimentResults& r) {
    std::vector<FigureData> out;
    out.push_back(training_figure(
        r, "fig6_rbm_training.png",
        "Figure 6, layer-1 training (free energy: mean over frames and over the RBMs of the "
        "Gaussian-Bernoulli free energy at the "
        "epoch's temperature; reconstruction: mean-field v -> p(h|v) -> E[v|h])",
        {"Layer 1 RBMs: mean free energy F(v) per frame (mean of the RBMs, seed 1)",
         "epoch",
         "free energy",
         {},
         {},
         false,
         0,
         0,
         0,
         0},
        {"Layer 1 RBMs: reconstruction MSE per DOF, v -> p(h|v) -> E[v|h]",
         "epoch",
         "MSE (normalised units)",
         {},
         {},
         false,
         0,
         0,
         0,
         0},
        [](const RunResult& x) { return rbm_mean(x, &EpochStats::free_energy); },
        [](const RunResult& x) { return rbm_mean(x, &EpochStats::recon_error); }));
    out.push_back(training_figure(
        r, "fig7_top_layer_training.png",
        "Figure 7, temporal-layer training (energy of the clamped configuration; one-step "
        "prediction error, log scale)",
        {"Temporal layer: mean energy of the clamped configuration, -(b+Ax)'v - y'W'v",
         "epoch",
         "energy",
         {},
         {},
         false,
         0,
         0,
         0,
         0},
        {"Temporal layer: one-step prediction MSE per unit (training windows)",
         "epoch",
         "MSE",
         {},
         {},
         true,
         0,
         0,
         0,
         0},
        [](const RunResult& x) { return top_curve(x, &EpochStats::free_energy); },
        [](const RunResult& x) { return top_curve(x, &EpochStats::recon_error); }));
    // The right wrist's last channel (CMU rhand.RZ).
    const int wrist = r.skeleton.rig().joint(Role::kRightWrist);
    const bool has_wrist = wrist >= 0 && r.skeleton.joint_channel_count(wrist) > 0;
    out.push_back(transition_figure(
        r, has_wrist ? r.skeleton.channel_label(r.skeleton.channel_begin(wrist + 1) - 1) : ""));
    for (int i = 0; i < 4; ++i)
        if (first_run(r, kAllVariants[i])) out.push_back(channels_figure(r, i));
    return out;
}

}  // namespace tdbn

// Writes the experiment's report: report.md with the paper's tables side by side, every number
// as CSV and JSON, and the figures as PNG (readable alone: title, axes, units, legend).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "experiment.h"
#include "report/line_chart.h"

namespace tdbn::cli {
namespace {

using report::Canvas;
using report::chart_draw;
using report::LineChart;
using report::Series;

constexpr Variant kVariants[] = {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS};
const char* kVariantLabel[] = {"original", "R", "S", "R+S"};

// The paper's Table 1 (method.md section 9), columns original / R / S / R+S; last row the mean.
constexpr double kPaperTable1[12][4] = {
    {0.00597, 0.00797, 0.00866, 0.02491}, {0.01175, 0.01406, 0.01342, 0.01455}, {0.00925, 0.01273, 0.01264, 0.01371},
    {0.00264, 0.04546, 0.00413, 0.00437}, {0.01289, 0.04685, 0.01786, 0.02942}, {0.00441, 0.04024, 0.00518, 0.03373},
    {0.01045, 0.04051, 0.01318, 0.06286}, {0.06138, 0.07779, 0.07644, 0.07626}, {0.03010, 0.03804, 0.03368, 0.04423},
    {0.06288, 0.07421, 0.07306, 0.08200}, {0.02548, 0.03183, 0.03139, 0.02947}, {0.02313, 0.04217, 0.02809, 0.03906}};
constexpr double kPaperTime[3][4] = {{39.696, 40.076, 40.962, 40.941}, {89.983, 88.443, 88.041, 90.45}, {129.679, 128.519, 129.003, 131.391}};
constexpr double kPaperMemory[3][4] = {{119.4, 114.1, 94.3, 116.4}, {81.2, 79.1, 60.8, 78.6}, {200.6, 193.2, 155.0, 195.1}};

struct Stat {
    double mean = 0, sd = 0;
    int n = 0;
};
// Mean and sample SD of `get` over the items of `items`.
template <class T, class F>
Stat stat_over(const std::vector<T>& items, F get) {
    std::vector<double> xs;
    for (const T& item : items) xs.push_back(get(item));
    Stat s;
    s.n = static_cast<int>(xs.size());
    for (double x : xs) s.mean += x / s.n;
    if (s.n > 1) {
        double q = 0;
        for (double x : xs) q += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(q / (s.n - 1));
    }
    return s;
}

template <class F>
Stat stat_of(const ExperimentResults& r, Variant v, F get) {
    std::vector<RunResult const*> runs;
    for (const RunResult& run : r.runs)
        if (run.variant == v) runs.push_back(&run);
    return stat_over(runs, [&get](const RunResult* run) { return get(*run); });
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}
std::string pm(const Stat& s, const char* f = "%.5f") { return fmt(f, s.mean) + " ± " + fmt(f, s.sd); }

const RunResult* first_run(const ExperimentResults& r, Variant v) {
    for (const RunResult& run : r.runs)
        if (run.variant == v) return &run;
    return nullptr;
}

// Mean over the RBMs of one per-epoch figure.
std::vector<double> rbm_mean(const RunResult& run, double EpochStats::*field) {
    std::vector<double> out(run.curves.rbm.empty() ? 0 : run.curves.rbm.front().size(), 0.0);
    for (const auto& part : run.curves.rbm)
        for (std::size_t e = 0; e < out.size() && e < part.size(); ++e) out[e] += part[e].*field / run.curves.rbm.size();
    return out;
}

std::vector<double> iota_d(std::size_t n, double start = 0) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = start + static_cast<double>(i);
    return x;
}

// Figure 5 comes from the viewer's offscreen renderer, run as a separate program (the command
// line links no GL). Returns "" on success, else why not.
std::string contact_sheet(const ExperimentResults& r, const std::string& dir) {
    namespace fs = std::filesystem;
    std::string viewer = r.options.viewer;
    if (viewer.empty()) {
        std::error_code ec;
        const fs::path self = fs::read_symlink("/proc/self/exe", ec).parent_path();
        for (const fs::path& candidate : {self / "../viewer/tdbn-viewer", self / "tdbn-viewer"})
            if (!ec && fs::exists(candidate)) viewer = candidate.lexically_normal().string();
    }
    if (viewer.empty()) return "tdbn-viewer was not found beside tdbn (build it, or pass --viewer)";
    std::vector<std::string> args{viewer, "--contact-sheet", dir + "/fig5_contact_sheet.png"};
    for (Variant v : kVariants) {
        const std::string model = dir + "/models/" + variant_name(v) + "_seed1.tdbn";
        if (!fs::exists(model)) return model + " is missing";
        args.insert(args.end(), {"--model", model});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const auto code = child_run([&] {
        ::execv(argv[0], argv.data());
        return 127;
    });
    if (!code || code.value() != 0) return viewer + " failed (" + (code ? "see its message above" : code.error().message) + ")";
    return "";
}

Status write_figures(const ExperimentResults& r, const std::string& dir) {
    // Figure 6: RBM free energy and reconstruction error per epoch.
    {
        Canvas cv(1400, 560);
        LineChart fe{"Layer 1 RBMs: mean free energy F(v) per frame (mean of the 5 RBMs, seed 1)", "epoch", "free energy", {}, {}, false};
        LineChart re{"Layer 1 RBMs: reconstruction MSE per DOF, v -> p(h|v) -> E[v|h]", "epoch", "MSE (normalised units)", {}, {}, false};
        for (int i = 0; i < 4; ++i)
            if (const RunResult* run = first_run(r, kVariants[i])) {
                const auto f = rbm_mean(*run, &EpochStats::free_energy), e = rbm_mean(*run, &EpochStats::recon_error);
                fe.series.push_back({kVariantLabel[i], report::variant_colour(i), iota_d(f.size()), f});
                re.series.push_back({kVariantLabel[i], report::variant_colour(i), iota_d(e.size()), e});
            }
        chart_draw(cv, fe, 0, 0, 700, 560);
        chart_draw(cv, re, 700, 0, 700, 560);
        if (auto st = cv.write_png(dir + "/fig6_rbm_training.png"); !st) return st;
    }
    // Figure 7: top layer energy and one-step prediction error.
    {
        Canvas cv(1400, 560);
        LineChart fe{"Temporal layer: mean energy of the clamped configuration, -(b+Ax)'v - y'W'v", "epoch", "energy", {}, {}, false};
        LineChart re{"Temporal layer: one-step prediction MSE per unit (training windows)", "epoch", "MSE", {}, {}, true};
        for (int i = 0; i < 4; ++i)
            if (const RunResult* run = first_run(r, kVariants[i])) {
                std::vector<double> f, e;
                for (const auto& s : run->curves.top) {
                    f.push_back(s.free_energy);
                    e.push_back(s.recon_error);
                }
                fe.series.push_back({kVariantLabel[i], report::variant_colour(i), iota_d(f.size()), f});
                re.series.push_back({kVariantLabel[i], report::variant_colour(i), iota_d(e.size()), e});
            }
        chart_draw(cv, fe, 0, 0, 700, 560);
        chart_draw(cv, re, 700, 0, 700, 560);
        if (auto st = cv.write_png(dir + "/fig7_top_layer_training.png"); !st) return st;
    }
    // Figure 8: rhand RZ around the walk-to-run switch.
    const int rhand_rz = r.skeleton.find_channel("rhand", Channel::kRz);
    {
        Canvas cv(1000, 560);
        LineChart c{"rhand RZ around the walk-to-run command at step 100 (seed 1)", "model step (40 Hz)", "rhand RZ (degrees)", {}, {100.0}, false};
        for (int i = 0; i < 4; ++i)
            if (const RunResult* run = first_run(r, kVariants[i])) {
                std::vector<double> x, y;
                for (int t = 50; t < 200; ++t) {
                    x.push_back(t);
                    y.push_back(run->wrw_motion.values(rhand_rz, t));
                }
                c.series.push_back({kVariantLabel[i], report::variant_colour(i), x, y});
            }
        chart_draw(cv, c, 0, 0, 1000, 560);
        if (auto st = cv.write_png(dir + "/fig8_rhand_rz_transition.png"); !st) return st;
    }
    // The 11 Table 1 channels over the walk-run-walk test, one figure per variant.
    const auto channels = table1_channels();
    for (int i = 0; i < 4; ++i) {
        const RunResult* run = first_run(r, kVariants[i]);
        if (!run) continue;
        Canvas cv(1500, 1150);
        cv.text(12, 8, std::string("Variant ") + kVariantLabel[i] + ", seed 1: walk-run-walk test, run commanded over steps 100-199 (dashed lines)", {20, 20, 20});
        for (std::size_t k = 0; k < channels.size(); ++k) {
            const auto dot = channels[k].find('.');
            const int c = r.skeleton.find_channel(channels[k].substr(0, dot), channels[k].substr(dot + 1) == "RX" ? Channel::kRx
                                                                             : channels[k].substr(dot + 1) == "RY" ? Channel::kRy
                                                                                                                   : Channel::kRz);
            std::vector<double> y;
            for (int t = 0; t < run->wrw_motion.frame_count(); ++t) y.push_back(run->wrw_motion.values(c, t));
            LineChart ch{channels[k], "model step (40 Hz)",
                         "degrees", {{channels[k], report::variant_colour(i), iota_d(y.size()), y}}, {100.0, 200.0}, false};
            chart_draw(cv, ch, static_cast<int>(k % 3) * 500, 30 + static_cast<int>(k / 3) * 280, 500, 280);
        }
        if (auto st = cv.write_png(dir + "/channels_" + variant_name(kVariants[i]) + ".png"); !st) return st;
    }
    return Ok{};
}

std::string curves_csv(const RunResult& run) {
    std::ostringstream out;
    out.precision(9);
    out << "layer,unit,epoch,temperature,free_energy,recon_error,sparsity,regulariser,objective,seconds\n";
    auto row = [&](int layer, int unit, const EpochStats& s) {
        out << layer << ',' << unit << ',' << s.epoch << ',' << s.temperature << ',' << s.free_energy << ',' << s.recon_error
            << ',' << s.sparsity << ',' << s.regulariser << ',' << s.objective << ',' << s.seconds << '\n';
    };
    for (std::size_t p = 0; p < run.curves.rbm.size(); ++p)
        for (const auto& s : run.curves.rbm[p]) row(1, static_cast<int>(p), s);
    for (const auto& s : run.curves.top) row(2, 0, s);
    return out.str();
}

}  // namespace

Status experiment_write_report(const ExperimentResults& r) {
    namespace fs = std::filesystem;
    const std::string& dir = r.options.out;
    std::error_code ec;
    fs::create_directories(dir + "/curves", ec);
    const auto channels = table1_channels();
    std::ostringstream md;
    md << "# TDBN experiment: the paper's evaluation, " << r.options.seeds << " seeds per variant\n\n";
    md << "Command: `tdbn experiment --data " << r.options.data << " --seeds " << r.options.seeds << " --threads "
       << r.options.threads << " --out " << dir << "`; reference configuration (`configs/paper.json` values); "
       << std::thread::hardware_concurrency() << " hardware threads; whole run " << fmt("%.1f", r.total_seconds)
       << " s. Seeds 1.." << r.options.seeds << " give the spread (mean ± sample SD over seeds).\n\n";

    md << "## Table 1: smoothness of the walk-run-walk test (300 steps, run commanded over steps 100-199)\n\n";
    md << "**Definition A** (the paper's quantity): SD over the 300 steps of the step-to-step change of the angle, "
          "radians. Smaller is smoother.\n\n";
    md << "| channel | training data | paper original | ours original | paper R | ours R | paper S | ours S | paper R+S | ours R+S |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k <= channels.size(); ++k) {
        const bool mean_row = k == channels.size();
        md << "| " << (mean_row ? "**mean**" : channels[k]) << " | "
           << fmt("%.5f", mean_row ? r.data_smoothness.mean_step_change_sd : r.data_smoothness.step_change_sd[k]) << " |";
        for (int i = 0; i < 4; ++i) {
            const Stat s = stat_of(r, kVariants[i], [&](const RunResult& run) {
                return mean_row ? run.wrw.mean_step_change_sd : run.wrw.step_change_sd[k];
            });
            md << ' ' << fmt("%.5f", kPaperTable1[k][i]) << " | " << pm(s) << " (" << fmt("%+.0f%%", 100 * (s.mean / kPaperTable1[k][i] - 1)) << ") |";
        }
        md << '\n';
    }
    md << "\nPercentages: ours against the paper's value. Training data: the same quantity over each training file at 40 Hz, "
          "mean over the files; captured motion is far rougher than generated motion, whose mean-field steps smooth it.\n\n";
    md << "Seeds that reproduce the paper's column of their variant (mean within 15%, every channel within 50%):";
    for (int i = 0; i < 4; ++i) {
        int good = 0, n = 0, mean_out = 0;
        std::vector<int> out(channels.size(), 0);
        for (const RunResult& run : r.runs) {
            if (run.variant != kVariants[i]) continue;
            ++n;
            bool ok = std::abs(run.wrw.mean_step_change_sd / kPaperTable1[channels.size()][i] - 1) <= 0.15;
            mean_out += !ok;
            for (std::size_t k = 0; k < channels.size(); ++k)
                if (std::abs(run.wrw.step_change_sd[k] / kPaperTable1[k][i] - 1) > 0.5) ++out[k], ok = false;
            good += ok;
        }
        md << ' ' << kVariantLabel[i] << ' ' << good << " of " << n;
        std::string misses = mean_out ? "mean out in " + std::to_string(mean_out) : "";
        for (std::size_t k = 0; k < channels.size(); ++k)
            if (out[k]) misses += (misses.empty() ? "" : ", ") + channels[k] + " out in " + std::to_string(out[k]);
        md << (misses.empty() ? "" : " (" + misses + ")") << (i < 3 ? ";" : ".\n\n");
    }
    md << "**Definition B**: SD of the angle itself over the 300 steps, radians (not the paper's quantity; given "
          "because \"SD of the bone trajectory\" can be read this way).\n\n";
    md << "| channel | training data | original | R | S | R+S |\n|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k <= channels.size(); ++k) {
        const bool mean_row = k == channels.size();
        md << "| " << (mean_row ? "**mean**" : channels[k]) << " | "
           << fmt("%.4f", mean_row ? r.data_smoothness.mean_angle_sd : r.data_smoothness.angle_sd[k]) << " |";
        for (int i = 0; i < 4; ++i)
            md << ' ' << pm(stat_of(r, kVariants[i], [&](const RunResult& run) { return mean_row ? run.wrw.mean_angle_sd : run.wrw.angle_sd[k]; }), "%.4f") << " |";
        md << '\n';
    }
    md << "\nMirror test (run-walk-run), definition A, mean of the 11 channels:";
    for (int i = 0; i < 4; ++i)
        md << ' ' << kVariantLabel[i] << ' ' << pm(stat_of(r, kVariants[i], [](const RunResult& run) { return run.rwr.mean_step_change_sd; })) << (i < 3 ? ";" : ".\n\n");
    md << "Differences from the original variant (definition A mean; difference of means against the larger SD over seeds):\n\n";
    const Stat base = stat_of(r, Variant::kOriginal, [](const RunResult& run) { return run.wrw.mean_step_change_sd; });
    for (int i = 1; i < 4; ++i) {
        const Stat s = stat_of(r, kVariants[i], [](const RunResult& run) { return run.wrw.mean_step_change_sd; });
        const double diff = s.mean - base.mean, spread = std::max(s.sd, base.sd);
        md << "- " << kVariantLabel[i] << ": " << fmt("%+.5f", diff) << " (spread " << fmt("%.5f", spread) << "): "
           << (std::abs(diff) > 2 * spread ? "larger than twice the spread" : "within twice the spread over seeds") << "\n";
    }

    md << "\n## Responsiveness: steps from a command until the recogniser names the commanded gait for 10 steps in a row\n\n";
    md << "Recogniser: nearest centroid on the mean absolute step-to-step change of the femur, tibia and foot RX angles over "
          "the last " << kGaitRecogniserWindow << " steps (one running stride), fitted on the training files at 40 Hz; "
          "the count includes filling that window. -1: never recognised.\n\n";
    md << "| variant | walk-run-walk: walk→run | walk-run-walk: run→walk | run-walk-run: run→walk | run-walk-run: walk→run |\n|---|---|---|---|---|\n";
    for (int i = 0; i < 4; ++i) {
        md << "| " << kVariantLabel[i] << " | " << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.resp_walk_to_run; }), "%.1f") << " | "
           << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.resp_run_to_walk; }), "%.1f") << " | "
           << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.resp_rwr_run_to_walk; }), "%.1f") << " | "
           << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.resp_rwr_walk_to_run; }), "%.1f") << " |\n";
    }

    md << "\n## Stability: " << r.options.stability_steps << " steps, the command alternating every " << r.options.stability_period << " steps\n\n";
    md << "Amplitude of every lfoot/rfoot RX stride (cut at the femur RX peaks of the same leg) against the training data's mean ("
       << fmt("%.1f", r.data_cycle_amplitude) << " degrees). Settled strides begin at least one walking stride (45 steps) after a "
          "command change; the criterion \"neither dies out nor explodes\" (0.5x-1.5x) is read on them. All strides include the "
          "transitional ones, where a model may hesitate for a stride as it changes gait.\n\n";
    md << "| variant | settled: smallest | settled: largest | seeds with every settled stride within | all: smallest | all: largest | all: within 0.5x-1.5x |\n"
          "|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < 4; ++i) {
        int good = 0, n = 0;
        for (const RunResult& x : r.runs)
            if (x.variant == kVariants[i]) {
                ++n;
                good += x.stability.settled_min >= 0.5 && x.stability.settled_max <= 1.5;
            }
        const auto of = [&](auto f, const char* format) { return pm(stat_of(r, kVariants[i], f), format); };
        md << "| " << kVariantLabel[i] << " | " << of([](const RunResult& x) { return x.stability.settled_min; }, "%.2fx") << " | "
           << of([](const RunResult& x) { return x.stability.settled_max; }, "%.2fx") << " | " << good << " of " << n << " | "
           << of([](const RunResult& x) { return x.stability.min; }, "%.2fx") << " | "
           << of([](const RunResult& x) { return x.stability.max; }, "%.2fx") << " | "
           << of([](const RunResult& x) { return 100 * x.stability.within; }, "%.1f%%") << " |\n";
    }

    md << "\n## Foot skating\n\nMean horizontal speed of the toes while in contact (within 3 cm of the lowest height each toe reaches), "
          "m/s, on the walk-run-walk test. The reference model drops root translation and walks in place, so its planted foot moves "
          "back at its walking speed; compare it with the training data walking in place. The data with its root motion shows "
          "what remains when the body travels.\n\n| | toe speed in contact, m/s | contact share |\n|---|---|---|\n";
    md << "| training data, with root motion | " << fmt("%.3f", r.data_skating.speed) << " | " << fmt("%.0f%%", 100 * r.data_skating.contact_fraction) << " |\n";
    md << "| training data, in place | " << fmt("%.3f", r.data_skating_in_place.speed) << " | " << fmt("%.0f%%", 100 * r.data_skating_in_place.contact_fraction) << " |\n";
    for (int i = 0; i < 4; ++i)
        md << "| " << kVariantLabel[i] << " (in place) | " << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.skating.speed; }), "%.3f")
           << " | " << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return 100 * x.skating.contact_fraction; }), "%.0f%%") << " |\n";
    if (!r.root_runs.empty()) {
        const auto rm = [&r](auto f, const char* format) { return pm(stat_over(r.root_runs, f), format); };
        md << "\n## Root motion (extension, not in the paper)\n\nThe original variant trained with the root-motion channels of method.md "
              "section 2 (ground-plane velocity in the heading frame, heading rate, height; central differences over one model step), "
              "which the generator integrates, so the character travels (`\"features\": {\"root_motion\": true}`, "
           << r.root_runs.size() << " seeds). Walk-run-walk test; speeds are the net ground speed over steps 50-100 and 250-299 (walk) "
              "and 150-200 (run); the data's over each training file.\n\n| | walk speed, m/s | run speed, m/s | foot skating, m/s | contact share |\n|---|---|---|---|---|\n";
        md << "| training data | " << fmt("%.2f", r.data_walk_speed) << " | " << fmt("%.2f", r.data_run_speed) << " | "
           << fmt("%.3f", r.data_skating.speed) << " | " << fmt("%.0f%%", 100 * r.data_skating.contact_fraction) << " |\n";
        md << "| original + root motion | " << rm([](const RootMotionRun& x) { return x.walk_speed; }, "%.2f") << " | "
           << rm([](const RootMotionRun& x) { return x.run_speed; }, "%.2f") << " | "
           << rm([](const RootMotionRun& x) { return x.skating.speed; }, "%.3f") << " | "
           << rm([](const RootMotionRun& x) { return 100 * x.skating.contact_fraction; }, "%.0f%%") << " |\n\n";
        md << "With root motion: Table 1 mean (definition A) " << rm([](const RootMotionRun& x) { return x.smoothness_mean; }, "%.5f")
           << "; responsiveness walk→run " << rm([](const RootMotionRun& x) { return static_cast<double>(x.resp_walk_to_run); }, "%.1f")
           << " and run→walk " << rm([](const RootMotionRun& x) { return static_cast<double>(x.resp_run_to_walk); }, "%.1f")
           << " steps; heading turned over the 300 steps " << rm([](const RootMotionRun& x) { return x.heading_drift; }, "%.1f")
           << " degrees (the training walks and runs go straight).\n";
    }
    md << "\n## Held-out one-step prediction error\n\nTop-layer prediction MSE per unit at the generation temperature on "
       << static_cast<int>(r.data_heldout_frames) << " frames of files not used in training (walks 35_06-35_13, run 35_23).\n\n| variant | MSE |\n|---|---|\n";
    for (int i = 0; i < 4; ++i)
        md << "| " << kVariantLabel[i] << " | " << pm(stat_of(r, kVariants[i], [](const RunResult& x) { return x.heldout_error; })) << " |\n";

    md << "\n## Tables 2 and 3: cost of training\n\nWall time per stage with " << r.options.threads
       << " threads on this machine; peak resident memory of the training process (each run in its own process) at the end of "
          "layer 1 and at the end (the paper: 8-thread i7-3770, its Table 2 and 3 values). The child process is forked from the "
          "experiment, so its resident memory includes the loaded data (about 6 MB) and what the parent held at that moment; "
          "`bench_training` measures a lone training process.\n\n";
    md << "| stage | ours original | paper | ours R | paper | ours S | paper | ours R+S | paper |\n|---|---|---|---|---|---|---|---|---|\n";
    const char* stages[] = {"layer 1 (RBMs), s", "layer 2 (temporal), s", "total, s"};
    for (int k = 0; k < 3; ++k) {
        md << "| " << stages[k] << " |";
        for (int i = 0; i < 4; ++i)
            md << ' ' << pm(stat_of(r, kVariants[i], [k](const RunResult& x) { return k == 0 ? x.layer1_seconds : k == 1 ? x.layer2_seconds : x.layer1_seconds + x.layer2_seconds; }), "%.2f")
               << " | " << fmt("%.1f", kPaperTime[k][i]) << " |";
        md << '\n';
    }
    const char* mem_stages[] = {"peak RSS through layer 1, MB", "growth during layer 2, MB", "peak RSS, MB"};
    for (int k = 0; k < 3; ++k) {
        md << "| " << mem_stages[k] << " |";
        for (int i = 0; i < 4; ++i)
            md << ' ' << pm(stat_of(r, kVariants[i], [k](const RunResult& x) { return k == 0 ? x.rss_layer1_mb : k == 1 ? x.rss_peak_mb - x.rss_layer1_mb : x.rss_peak_mb; }), "%.1f")
               << " | " << fmt("%.1f", kPaperMemory[k][i]) << " |";
        md << '\n';
    }

    md << "\n## Figures\n\n";
    const std::string sheet = contact_sheet(r, dir);
    if (sheet.empty())
        md << "Figure 5, snapshots across the transitions: ![Figure 5](fig5_contact_sheet.png)\n\n"
              "(seed 1 of each variant, drawn by `tdbn-viewer --contact-sheet`; walk-run-walk with the commands at steps 100 and 200)\n\n";
    else
        md << "Figure 5 (the contact sheet) was not drawn: " << sheet << ".\n\n";
    md << "Figure 6, layer-1 training (free energy: mean over frames and over the five RBMs of the Gaussian-Bernoulli free energy at the epoch's temperature; "
          "reconstruction: mean-field v -> p(h|v) -> E[v|h]):\n\n![Figure 6](fig6_rbm_training.png)\n\n";
    md << "Figure 7, temporal-layer training (energy of the clamped configuration; one-step prediction error, log scale):\n\n![Figure 7](fig7_top_layer_training.png)\n\n";
    md << "Figure 8, rhand RZ around the walk-to-run command:\n\n![Figure 8](fig8_rhand_rz_transition.png)\n\n";
    for (int i = 0; i < 4; ++i)
        md << "The 11 channels, " << kVariantLabel[i] << ":\n\n![" << kVariantLabel[i] << "](channels_" << variant_name(kVariants[i]) << ".png)\n\n";
    md << "Every number is also in `summary.json`, `runs.csv`, `table1.csv` and `curves/`.\n";

    // Machine-readable copies.
    std::ostringstream runs_csv, t1;
    runs_csv << "variant,seed,layer1_s,layer2_s,rss_layer1_mb,rss_peak_mb,smooth_wrw,smooth_rwr,angle_sd_wrw,resp_wrw_walk_to_run,resp_wrw_run_to_walk,resp_rwr_run_to_walk,resp_rwr_walk_to_run,cycle_min,cycle_max,cycles_within,settled_cycle_min,settled_cycle_max,settled_cycles_within,heldout_mse\n";
    t1 << "variant,seed,channel,step_change_sd_rad,angle_sd_rad\n";
    nlohmann::json summary = nlohmann::json::array();
    for (const RunResult& x : r.runs) {
        runs_csv << variant_name(x.variant) << ',' << x.seed << ',' << x.layer1_seconds << ',' << x.layer2_seconds << ',' << x.rss_layer1_mb
                 << ',' << x.rss_peak_mb << ',' << x.wrw.mean_step_change_sd << ',' << x.rwr.mean_step_change_sd << ',' << x.wrw.mean_angle_sd
                 << ',' << x.resp_walk_to_run << ',' << x.resp_run_to_walk << ',' << x.resp_rwr_run_to_walk << ',' << x.resp_rwr_walk_to_run
                 << ',' << x.stability.min << ',' << x.stability.max << ',' << x.stability.within << ',' << x.stability.settled_min << ','
                 << x.stability.settled_max << ',' << x.stability.settled_within << ',' << x.heldout_error << '\n';
        for (std::size_t k = 0; k < channels.size(); ++k)
            t1 << variant_name(x.variant) << ',' << x.seed << ',' << channels[k] << ',' << x.wrw.step_change_sd[k] << ',' << x.wrw.angle_sd[k] << '\n';
        summary.push_back({{"variant", variant_name(x.variant)}, {"seed", x.seed}, {"layer1_seconds", x.layer1_seconds},
                           {"layer2_seconds", x.layer2_seconds}, {"rss_layer1_mb", x.rss_layer1_mb}, {"rss_peak_mb", x.rss_peak_mb},
                           {"smoothness_wrw", x.wrw.step_change_sd}, {"smoothness_wrw_mean", x.wrw.mean_step_change_sd},
                           {"smoothness_rwr_mean", x.rwr.mean_step_change_sd}, {"angle_sd_wrw", x.wrw.angle_sd},
                           {"responsiveness", {x.resp_walk_to_run, x.resp_run_to_walk, x.resp_rwr_run_to_walk, x.resp_rwr_walk_to_run}},
                           {"cycle_ratio_min", x.stability.min}, {"cycle_ratio_max", x.stability.max},
                           {"cycles_within", x.stability.within}, {"settled_cycle_ratio_min", x.stability.settled_min},
                           {"settled_cycle_ratio_max", x.stability.settled_max}, {"settled_cycles_within", x.stability.settled_within},
                           {"foot_skating_m_s", x.skating.speed}, {"foot_contact_share", x.skating.contact_fraction},
                           {"heldout_mse", x.heldout_error}});
        if (auto st = file_write_atomic(dir + "/curves/" + variant_name(x.variant) + "_seed" + std::to_string(x.seed) + ".csv", curves_csv(x)); !st)
            return st;
    }
    nlohmann::json top{{"channels", channels}, {"seeds", r.options.seeds}, {"threads", r.options.threads},
                       {"total_seconds", r.total_seconds}, {"data_cycle_amplitude_deg", r.data_cycle_amplitude},
                       {"data_smoothness", r.data_smoothness.step_change_sd}, {"data_smoothness_mean", r.data_smoothness.mean_step_change_sd},
                       {"data_foot_skating_m_s", r.data_skating.speed}, {"data_in_place_foot_skating_m_s", r.data_skating_in_place.speed}, {"runs", summary}};
    if (!r.root_runs.empty()) {
        nlohmann::json rm = nlohmann::json::array();
        for (const RootMotionRun& x : r.root_runs)
            rm.push_back({{"seed", x.seed}, {"walk_speed_m_s", x.walk_speed}, {"run_speed_m_s", x.run_speed},
                          {"foot_skating_m_s", x.skating.speed}, {"foot_contact_share", x.skating.contact_fraction},
                          {"smoothness_wrw_mean", x.smoothness_mean}, {"heading_drift_deg", x.heading_drift},
                          {"responsiveness", {x.resp_walk_to_run, x.resp_run_to_walk}}});
        top["root_motion"] = {{"data_walk_speed_m_s", r.data_walk_speed}, {"data_run_speed_m_s", r.data_run_speed}, {"runs", rm}};
    }
    if (auto st = file_write_atomic(dir + "/summary.json", top.dump(2)); !st) return st;
    if (auto st = file_write_atomic(dir + "/runs.csv", runs_csv.str()); !st) return st;
    if (auto st = file_write_atomic(dir + "/table1.csv", t1.str()); !st) return st;
    if (auto st = write_figures(r, dir); !st) return st;
    return file_write_atomic(dir + "/report.md", md.str());
}

}  // namespace tdbn::cli

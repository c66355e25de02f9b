#include "evaluation/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "analysis/gait_analysis.h"
#include "core/atomic_file.h"
#include "evaluation/metric_table.h"

namespace tdbn {
namespace {

// The paper's Table 1 (method.md section 9), columns original / R / S / R+S; last row the mean.
constexpr double kPaperTable1[12][4] = {
    {0.00597, 0.00797, 0.00866, 0.02491}, {0.01175, 0.01406, 0.01342, 0.01455},
    {0.00925, 0.01273, 0.01264, 0.01371}, {0.00264, 0.04546, 0.00413, 0.00437},
    {0.01289, 0.04685, 0.01786, 0.02942}, {0.00441, 0.04024, 0.00518, 0.03373},
    {0.01045, 0.04051, 0.01318, 0.06286}, {0.06138, 0.07779, 0.07644, 0.07626},
    {0.03010, 0.03804, 0.03368, 0.04423}, {0.06288, 0.07421, 0.07306, 0.08200},
    {0.02548, 0.03183, 0.03139, 0.02947}, {0.02313, 0.04217, 0.02809, 0.03906}};
constexpr double kPaperTime[3][4] = {{39.696, 40.076, 40.962, 40.941},
                                     {89.983, 88.443, 88.041, 90.45},
                                     {129.679, 128.519, 129.003, 131.391}};
constexpr double kPaperMemory[3][4] = {
    {119.4, 114.1, 94.3, 116.4}, {81.2, 79.1, 60.8, 78.6}, {200.6, 193.2, 155.0, 195.1}};

std::string fmt(const char* f, double v) {
    if (!std::isfinite(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}
std::string pm(const Stat& s, const char* f = "%.5f") {
    if (s.n == 0) return "n/a";
    return fmt(f, s.mean) + " ± " + fmt(f, s.sd);
}

// Everything a section needs.
struct Ctx {
    const ExperimentResults& r;
    std::vector<RunMetric> metrics;
    bool paper;  // the data is the paper's: its figures apply

    Stat stat(const std::string& key, Variant v, bool root_motion = false) const {
        return metric_stat(r, run_metric(metrics, key), v, root_motion);
    }
    // A figure of the runs of `v` that is not a column (per channel, per epoch...).
    template <class F>
    Stat stat_of(Variant v, F get) const {
        std::vector<double> values;
        for (const RunResult& run : r.runs)
            if (run.variant == v && !run.root_motion) values.push_back(get(run));
        return stat_over(values);
    }
    bool has_root_motion() const {
        for (const RunResult& run : r.runs)
            if (run.root_motion) return true;
        return false;
    }
};

std::string list_files(const std::vector<std::string>& files) {
    std::string out;
    for (std::size_t i = 0; i < files.size(); ++i) out += (i ? ", " : "") + files[i];
    return out.empty() ? "none" : out;
}

void header(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    md << "# TDBN experiment: the paper's evaluation, " << r.options.seeds
       << (r.options.seeds == 1 ? " seed" : " seeds") << " per variant\n\n";
    md << "Command: `" << r.options.command_line << "`; " << std::thread::hardware_concurrency()
       << " hardware threads; whole run " << fmt("%.1f", r.total_seconds) << " s. Seeds 1.."
       << r.options.seeds << " give the spread (mean ± sample SD over seeds).\n\n";
    md << "Configuration: "
       << (r.options.config_source.empty()
               ? "the built-in reference values (equal to configs/paper.json)"
               : "`" + r.options.config_source + "`")
       << " with the command line's data options, if any,"
       << (c.paper
               ? "; the data is the paper's (CMU subject 35, its reference split)"
               : "; the data is not the paper's, so the paper's figures are not shown beside ours")
       << ". The whole configuration it ran with is in `config.json` and below.\n\n";
    md << "Data: `" << r.options.data << "`, skeleton " << r.config.data.skeleton << " ("
       << r.skeleton.joint_count() << " joints), " << r.gaits.count() << " gaits ("
       << r.gaits.listed() << "), seed clip " << r.config.data.seed_clip_or_default() << ".\n\n";
    md << "| gait | training clips | held out | stride (steps at "
       << fmt("%g", r.config.data.fps / r.config.model.frame_step)
       << " Hz) | speed, m/s |\n|---|---|---|---|---|\n";
    for (int g = 0; g < r.gaits.count(); ++g) {
        const GaitClips& clips = r.config.data.gaits[static_cast<std::size_t>(g)];
        md << "| " << clips.name << " | " << list_files(clips.clips) << " | "
           << list_files(clips.held_out) << " | "
           << fmt("%.1f", r.data.stride_period[static_cast<std::size_t>(g)]) << " | "
           << fmt("%.2f", r.data.speed[static_cast<std::size_t>(g)]) << " |\n";
    }
    md << "\nRules from the data's cadence: the recogniser's window is "
       << r.data.rules.recogniser_window
       << " steps (1.05 strides of the fastest gait), strides count as settled "
       << r.data.rules.settle_steps
       << " steps (one stride of the slowest gait) after a command change, and strides are cut at "
          "hip flexion peaks (femur RX on CMU skeletons) at least "
       << r.data.rules.min_stride_steps << " steps apart.\n\n";
    for (const std::string& w : r.warnings) md << "**Warning:** " << w << "\n\n";
}

void table1_paper_column_check(std::ostringstream& md, const Ctx& c) {
    const auto channels = table1_channels(c.r.skeleton);
    md << "Seeds that reproduce the paper's column of their variant (mean within 15%, every "
          "channel within 50%):";
    for (int i = 0; i < 4; ++i) {
        int good = 0, n = 0, mean_out = 0;
        std::vector<int> out(channels.size(), 0);
        for (const RunResult& run : c.r.runs) {
            if (run.variant != kAllVariants[i] || run.root_motion) continue;
            ++n;
            bool ok = std::abs(run.forward.mean_step_change_sd / kPaperTable1[channels.size()][i] -
                               1) <= 0.15;
            mean_out += !ok;
            for (std::size_t k = 0; k < channels.size(); ++k)
                if (std::abs(run.forward.step_change_sd[k] / kPaperTable1[k][i] - 1) > 0.5)
                    ++out[k], ok = false;
            good += ok;
        }
        md << ' ' << variant_label(kAllVariants[i]) << ' ' << good << " of " << n;
        std::string misses = mean_out ? "mean out in " + std::to_string(mean_out) : "";
        for (std::size_t k = 0; k < channels.size(); ++k)
            if (out[k])
                misses += (misses.empty() ? "" : ", ") + channels[k] + " out in " +
                          std::to_string(out[k]);
        md << (misses.empty() ? "" : " (" + misses + ")") << (i < 3 ? ";" : ".\n\n");
    }
}

void table1(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    const auto channels = table1_channels(r.skeleton);
    const std::string& b = r.gaits.names[1];
    md << "## Table 1: smoothness of the " << r.forward_name() << " test (300 steps, " << b
       << " commanded over steps 100-199)\n\n";
    md << "**Definition A** (the paper's quantity): SD over the 300 steps of the step-to-step "
          "change of the angle, radians. "
          "Smaller is smoother.\n\n";
    md << "| channel | training data |";
    for (int i = 0; i < 4; ++i)
        md << (c.paper ? std::string(" paper ") + variant_label(kAllVariants[i]) + " |" : "")
           << " ours " << variant_label(kAllVariants[i]) << " |";
    md << "\n|---|---|" << (c.paper ? "---|---|---|---|---|---|---|---|\n" : "---|---|---|---|\n");
    for (std::size_t k = 0; k <= channels.size(); ++k) {
        const bool mean_row = k == channels.size();
        md << "| " << (mean_row ? "**mean**" : channels[k]) << " | "
           << fmt("%.5f", mean_row ? r.data.smoothness.mean_step_change_sd
                                   : r.data.smoothness.step_change_sd[k])
           << " |";
        for (int i = 0; i < 4; ++i) {
            const Stat s = c.stat_of(kAllVariants[i], [&](const RunResult& run) {
                return mean_row ? run.forward.mean_step_change_sd : run.forward.step_change_sd[k];
            });
            if (c.paper) md << ' ' << fmt("%.5f", kPaperTable1[k][i]) << " |";
            md << ' ' << pm(s)
               << (c.paper ? " (" + fmt("%+.0f%%", 100 * (s.mean / kPaperTable1[k][i] - 1)) + ")"
                           : "")
               << " |";
        }
        md << '\n';
    }
    md << "\n"
       << (c.paper ? "Percentages: ours against the paper's value. " : "")
       << "Training data: the same quantity over each training clip at the model's rate, mean over "
          "the clips; captured motion is far "
          "rougher than generated motion, whose mean-field steps smooth it.\n\n";
    if (c.paper) table1_paper_column_check(md, c);
    md << "**Definition B**: SD of the angle itself over the 300 steps, radians (not the paper's "
          "quantity; given because \"SD of the "
          "bone trajectory\" can be read this way).\n\n";
    md << "| channel | training data | original | R | S | R+S |\n|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k <= channels.size(); ++k) {
        const bool mean_row = k == channels.size();
        md << "| " << (mean_row ? "**mean**" : channels[k]) << " | "
           << fmt("%.4f",
                  mean_row ? r.data.smoothness.mean_angle_sd : r.data.smoothness.angle_sd[k])
           << " |";
        for (int i = 0; i < 4; ++i)
            md << ' '
               << pm(c.stat_of(kAllVariants[i],
                               [&](const RunResult& run) {
                                   return mean_row ? run.forward.mean_angle_sd
                                                   : run.forward.angle_sd[k];
                               }),
                     "%.4f")
               << " |";
        md << '\n';
    }
    md << "\nMirror test (" << r.mirror_name() << "), definition A, mean of the 11 channels:";
    for (int i = 0; i < 4; ++i)
        md << ' ' << variant_label(kAllVariants[i]) << ' '
           << pm(c.stat("smoothness_" + r.mirror_name() + "_mean", kAllVariants[i]))
           << (i < 3 ? ";" : ".\n\n");
    md << "Differences from the original variant (definition A mean; difference of means against "
          "the larger SD over seeds):\n\n";
    const std::string mean_key = "smoothness_" + r.forward_name() + "_mean";
    const Stat base = c.stat(mean_key, Variant::kOriginal);
    for (int i = 1; i < 4; ++i) {
        const Stat s = c.stat(mean_key, kAllVariants[i]);
        const double diff = s.mean - base.mean, spread = std::max(s.sd, base.sd);
        md << "- " << variant_label(kAllVariants[i]) << ": " << fmt("%+.5f", diff) << " (spread "
           << fmt("%.5f", spread) << "): "
           << (std::abs(diff) > 2 * spread ? "larger than twice the spread"
                                           : "within twice the spread over seeds")
           << "\n";
    }
}

void responsiveness(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    if (r.runs.empty()) return;
    const std::vector<Transition>& ts = r.runs.front().transitions;
    md << "\n## Responsiveness: steps from a command until the recogniser names the commanded gait "
          "for 10 steps in a row\n\n";
    md << "Recogniser: nearest centroid, one class per gait, on the mean absolute step-to-step "
          "change of the hip, knee and ankle flexion angles (femur, tibia and foot RX on CMU "
          "skeletons) over the last "
       << r.data.rules.recogniser_window
       << " steps, fitted on the training clips at the model's rate; the count includes filling "
          "that "
          "window. Runs where the gait was never recognised are left out of the mean (n/a: in "
          "none).\n\n| variant |";
    for (const Transition& t : ts)
        md << ' ' << t.test << ": " << r.gaits.names[static_cast<std::size_t>(t.from)] << "→"
           << r.gaits.names[static_cast<std::size_t>(t.to)] << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < ts.size(); ++k) md << "---|";
    md << '\n';
    for (int i = 0; i < 4; ++i) {
        md << "| " << variant_label(kAllVariants[i]) << " |";
        for (const Transition& t : ts) {
            const std::string key = "steps_" + r.gaits.names[static_cast<std::size_t>(t.from)] +
                                    "_to_" + r.gaits.names[static_cast<std::size_t>(t.to)] +
                                    "_in_" + t.test;
            const Stat s = c.stat(key, kAllVariants[i]);
            md << ' ' << pm(s, "%.1f")
               << (s.n < r.options.seeds
                       ? " (" + std::to_string(s.n) + " of " + std::to_string(r.options.seeds) + ")"
                       : "")
               << " |";
        }
        md << '\n';
    }
}

void stability(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    md << "\n## Stability: " << r.options.stability_steps << " steps, the command cycling through "
       << r.gaits.listed() << " every " << r.options.stability_period << " steps\n\n";
    md << "Amplitude of every stride of each ankle's flexion angle (cut at the flexion peaks of "
          "the "
          "hip of the same leg) "
          "against the training data's mean ("
       << fmt("%.1f", r.data.cycle_amplitude)
       << " degrees). Settled strides begin at least one stride of the slowest gait ("
       << r.data.rules.settle_steps
       << " steps) after a command change; the criterion \"neither dies out nor explodes\" "
          "(0.5x-1.5x) is "
          "read on them. All strides include the transitional ones, where a model may hesitate for "
          "a stride as it changes gait.\n\n";
    md << "| variant | settled: smallest | settled: largest | seeds with every settled stride "
          "within | all: smallest | all: largest | all: within 0.5x-1.5x |\n"
          "|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < 4; ++i) {
        int good = 0, n = 0;
        for (const RunResult& x : r.runs)
            if (x.variant == kAllVariants[i] && !x.root_motion) {
                ++n;
                good += x.stability.settled_min >= 0.5 && x.stability.settled_max <= 1.5;
            }
        const Stat within = c.stat("cycles_within", kAllVariants[i]);
        md << "| " << variant_label(kAllVariants[i]) << " | "
           << pm(c.stat("settled_cycle_min", kAllVariants[i]), "%.2fx") << " | "
           << pm(c.stat("settled_cycle_max", kAllVariants[i]), "%.2fx") << " | " << good << " of "
           << n << " | " << pm(c.stat("cycle_min", kAllVariants[i]), "%.2fx") << " | "
           << pm(c.stat("cycle_max", kAllVariants[i]), "%.2fx") << " | "
           << fmt("%.1f%%", 100 * within.mean) << " ± " << fmt("%.1f%%", 100 * within.sd) << " |\n";
    }
}

// The stride period of each gait held alone against the data's (the cadence the model keeps).
void cadence(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    md << "\n## Cadence: stride period per gait\n\nEach gait commanded alone for 360 steps from "
          "the seed; the stride period (autocorrelation of the hips' flexion) over the last 300, "
          "in steps at "
       << fmt("%g", r.config.data.fps / r.config.model.frame_step)
       << " Hz, against the training clips' median (ratio in "
       << "brackets).\n\n| variant |";
    for (const std::string& g : r.gaits.names) md << " " << g << " |";
    md << "\n|---|";
    for (std::size_t g = 0; g < r.gaits.names.size(); ++g) md << "---|";
    md << "\n| training data |";
    for (double p : r.data.stride_period) md << " " << fmt("%.1f", p) << " |";
    md << "\n";
    for (int i = 0; i < 4; ++i) {
        md << "| " << variant_label(kAllVariants[i]) << " |";
        for (std::size_t g = 0; g < r.gaits.names.size(); ++g) {
            const Stat s = c.stat("stride_period_" + r.gaits.names[g] + "_steps", kAllVariants[i]);
            md << " " << pm(s, "%.1f") << " (" << fmt("%.2fx", s.mean / r.data.stride_period[g])
               << ") |";
        }
        md << "\n";
    }
}

void foot_skating(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    md << "\n## Foot skating\n\nMean horizontal speed of the toes while in contact (within 3 cm of "
          "the lowest height each toe reaches), "
          "m/s, on the "
       << r.forward_name()
       << " test. The reference model drops root translation and walks in place, so its planted "
          "foot moves back at its walking speed; compare it with the training data in place. The "
          "data with its root motion shows "
          "what remains when the body travels.\n\n| | toe speed in contact, m/s | contact share "
          "|\n|---|---|---|\n";
    md << "| training data, with root motion | " << fmt("%.3f", r.data.skating.speed) << " | "
       << fmt("%.0f%%", 100 * r.data.skating.contact_fraction) << " |\n";
    md << "| training data, in place | " << fmt("%.3f", r.data.skating_in_place.speed) << " | "
       << fmt("%.0f%%", 100 * r.data.skating_in_place.contact_fraction) << " |\n";
    for (int i = 0; i < 4; ++i) {
        const Stat share = c.stat("foot_contact_share", kAllVariants[i]);
        md << "| " << variant_label(kAllVariants[i]) << " (in place) | "
           << pm(c.stat("foot_skating_m_s", kAllVariants[i]), "%.3f") << " | "
           << fmt("%.0f%%", 100 * share.mean) << " ± " << fmt("%.0f%%", 100 * share.sd) << " |\n";
    }
}

void root_motion(std::ostringstream& md, const Ctx& c) {
    if (!c.has_root_motion()) return;
    const ExperimentResults& r = c.r;
    const std::string& a = r.gaits.names[0];
    const std::string& b = r.gaits.names[1];
    const auto rm = [&](const std::string& key, const char* format) {
        return pm(c.stat(key, Variant::kOriginal, true), format);
    };
    const Stat share = c.stat("foot_contact_share", Variant::kOriginal, true);
    int seeds = 0;
    for (const RunResult& x : r.runs) seeds += x.root_motion;
    md << "\n## Root motion (extension, not in the paper)\n\nThe original variant trained with the "
          "root-motion channels of method.md "
          "section 2 (ground-plane velocity in the heading frame, heading rate, height; central "
          "differences over one model step), "
          "which the generator integrates, so the character travels (`\"features\": "
          "{\"root_motion\": true}`, "
       << seeds << " seeds). " << r.forward_name()
       << " test; speeds are the net ground speed over steps 50-100 and 250-299 (" << a
       << ") and 150-200 (" << b << "); the data's over each training clip.\n\n| | " << a
       << " speed, m/s | " << b
       << " speed, m/s | foot skating, m/s | contact share |\n|---|---|---|---|---|\n";
    md << "| training data | " << fmt("%.2f", r.data.speed[0]) << " | "
       << fmt("%.2f", r.data.speed[1]) << " | " << fmt("%.3f", r.data.skating.speed) << " | "
       << fmt("%.0f%%", 100 * r.data.skating.contact_fraction) << " |\n";
    md << "| original + root motion | " << rm("speed_" + a + "_m_s", "%.2f") << " | "
       << rm("speed_" + b + "_m_s", "%.2f") << " | " << rm("foot_skating_m_s", "%.3f") << " | "
       << fmt("%.0f%%", 100 * share.mean) << " ± " << fmt("%.0f%%", 100 * share.sd) << " |\n\n";
    md << "With root motion: Table 1 mean (definition A) "
       << rm("smoothness_" + r.forward_name() + "_mean", "%.5f") << "; responsiveness " << a << "→"
       << b << ' ' << rm("steps_" + a + "_to_" + b + "_in_" + r.forward_name(), "%.1f") << " and "
       << b << "→" << a << ' ' << rm("steps_" + b + "_to_" + a + "_in_" + r.forward_name(), "%.1f")
       << " steps; heading turned over the 300 steps " << rm("heading_drift_deg", "%.1f")
       << " degrees (the training clips go straight).\n";
}

void on_the_ground(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    const std::string& a = r.gaits.names[0];
    const std::string& b = r.gaits.names[1];
    md << "\n## On the ground (extension, not in the paper)\n\nThe " << r.forward_name()
       << " test placed on the ground by locomotion (`engine/synthesis/locomotion.h`): in-place "
          "models travel by their planted "
          "feet, the root-motion model by its channels; leg IK holds each planted toe where it "
          "touched down. Same definitions as "
          "above: toe speed in contact, the toe's height above the floor in contact (the toe joint "
          "less its 3 cm clearance over the "
          "sole), net speeds over steps 50-100 and 250-299 ("
       << a << ") and 150-200 (" << b << "). Turn: " << a
       << " for 400 steps with the target heading 90 degrees from step 150; the error of the "
          "travel direction's "
          "turn (last 50 steps against the first 50) from 90 degrees. "
       << (r.config.turn_input
               ? "The models have a learned turn: they are asked the turn towards the heading "
                 "(synthesis/turn_servo.h), the locomotion does not rotate them."
               : "Turning is edited at a bounded rate, not learned.")
       << "\n\n| | toe speed "
          "in contact, m/s | toe median, cm | toe highest, cm | toe lowest, cm | "
       << a << " speed, m/s | " << b
       << " speed, m/s | turn error, deg |\n|---|---|---|---|---|---|---|---|\n";
    md << "| training data | " << fmt("%.3f", r.data.skating.speed) << " | "
       << fmt("%.1f", 100 * r.data.skating.toe_median) << " | "
       << fmt("%.1f", 100 * r.data.skating.toe_highest) << " | "
       << fmt("%.1f", 100 * r.data.skating.toe_lowest) << " | " << fmt("%.2f", r.data.speed[0])
       << " | " << fmt("%.2f", r.data.speed[1]) << " | (goes straight) |\n";
    const auto row = [&](const std::string& label, Variant v, bool root_motion) {
        const auto s = [&](const std::string& key, const char* format) {
            return pm(c.stat(key, v, root_motion), format);
        };
        md << "| " << label << " | " << s("ground_foot_skating_m_s", "%.3f") << " | "
           << s("ground_toe_median_cm", "%.1f") << " | " << s("ground_toe_highest_cm", "%.1f")
           << " | " << s("ground_toe_lowest_cm", "%.1f") << " | "
           << s("ground_speed_" + a + "_m_s", "%.2f") << " | "
           << s("ground_speed_" + b + "_m_s", "%.2f") << " | " << s("turn_error_deg", "%.1f")
           << " |\n";
    };
    for (int i = 0; i < 4; ++i)
        row(std::string(variant_label(kAllVariants[i])) + " (travel by the feet)", kAllVariants[i],
            false);
    if (c.has_root_motion())
        row("original + root motion (travel by the model)", Variant::kOriginal, true);
}

// The share of confusion matrix `c` at [truth][read], or NaN.
double confusion_at(const Confusion& c, std::size_t truth, std::size_t read) {
    return truth < c.share.size() && read < c.share[truth].size() ? c.share[truth][read]
                                                                  : kNotMeasured;
}

// A confusion matrix of the original variant (mean over its seeds): rows the truth, columns
// what the model's analysis reads.
void confusion_table(std::ostringstream& md, const Ctx& c, const char* title,
                     const GaitVocabulary& names, Confusion StyleFigures::*matrix) {
    md << "\n" << title << "\n\n| truth \\ read |";
    for (const std::string& n : names.names) md << ' ' << n << " |";
    md << "\n|---|";
    for (int k = 0; k < names.count(); ++k) md << "---|";
    md << '\n';
    for (std::size_t t = 0; t < names.names.size(); ++t) {
        md << "| " << names.names[t] << " |";
        for (std::size_t k = 0; k < names.names.size(); ++k)
            md << ' '
               << fmt("%.0f%%", 100 * c.stat_of(Variant::kOriginal,
                                                [&](const RunResult& x) {
                                                    return confusion_at(x.styles.*matrix, t, k);
                                                })
                                          .mean)
               << " |";
        md << '\n';
    }
}

void styles_and_turns(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    if (r.data.cells.empty()) return;
    const bool styled = r.styles.count() > 0;
    md << "\n## Gaits" << (styled ? ", styles" : "") << (r.config.turn_input ? " and turns" : "")
       << " (extension, not in the paper)\n\nEach gait" << (styled ? " in each style" : "")
       << " commanded alone for 400 steps, the first 100 left out, placed on the ground by the "
          "model's default travel: its stride period and path speed against the training clips "
          "of that cell, and the share of the steps that the model's own analysis (`tdbn "
          "analyze`) reads as the commanded gait and style. Mean ± SD over seeds.\n\n"
          "| cell | clips | data stride | data m/s |";
    for (int i = 0; i < 4; ++i) md << ' ' << variant_label(kAllVariants[i]) << " stride, m/s |";
    md << " original: gait, style read |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const StyleCell& cell : r.data.cells) {
        const std::string name =
            r.gaits.names[static_cast<std::size_t>(cell.gait)] +
            (styled ? "_" + r.styles.names[static_cast<std::size_t>(cell.style)] : "");
        md << "| " << name << " | " << cell.clips << " | " << fmt("%.1f", cell.data_stride) << " | "
           << fmt("%.2f", cell.data_speed) << " |";
        for (int i = 0; i < 4; ++i)
            md << ' ' << pm(c.stat("cell_" + name + "_stride_steps", kAllVariants[i]), "%.1f")
               << ", " << pm(c.stat("cell_" + name + "_speed_m_s", kAllVariants[i]), "%.2f")
               << " |";
        md << ' '
           << fmt("%.0f%%", 100 * c.stat("cell_" + name + "_gait_share", Variant::kOriginal).mean)
           << ", "
           << fmt("%.0f%%", 100 * c.stat("cell_" + name + "_style_share", Variant::kOriginal).mean)
           << " |\n";
    }
    md << "\nConfusion matrices of the original variant (mean over seeds; rows sum to 100 %). "
          "Held-out: every step after the first 10 of each held-out clip. Generated: the steps "
          "above.\n";
    confusion_table(md, c, "Gait, held-out clips:", r.gaits, &StyleFigures::heldout_gait);
    confusion_table(md, c, "Gait, generated:", r.gaits, &StyleFigures::generated_gait);
    if (styled) {
        confusion_table(md, c, "Style, held-out clips:", r.styles, &StyleFigures::heldout_style);
        confusion_table(md, c, "Style, generated:", r.styles, &StyleFigures::generated_style);
    }
    if (!r.config.turn_input) return;
    const TurnRange& t = r.data.turns;
    md << "\n### Turn response\n\nThe first gait" << (styled ? " in the first style" : "")
       << " asked a steady turn rate for 750 steps; the heading rate generated over the last 600 "
          "(the generator's turn servo feeding the learned input, `engine/synthesis/"
          "turn_servo.h`), and the toe speed in contact on the ground over them. The data's "
       << r.gaits.names[0] << " clips turn at " << fmt("%.0f", t.p05) << ".." << fmt("%.0f", t.p95)
       << " deg/s (5th-95th percentile of the one-second rate; the sharpest "
       << fmt("%.0f", t.largest) << "), and slide their toes at " << fmt("%.3f", t.turning_skating)
       << " m/s over their turning stretches (" << fmt("%.0f%%", 100 * t.turning_share)
       << " of their frames).\n\n| asked, deg/s |";
    for (int i = 0; i < 4; ++i) md << ' ' << variant_label(kAllVariants[i]) << " |";
    md << " original: toe speed, m/s |\n|---|---|---|---|---|---|\n";
    for (double rate : kExperimentTurnRates) {
        const std::string key = "turn_" + std::to_string(static_cast<int>(std::lround(rate)));
        md << "| " << fmt("%.0f", rate) << " |";
        for (int i = 0; i < 4; ++i)
            md << ' ' << pm(c.stat(key + "_achieved_deg_s", kAllVariants[i]), "%.1f") << " |";
        md << ' ' << pm(c.stat(key + "_placed_skating_m_s", Variant::kOriginal), "%.2f") << " |\n";
    }
}

void held_out(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    md << "\n## Held-out one-step prediction error\n\n";
    if (r.data.held_out_clips == 0) {
        md << "None: the data description names no held-out clips.\n";
        return;
    }
    md << "Temporal-layer prediction MSE per unit at the generation temperature on "
       << r.data.held_out_frames << " frames of " << r.data.held_out_clips
       << " clips not used in training (";
    for (int g = 0; g < r.gaits.count(); ++g)
        md << (g ? "; " : "") << r.gaits.names[static_cast<std::size_t>(g)] << ": "
           << list_files(r.config.data.gaits[static_cast<std::size_t>(g)].held_out);
    md << "), each under its own gait's command.\n\n| variant | MSE |\n|---|---|\n";
    for (int i = 0; i < 4; ++i)
        md << "| " << variant_label(kAllVariants[i]) << " | "
           << pm(c.stat("heldout_mse", kAllVariants[i])) << " |\n";
}

void analysis(std::ostringstream& md, const Ctx& c) {
    const ExperimentResults& r = c.r;
    const DataReference& d = r.data;
    const GaitAnalysisOptions o;
    md << "\n## Analysis: the model recognises the gaits of captured clips\n\n";
    if (d.held_out_clips == 0) {
        md << "Recognition: none, the data description names no held-out clips.\n";
    } else {
        md << "The model's own analysis (`tdbn analyze`, engine/analysis/gait_analysis.h): per "
              "model step, the squared error of the "
           << (o.rollout_steps == 1 ? std::string("one-step prediction")
                                    : std::to_string(o.rollout_steps) + "-step mean-field rollout")
           << " from the observed history under each gait's command, as log-evidence (scale "
           << fmt("%g", o.evidence_scale) << ") smoothed by a switching prior (probability "
           << fmt("%g", o.switch_probability)
           << " per step; both chosen leaving training clips out, never on these clips); the "
              "recognised gait is the most probable. "
              "Held-out steps right: after the first 10 steps of each of the "
           << d.held_out_clips
           << " held-out clips. Switch delay: each held-out clip joined at its middle frame to "
              "each held-out clip of "
              "another gait ("
           << d.centroid_recognition.splices
           << " spliced clips), |steps| from the join to the nearest detected switch into the new "
              "gait. Beside it the nearest-centroid recogniser of the responsiveness section, "
              "which names a gait once its "
           << d.rules.recogniser_window << "-step window is full.\n\n";
        md << "| recogniser | held-out steps right | switch delay, mean | switch delay, largest | "
              "splices missed |\n|---|---|---|---|---|\n";
        const RecognitionFigures& n = d.centroid_recognition;
        md << "| nearest centroid | " << fmt("%.1f%%", 100 * n.accuracy) << " | "
           << fmt("%.1f", n.delay_mean) << " | " << fmt("%.0f", n.delay_max) << " | " << n.missed
           << " of " << n.splices << " |\n";
        for (int i = 0; i < 4; ++i) {
            Stat share = c.stat("recognition_heldout_share", kAllVariants[i]);
            share.mean *= 100, share.sd *= 100;
            md << "| model, " << variant_label(kAllVariants[i]) << " | " << pm(share, "%.1f%%")
               << " | " << pm(c.stat("switch_delay_mean_steps", kAllVariants[i]), "%.1f") << " | "
               << pm(c.stat("switch_delay_max_steps", kAllVariants[i]), "%.1f") << " | "
               << pm(c.stat("switches_missed", kAllVariants[i]), "%.1f") << " |\n";
        }
    }
    md << "\nHesitation after a command change: the longest stretch in which a leg stops swinging "
          "(its hip's flexion, femur RX on CMU skeletons, within 10 "
          "degrees over 20 steps; the foot is nearly still through a walk's stance, the thigh "
          "never) in the "
       << r.options.stability_steps
       << "-step stability run, against the longest in any training clip: " << d.hesitation_steps
       << " steps.\n\n| variant | longest still leg, steps |\n|---|---|\n";
    for (int i = 0; i < 4; ++i)
        md << "| " << variant_label(kAllVariants[i]) << " | "
           << pm(c.stat("hesitation_steps", kAllVariants[i]), "%.1f") << " |\n";
}

void cost(std::ostringstream& md, const Ctx& c) {
    md << "\n## Tables 2 and 3: cost of training\n\nWall time per stage with "
       << c.r.options.threads
       << " threads on this machine; peak resident memory of the training process (each run in its "
          "own process) at the end of "
          "layer 1 and at the end"
       << (c.paper ? " (the paper: 8-thread i7-3770, its Table 2 and 3 values)" : "")
       << ". The child process is forked from the experiment, so its resident memory includes the "
          "loaded data and what the parent "
          "held at that moment; `bench_training` measures a lone training process.\n\n| stage |";
    for (int i = 0; i < 4; ++i)
        md << " ours " << variant_label(kAllVariants[i]) << " |" << (c.paper ? " paper |" : "");
    md << "\n|---|" << (c.paper ? "---|---|---|---|---|---|---|---|\n" : "---|---|---|---|\n");
    const char* stages[] = {"layer 1 (RBMs), s",
                            "layer 2 (temporal), s",
                            "total, s",
                            "peak RSS through layer 1, MB",
                            "growth during layer 2, MB",
                            "peak RSS, MB"};
    for (int k = 0; k < 6; ++k) {
        md << "| " << stages[k] << " |";
        for (int i = 0; i < 4; ++i) {
            const Stat s = c.stat_of(kAllVariants[i], [k](const RunResult& x) {
                switch (k) {
                    case 0:
                        return x.layer1_seconds;
                    case 1:
                        return x.layer2_seconds;
                    case 2:
                        return x.layer1_seconds + x.layer2_seconds;
                    case 3:
                        return x.rss_layer1_mb;
                    case 4:
                        return x.rss_peak_mb - x.rss_layer1_mb;
                    default:
                        return x.rss_peak_mb;
                }
            });
            md << ' ' << pm(s, k < 3 ? "%.2f" : "%.1f") << " |";
            if (c.paper)
                md << ' ' << fmt("%.1f", k < 3 ? kPaperTime[k][i] : kPaperMemory[k - 3][i]) << " |";
        }
        md << '\n';
    }
}

void figures(std::ostringstream& md, const std::vector<ReportFigure>& figs) {
    md << "\n## Figures\n\n";
    for (const ReportFigure& f : figs) {
        if (f.missing.empty())
            md << f.caption << ":\n\n![" << f.caption.substr(0, f.caption.find(',')) << "]("
               << f.file << ")\n\n";
        else
            md << f.caption << " (`" << f.file << "`) was not drawn: " << f.missing << ".\n\n";
    }
    md << "Every number is also in `summary.json`, `runs.csv`, `table1.csv` and `curves/`.\n";
}

void configuration(std::ostringstream& md, const Ctx& c) {
    md << "\n## Configuration\n\n```json\n" << gait_config_to_json(c.r.config).dump(2) << "\n```\n";
}

std::string curves_csv(const RunResult& run) {
    std::ostringstream out;
    out.precision(9);
    out << "layer,unit,epoch,temperature,free_energy,recon_error,sparsity,regulariser,objective,"
           "seconds\n";
    auto row = [&](int layer, int unit, const EpochStats& s) {
        out << layer << ',' << unit << ',' << s.epoch << ',' << s.temperature << ','
            << s.free_energy << ',' << s.recon_error << ',' << s.sparsity << ',' << s.regulariser
            << ',' << s.objective << ',' << s.seconds << '\n';
    };
    for (std::size_t p = 0; p < run.curves.rbm.size(); ++p)
        for (const auto& s : run.curves.rbm[p]) row(1, static_cast<int>(p), s);
    for (const auto& s : run.curves.top) row(2, 0, s);
    return out.str();
}

}  // namespace

std::string experiment_report_markdown(const ExperimentResults& r,
                                       const std::vector<ReportFigure>& figs) {
    const Ctx c{r, run_metrics(r), experiment_uses_reference_data(r.config)};
    std::ostringstream md;
    header(md, c);
    table1(md, c);
    responsiveness(md, c);
    stability(md, c);
    cadence(md, c);
    foot_skating(md, c);
    root_motion(md, c);
    on_the_ground(md, c);
    styles_and_turns(md, c);
    held_out(md, c);
    analysis(md, c);
    cost(md, c);
    figures(md, figs);
    configuration(md, c);
    return md.str();
}

Status experiment_write_report(const ExperimentResults& r, const std::vector<ReportFigure>& figs) {
    const std::string& dir = r.options.out;
    std::error_code ec;
    std::filesystem::create_directories(dir + "/curves", ec);
    if (ec) return Error{dir + "/curves: cannot create the folder: " + ec.message()};
    const std::vector<RunMetric> metrics = run_metrics(r);
    for (const RunResult& x : r.runs) {
        const std::string name = std::string(variant_name(x.variant)) +
                                 (x.root_motion ? "_root_motion" : "") + "_seed" +
                                 std::to_string(x.seed);
        if (auto st = file_write_atomic(dir + "/curves/" + name + ".csv", curves_csv(x)); !st)
            return st;
    }
    if (auto st =
            file_write_atomic(dir + "/config.json", gait_config_to_json(r.config).dump(2) + "\n");
        !st)
        return st;
    if (auto st = file_write_atomic(dir + "/summary.json", summary_json(r, metrics).dump(2)); !st)
        return st;
    if (auto st = file_write_atomic(dir + "/runs.csv", runs_csv(r, metrics)); !st) return st;
    if (auto st = file_write_atomic(dir + "/table1.csv", table1_csv(r)); !st) return st;
    return file_write_atomic(dir + "/report.md", experiment_report_markdown(r, figs));
}

}  // namespace tdbn

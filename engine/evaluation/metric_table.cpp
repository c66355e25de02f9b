#include "evaluation/metric_table.h"

#include <cassert>
#include <cmath>
#include <sstream>

namespace tdbn {
namespace {

std::string transition_key(const Transition& t, const GaitVocabulary& v) {
    return "steps_" + v.names[static_cast<std::size_t>(t.from)] + "_to_" +
           v.names[static_cast<std::size_t>(t.to)] + "_in_" + t.test;
}

double measured(int steps) { return steps < 0 ? kNotMeasured : steps; }

// "30", "-60": a turn rate in a column's name.
std::string fmt_rate(double rate) { return std::to_string(static_cast<int>(std::lround(rate))); }

// A number as JSON: null when not measured.
nlohmann::json json_number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// With styles or a learned turn: per cell (gait_style) its generated stride, speed and the
// shares read right; the diagonal of each confusion matrix; the turn response.
void style_metrics(const ExperimentResults& r, std::vector<RunMetric>& m) {
    for (std::size_t k = 0; k < r.data.cells.size(); ++k) {
        const StyleCell& c = r.data.cells[k];
        const std::string cell =
            r.gaits.names[static_cast<std::size_t>(c.gait)] +
            (r.styles.count() ? "_" + r.styles.names[static_cast<std::size_t>(c.style)] : "");
        const auto of = [k](double StyleCell::*field) {
            return [k, field](const RunResult& x) {
                return k < x.styles.cells.size() ? x.styles.cells[k].*field : kNotMeasured;
            };
        };
        m.push_back({"cell_" + cell + "_stride_steps", "steps",
                     "stride period generated under " + cell + " alone (300 steps after 100)",
                     of(&StyleCell::stride)});
        m.push_back({"cell_" + cell + "_speed_m_s", "m/s",
                     "path speed generated under " + cell + ", on the ground",
                     of(&StyleCell::speed)});
        m.push_back({"cell_" + cell + "_gait_share", "share",
                     "of those steps, read as the commanded gait by the model's analysis",
                     of(&StyleCell::gait_share)});
        m.push_back({"cell_" + cell + "_style_share", "share",
                     "of those steps, read as the commanded style", of(&StyleCell::style_share)});
    }
    const auto diagonal = [](Confusion StyleFigures::*matrix) {
        return [matrix](const RunResult& x) {
            const Confusion& c = x.styles.*matrix;
            double right = 0, steps = 0;
            for (std::size_t t = 0; t < c.share.size(); ++t)
                if (c.steps[t] > 0) right += c.share[t][t] * c.steps[t], steps += c.steps[t];
            return steps > 0 ? right / steps : kNotMeasured;
        };
    };
    if (!r.data.cells.empty()) {
        m.push_back({"heldout_gait_share", "share",
                     "held-out steps whose gait the model's analysis reads right (after 10 per "
                     "clip)",
                     diagonal(&StyleFigures::heldout_gait)});
        m.push_back({"generated_gait_share", "share",
                     "generated steps of every cell read as the commanded gait",
                     diagonal(&StyleFigures::generated_gait)});
    }
    if (r.styles.count() > 0) {
        m.push_back({"heldout_style_share", "share",
                     "held-out steps whose style the model's analysis reads right",
                     diagonal(&StyleFigures::heldout_style)});
        m.push_back({"generated_style_share", "share",
                     "generated steps of every cell read as the commanded style",
                     diagonal(&StyleFigures::generated_style)});
    }
    if (!r.config.turn_input) return;
    for (std::size_t k = 0; k < kExperimentTurnRates.size(); ++k) {
        const std::string rate = fmt_rate(kExperimentTurnRates[k]);
        const auto trial = [k](double TurnTrial::*field) {
            return [k, field](const RunResult& x) {
                return k < x.styles.turns.size() ? x.styles.turns[k].*field : kNotMeasured;
            };
        };
        m.push_back({"turn_" + rate + "_achieved_deg_s", "deg/s",
                     "heading rate generated when " + rate +
                         " deg/s is asked (first gait and "
                         "style, 600 steps after 150)",
                     trial(&TurnTrial::achieved)});
        m.push_back({"turn_" + rate + "_placed_skating_m_s", "m/s",
                     "toe speed in contact over those steps, on the ground",
                     trial(&TurnTrial::placed_skating)});
    }
}

}  // namespace

std::vector<RunMetric> run_metrics(const ExperimentResults& r) {
    const std::string fwd = r.forward_name(), mir = r.mirror_name();
    std::vector<RunMetric> m = {
        {"layer1_s", "s", "wall time of layer-1 training (the RBMs)",
         [](const RunResult& x) { return x.layer1_seconds; }},
        {"layer2_s", "s", "wall time of layer-2 training (the temporal layer)",
         [](const RunResult& x) { return x.layer2_seconds; }},
        {"rss_layer1_mb", "MB", "peak resident memory of the training process through layer 1",
         [](const RunResult& x) { return x.rss_layer1_mb; }},
        {"rss_peak_mb", "MB", "peak resident memory of the training process",
         [](const RunResult& x) { return x.rss_peak_mb; }},
        {"smoothness_" + fwd + "_mean", "rad",
         "Table 1 mean, definition A (SD of the per-step change), " + fwd,
         [](const RunResult& x) { return x.forward.mean_step_change_sd; }},
        {"smoothness_" + mir + "_mean", "rad", "Table 1 mean, definition A, " + mir,
         [](const RunResult& x) { return x.mirror.mean_step_change_sd; }},
        {"angle_sd_" + fwd + "_mean", "rad", "Table 1 mean, definition B (SD of the angle), " + fwd,
         [](const RunResult& x) { return x.forward.mean_angle_sd; }},
    };
    if (!r.runs.empty())
        for (std::size_t k = 0; k < r.runs.front().transitions.size(); ++k) {
            const Transition& t = r.runs.front().transitions[k];
            m.push_back({transition_key(t, r.gaits), "steps",
                         "steps from the command at step " + std::to_string(t.at) + " of " +
                             t.test + " until the recogniser names it for 10 steps",
                         [k](const RunResult& x) {
                             return k < x.transitions.size() ? measured(x.transitions[k].steps)
                                                             : kNotMeasured;
                         }});
        }
    const auto in_place = [](auto f) {
        return [f](const RunResult& x) { return x.root_motion ? kNotMeasured : f(x); };
    };
    const std::vector<RunMetric> stability = {
        {"cycle_min", "x", "smallest foot RX stride amplitude over the data's, stability run",
         in_place([](const RunResult& x) { return x.stability.min; })},
        {"cycle_max", "x", "largest stride amplitude over the data's, stability run",
         in_place([](const RunResult& x) { return x.stability.max; })},
        {"cycles_within", "share", "strides within 0.5x-1.5x of the data's",
         in_place([](const RunResult& x) { return x.stability.within; })},
        {"settled_cycle_min", "x", "smallest settled stride amplitude over the data's",
         in_place([](const RunResult& x) { return x.stability.settled_min; })},
        {"settled_cycle_max", "x", "largest settled stride amplitude over the data's",
         in_place([](const RunResult& x) { return x.stability.settled_max; })},
        {"settled_cycles_within", "share", "settled strides within 0.5x-1.5x",
         in_place([](const RunResult& x) { return x.stability.settled_within; })},
        {"foot_skating_m_s", "m/s",
         "toe speed in contact on " + fwd + " (in place, or travelling with root motion)",
         [](const RunResult& x) { return x.skating.speed; }},
        {"foot_contact_share", "share", "share of frames with a toe in contact",
         [](const RunResult& x) { return x.skating.contact_fraction; }},
    };
    m.insert(m.end(), stability.begin(), stability.end());
    for (std::size_t g = 0; g < 2; ++g)
        m.push_back(
            {"speed_" + r.gaits.names[g] + "_m_s", "m/s",
             "net ground speed while " + r.gaits.names[g] + " is commanded in " + fwd,
             [g](const RunResult& x) { return g < x.speed.size() ? x.speed[g] : kNotMeasured; }});
    for (std::size_t g = 0; g < r.gaits.names.size(); ++g)
        m.push_back({"stride_period_" + r.gaits.names[g] + "_steps", "steps",
                     "stride period with " + r.gaits.names[g] +
                         " held alone (300 steps after the first 60)",
                     [g](const RunResult& x) {
                         return g < x.stride_period.size() && x.stride_period[g] > 0
                                    ? x.stride_period[g]
                                    : kNotMeasured;
                     }});
    m.push_back({"heading_drift_deg", "deg", "heading turned over " + fwd + " (root motion)",
                 [](const RunResult& x) { return x.heading_drift; }});
    const std::vector<RunMetric> ground = {
        {"ground_foot_skating_m_s", "m/s",
         "toe speed in contact on " + fwd + " placed on the ground (travel, feet planted)",
         [](const RunResult& x) { return x.ground_skating.speed; }},
        {"ground_toe_median_cm", "cm",
         "median height of the toe above the floor in contact, on the ground",
         [](const RunResult& x) { return 100 * x.ground_skating.toe_median; }},
        {"ground_toe_highest_cm", "cm", "highest toe in contact, on the ground",
         [](const RunResult& x) { return 100 * x.ground_skating.toe_highest; }},
        {"ground_toe_lowest_cm", "cm",
         "lowest toe in contact (negative: under the floor), on the ground",
         [](const RunResult& x) { return 100 * x.ground_skating.toe_lowest; }},
    };
    m.insert(m.end(), ground.begin(), ground.end());
    for (std::size_t g = 0; g < 2; ++g)
        m.push_back(
            {"ground_speed_" + r.gaits.names[g] + "_m_s", "m/s",
             "net ground speed on the ground while " + r.gaits.names[g] + " is commanded in " + fwd,
             [g](const RunResult& x) {
                 return g < x.ground_speed.size() ? x.ground_speed[g] : kNotMeasured;
             }});
    m.push_back({"turn_error_deg", "deg",
                 "error of the travel direction's turn from 90 degrees under a scripted quarter "
                 "turn (walking)",
                 [](const RunResult& x) { return x.turn_error; }});
    m.push_back({"heldout_mse", "", "one-step prediction MSE per unit on the held-out clips",
                 [](const RunResult& x) { return x.heldout_error; }});
    const std::vector<RunMetric> analysis = {
        {"recognition_heldout_share", "share",
         "held-out model steps the model's own analysis names right (after 10 per clip)",
         [](const RunResult& x) { return x.recognition.accuracy; }},
        {"switch_delay_mean_steps", "steps",
         "mean |steps| from the join of a spliced held-out clip to the detected switch",
         [](const RunResult& x) { return x.recognition.delay_mean; }},
        {"switch_delay_max_steps", "steps", "largest such delay",
         [](const RunResult& x) { return x.recognition.delay_max; }},
        {"switches_missed", "clips", "spliced clips where no switch was detected",
         in_place([](const RunResult& x) {
             return x.recognition.splices ? x.recognition.missed : kNotMeasured;
         })},
        {"hesitation_steps", "steps",
         "longest stretch with a hip's flexion (femur RX on CMU skeletons) within 10 degrees over "
         "20 steps, stability run",
         [](const RunResult& x) { return x.hesitation_steps; }},
    };
    m.insert(m.end(), analysis.begin(), analysis.end());
    style_metrics(r, m);
    return m;
}

const RunMetric& run_metric(const std::vector<RunMetric>& metrics, const std::string& key) {
    for (const RunMetric& m : metrics)
        if (m.key == key) return m;
    assert(false && "unknown metric key");
    return metrics.front();
}

Stat stat_over(const std::vector<double>& values) {
    Stat s;
    double sum = 0;
    for (double v : values)
        if (std::isfinite(v)) sum += v, ++s.n;
    if (s.n == 0) return s;
    s.mean = sum / s.n;
    if (s.n > 1) {
        double q = 0;
        for (double v : values)
            if (std::isfinite(v)) q += (v - s.mean) * (v - s.mean);
        s.sd = std::sqrt(q / (s.n - 1));
    }
    return s;
}

Stat metric_stat(const ExperimentResults& r, const RunMetric& metric, Variant v, bool root_motion) {
    std::vector<double> values;
    for (const RunResult& run : r.runs)
        if (run.variant == v && run.root_motion == root_motion) values.push_back(metric.of(run));
    return stat_over(values);
}

std::string runs_csv(const ExperimentResults& r, const std::vector<RunMetric>& metrics) {
    std::ostringstream out;
    out.precision(9);
    out << "variant,root_motion,seed";
    for (const RunMetric& m : metrics) out << ',' << m.key;
    out << '\n';
    for (const RunResult& x : r.runs) {
        out << variant_name(x.variant) << ',' << (x.root_motion ? 1 : 0) << ',' << x.seed;
        for (const RunMetric& m : metrics) {
            out << ',';
            if (const double v = m.of(x); std::isfinite(v)) out << v;
        }
        out << '\n';
    }
    return out.str();
}

std::string table1_csv(const ExperimentResults& r) {
    std::ostringstream out;
    out << "variant,seed,channel,step_change_sd_rad,angle_sd_rad\n";
    for (const RunResult& x : r.runs) {
        if (x.root_motion) continue;
        for (std::size_t k = 0; k < x.forward.channels.size(); ++k)
            out << variant_name(x.variant) << ',' << x.seed << ',' << x.forward.channels[k] << ','
                << x.forward.step_change_sd[k] << ',' << x.forward.angle_sd[k] << '\n';
    }
    return out.str();
}

nlohmann::json summary_json(const ExperimentResults& r, const std::vector<RunMetric>& metrics) {
    const DataReference& d = r.data;
    nlohmann::json columns = nlohmann::json::array();
    for (const RunMetric& m : metrics)
        columns.push_back({{"key", m.key}, {"unit", m.unit}, {"description", m.description}});
    nlohmann::json runs = nlohmann::json::array();
    for (const RunResult& x : r.runs) {
        nlohmann::json j{
            {"variant", variant_name(x.variant)}, {"root_motion", x.root_motion}, {"seed", x.seed}};
        for (const RunMetric& m : metrics) j[m.key] = json_number(m.of(x));
        j["smoothness_channels"] = x.forward.step_change_sd;
        j["angle_sd_channels"] = x.forward.angle_sd;
        runs.push_back(j);
    }
    nlohmann::json data{
        {"stride_period_steps", d.stride_period},
        {"recogniser_window_steps", d.rules.recogniser_window},
        {"settle_steps", d.rules.settle_steps},
        {"min_stride_steps", d.rules.min_stride_steps},
        {"cycle_amplitude_deg", d.cycle_amplitude},
        {"speed_m_s", d.speed},
        {"foot_skating_m_s", d.skating.speed},
        {"in_place_foot_skating_m_s", d.skating_in_place.speed},
        {"toe_median_cm", 100 * d.skating.toe_median},
        {"toe_highest_cm", 100 * d.skating.toe_highest},
        {"toe_lowest_cm", 100 * d.skating.toe_lowest},
        {"smoothness_channels", d.smoothness.step_change_sd},
        {"smoothness_mean", d.smoothness.mean_step_change_sd},
        {"held_out_clips", d.held_out_clips},
        {"held_out_frames", d.held_out_frames},
        {"centroid_recognition_heldout_share", json_number(d.centroid_recognition.accuracy)},
        {"centroid_switch_delay_mean_steps", json_number(d.centroid_recognition.delay_mean)},
        {"centroid_switch_delay_max_steps", json_number(d.centroid_recognition.delay_max)},
        {"centroid_switches_missed", d.centroid_recognition.missed},
        {"hesitation_steps", d.hesitation_steps}};
    return {{"command", r.options.command_line},
            {"config", gait_config_to_json(r.config)},
            {"gaits", r.gaits.names},
            {"channels", table1_channels(r.skeleton)},
            {"seeds", r.options.seeds},
            {"threads", r.options.threads},
            {"total_seconds", r.total_seconds},
            {"warnings", r.warnings},
            {"data", data},
            {"columns", columns},
            {"runs", runs}};
}

}  // namespace tdbn

// `tdbn analyze`: which of a trained model's gaits captured clips show, step by step, by the
// model itself (engine/analysis/gait_analysis.h); per clip the share of steps of each gait, the
// switch points and the mean one-step prediction error; optionally a CSV row per model step.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/gait_analysis.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/bundled_data.h"
#include "mocap/asf_reader.h"
#include "mocap/clip_file.h"
#include "option_checks.h"

namespace tdbn::cli {
namespace {

struct AnalyzeArgs {
    std::string model, asf, csv;
    std::vector<std::string> amc, bvh;
    double fps = 120.0;
    bool json = false, force = false;
    GaitAnalysisOptions options;
};

struct AnalysedClip {
    std::string file;
    int frames = 0;
    double fps = 0;
    ObservedClip observed;
    GaitAnalysis analysis;
};

std::string measure_text(const GaitAnalysisOptions& o) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s (k = %d), evidence scale %g, switching probability %g; the posterior trails "
                  "the clip by %d steps",
                  o.rollout_steps == 1 ? "one-step prediction error" : "k-step rollout error",
                  o.rollout_steps, o.evidence_scale, o.switch_probability, o.rollout_steps - 1);
    return buf;
}

std::string percent(double share) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * share);
    return buf;
}

// "walk 80.0 %, run 20.0 %"
void print_shares(const GaitVocabulary& names, const std::vector<double>& shares) {
    for (int g = 0; g < names.count(); ++g)
        std::printf("%s %s %s", g ? "," : "", names.names[static_cast<std::size_t>(g)].c_str(),
                    percent(shares[static_cast<std::size_t>(g)]).c_str());
}

void print_switches(const GaitVocabulary& names, const std::vector<GaitSwitch>& switches,
                    double step_rate) {
    if (switches.empty()) std::printf(" none");
    for (const GaitSwitch& s : switches)
        std::printf(" step %d (%.2f s) %s -> %s;", s.step, s.step / step_rate,
                    names.names[static_cast<std::size_t>(s.from)].c_str(),
                    names.names[static_cast<std::size_t>(s.to)].c_str());
}

void print_text(const AnalyzeArgs& a, const GaitModel& m, const std::vector<AnalysedClip>& clips) {
    std::printf("model %s (%s, seed %llu; gaits %s%s%s)\nmeasure: %s\n", a.model.c_str(),
                variant_name(m.variant), static_cast<unsigned long long>(m.seed),
                m.gaits.listed().c_str(), m.styles.count() ? "; styles " : "",
                m.styles.listed().c_str(), measure_text(a.options).c_str());
    for (const AnalysedClip& c : clips) {
        const GaitAnalysis& r = c.analysis;
        std::printf("%s: %d frames at %g fps, %d model steps at %g Hz\n  recognised (steps %d-%d):",
                    c.file.c_str(), c.frames, c.fps, r.steps(), r.step_rate, r.first_step,
                    r.steps() - 1);
        print_shares(m.gaits, r.gait_shares());
        std::printf("\n  switches:");
        print_switches(m.gaits, r.switches, r.step_rate);
        if (m.styles.count()) {
            std::printf("\n  style:");
            print_shares(m.styles, r.style_shares());
            std::printf("\n  style switches:");
            print_switches(m.styles, r.style_switches, r.step_rate);
        }
        if (!c.observed.turn_rate.empty()) {
            const auto [lo, hi] =
                std::minmax_element(c.observed.turn_rate.begin(), c.observed.turn_rate.end());
            std::printf("\n  turn (the model's turn input, read from the clip): %.0f to %.0f deg/s",
                        *lo, *hi);
        }
        std::printf("\n  mean prediction error: %.5f (one step, under the recognised gait)\n",
                    r.mean_prediction_error());
    }
}

nlohmann::ordered_json json_number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json shares_json(const GaitVocabulary& names, const std::vector<double>& s) {
    nlohmann::ordered_json shares = nlohmann::ordered_json::object();
    for (int g = 0; g < names.count(); ++g)
        shares[names.names[static_cast<std::size_t>(g)]] = s[static_cast<std::size_t>(g)];
    return shares;
}

nlohmann::ordered_json switches_json(const GaitVocabulary& names,
                                     const std::vector<GaitSwitch>& switches, double step_rate) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const GaitSwitch& w : switches)
        out.push_back({{"step", w.step},
                       {"time_s", w.step / step_rate},
                       {"from", names.names[static_cast<std::size_t>(w.from)]},
                       {"to", names.names[static_cast<std::size_t>(w.to)]}});
    return out;
}

nlohmann::ordered_json analysis_json(const AnalyzeArgs& a, const GaitModel& m,
                                     const std::vector<AnalysedClip>& clips) {
    nlohmann::ordered_json out;
    out["model"] = a.model;
    out["variant"] = variant_name(m.variant);
    out["gaits"] = m.gaits.names;
    if (m.styles.count()) out["styles"] = m.styles.names;
    out["options"] = {{"rollout_steps", a.options.rollout_steps},
                      {"evidence_scale", a.options.evidence_scale},
                      {"switch_probability", a.options.switch_probability},
                      {"latency_steps", a.options.rollout_steps - 1}};
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const AnalysedClip& c : clips) {
        const GaitAnalysis& r = c.analysis;
        nlohmann::ordered_json j;
        j["file"] = c.file;
        j["frames"] = c.frames;
        j["fps"] = c.fps;
        j["steps"] = r.steps();
        j["step_rate"] = r.step_rate;
        j["first_step"] = r.first_step;
        j["share"] = shares_json(m.gaits, r.gait_shares());
        j["switches"] = switches_json(m.gaits, r.switches, r.step_rate);
        if (m.styles.count()) {
            j["style_share"] = shares_json(m.styles, r.style_shares());
            j["style_switches"] = switches_json(m.styles, r.style_switches, r.step_rate);
        }
        j["mean_prediction_error"] = json_number(r.mean_prediction_error());
        if (!c.observed.turn_rate.empty()) j["turn_rate_deg_s"] = c.observed.turn_rate;
        j["warnings"] = c.observed.warnings;
        list.push_back(j);
    }
    out["clips"] = list;
    return out;
}

// One row per model step; with several clips a first column names the clip.
std::string analysis_csv(const GaitModel& m, const std::vector<AnalysedClip>& clips) {
    std::ostringstream out;
    out.precision(6);
    const bool several = clips.size() > 1;
    out << (several ? "clip," : "") << "step,time_s";
    for (const std::string& g : m.gaits.names) out << ",posterior." << g;
    for (const std::string& k : m.styles.names) out << ",posterior." << k;
    const bool turn = m.config.turn_input && m.layout.has_root_motion();
    out << ",gait" << (m.styles.count() ? ",style" : "") << ",prediction_error"
        << (turn ? ",turn_rate_deg_s" : "") << '\n';
    for (const AnalysedClip& c : clips) {
        const GaitAnalysis& r = c.analysis;
        for (int s = 0; s < r.steps(); ++s) {
            if (several) out << c.file << ',';
            out << s << ',' << s / r.step_rate;
            const int g = r.gait[static_cast<std::size_t>(s)];
            for (int k = 0; k < m.gaits.count(); ++k) {
                out << ',';
                if (g >= 0) out << r.posterior(k, s);
            }
            for (int k = 0; k < m.styles.count(); ++k) {
                out << ',';
                if (g >= 0) out << r.style_posterior(k, s);
            }
            out << ',' << (g >= 0 ? m.gaits.names[static_cast<std::size_t>(g)] : "") << ',';
            if (m.styles.count())
                out << (g >= 0 ? m.styles.names[static_cast<std::size_t>(
                                     r.style[static_cast<std::size_t>(s)])]
                               : "")
                    << ',';
            if (g >= 0) out << r.prediction_error[static_cast<std::size_t>(s)];
            if (turn) {
                out << ',';
                if (static_cast<std::size_t>(s) < c.observed.turn_rate.size())
                    out << c.observed.turn_rate[static_cast<std::size_t>(s)];
            }
            out << '\n';
        }
    }
    return out.str();
}

int run(const AnalyzeArgs& a) {
    if (a.amc.empty() && a.bvh.empty())
        return report_error("nothing to analyse: give --amc or --bvh clips");
    if (auto st = gait_analysis_options_validate(a.options); !st)
        return report_error(st.error().message);
    if (!a.csv.empty())
        if (auto st = output_allowed(a.csv, a.force); !st) return report_error(st.error().message);
    auto path = model_path_resolve(a.model, TDBN_BUILD_TREE_MODELS_DIR);
    if (!path) return report_error(path.error().message);
    auto model = gait_model_load(path.value());
    if (!model) return report_error(model.error().message);
    const GaitModel& m = model.value();
    Skeleton skeleton = m.skeleton;
    if (!a.asf.empty()) {
        auto s = asf_read(a.asf);
        if (!s) return report_error(s.error().message);
        skeleton = std::move(s).value();
    }
    std::vector<std::string> files = a.amc;
    files.insert(files.end(), a.bvh.begin(), a.bvh.end());
    std::vector<AnalysedClip> clips;
    double cost = 0;  // model steps computed so far, bounded by kMaxAnalysisModelSteps
    for (const std::string& file : files) {
        auto motion = clip_read(file, skeleton, a.fps);
        if (!motion)
            return report_error(
                motion.error().message +
                (a.asf.empty() && clip_is_bvh(file) &&
                         motion.error().message.find("cannot read its motion as skeleton") !=
                             std::string::npos
                     ? " (give the clip's own skeleton with --asf)"
                     : ""));
        auto observed = clip_observe(m, skeleton, motion.value(), file);
        if (!observed) return report_error(observed.error().message);
        AnalysedClip c{file,
                       motion.value().frame_count(),
                       motion.value().fps,
                       std::move(observed).value(),
                       {}};
        cost += gait_analysis_cost(c.observed.steps(), gait_analysis_hypotheses(m), a.options);
        if (cost > kMaxAnalysisModelSteps)
            return report_error(file + ": " + std::to_string(c.observed.steps()) + " steps x " +
                                std::to_string(m.gaits.count()) + " gaits x --rollout " +
                                std::to_string(a.options.rollout_steps) +
                                (clips.empty() ? "" : ", with the clips before it,") +
                                " would compute " + short_number(cost) +
                                " model steps, more than the limit of " +
                                short_number(kMaxAnalysisModelSteps) +
                                " (give a smaller --rollout, fewer or shorter clips)");
        c.analysis = gait_analyse(m, c.observed, a.options);
        if ((c.analysis.steps() > c.analysis.first_step &&
             !std::isfinite(c.analysis.mean_prediction_error())) ||
            !c.analysis.posterior.allFinite())
            return report_error(file + ": the analysis gives a value that is not finite (the " +
                                "clip's values are too large for the model)");
        for (const std::string& w : c.observed.warnings)
            std::fprintf(stderr, "tdbn: %s\n", w.c_str());
        clips.push_back(std::move(c));
    }
    if (!a.csv.empty())
        if (auto st = file_write_atomic(a.csv, analysis_csv(m, clips), true); !st)
            return report_error(st.error().message);
    if (a.json)
        std::cout << analysis_json(a, m, clips).dump(2) << "\n";
    else
        print_text(a, m, clips);
    return 0;
}

}  // namespace

void register_analyze(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "analyze",
        "Recognise the gaits of captured clips with a trained model; prediction error per step");
    cmd->add_option("--model", a->model,
                    "Trained model (.tdbn), or a bundled model's name (original, r, s, rs, "
                    "original_root_motion)")
        ->required();
    cmd->add_option("--asf", a->asf,
                    "Skeleton of the clips (default: the model's own); another subject's is read "
                    "through the channels the model knows");
    cmd->add_option("--amc", a->amc, "AMC clips (one or more)");
    cmd->add_option("--bvh", a->bvh,
                    "BVH clips (one or more): on a BVH model's own hierarchy, or converted to the "
                    "--asf skeleton's channels");
    cmd->add_option("--fps", a->fps, "Frame rate of the AMC clips (0.01..10000)")
        ->check(bounded(kMinFps, kMaxFps))
        ->capture_default_str();
    cmd->add_option(
        "--csv", a->csv,
        "CSV: one row per model step (step, time_s, posterior per gait, gait, prediction_error)");
    cmd->add_flag("--json", a->json, "Machine-readable summary");
    cmd->add_option("--rollout", a->options.rollout_steps,
                    "Rollout length k in model steps (1: one-step prediction error)")
        ->capture_default_str();
    cmd->add_option("--switch-probability", a->options.switch_probability,
                    "Per-step probability of a gait change in the switching prior")
        ->capture_default_str();
    cmd->add_option("--evidence-scale", a->options.evidence_scale,
                    "Log-evidence per unit of mean squared error")
        ->capture_default_str();
    cmd->add_flag("--force", a->force, "Overwrite an existing CSV");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli

#include "evaluation/experiment.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/text_scanner.h"
#include "metrics/gait_cycles.h"
#include "metrics/leg_hesitation.h"
#include "metrics/prediction_error.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"
#include "synthesis/locomotion.h"
#include "synthesis/script_generation.h"

namespace tdbn {
namespace {

constexpr int kTestSteps = 300, kFirstSwitch = 100, kSecondSwitch = 200;
// Longest one training child may run (a day; the reference training takes minutes).
constexpr double kTrainingTimeLimit = 86400;

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

nlohmann::json stats_json(const EpochStats& s) {
    return {s.epoch,    s.temperature, s.free_energy, s.recon_error,
            s.sparsity, s.regulariser, s.objective,   s.seconds};
}

EpochStats stats_from(const nlohmann::json& j) {
    EpochStats s;
    s.epoch = j.at(0).get<int>();
    s.temperature = j.at(1).get<double>();
    s.free_energy = j.at(2).get<double>();
    s.recon_error = j.at(3).get<double>();
    s.sparsity = j.at(4).get<double>();
    s.regulariser = j.at(5).get<double>();
    s.objective = j.at(6).get<double>();
    s.seconds = j.at(7).get<double>();
    return s;
}

// Child process: train, save the model, write the run's figures as JSON. Exit code 0 on success.
int train_child(const TrainingSet& set, const GaitConfig& cfg, Variant v, std::uint64_t seed,
                int threads, const std::string& model_path, const std::string& json_path,
                const TrainingProgress& progress) {
    double rss_layer1 = 0;
    TrainingCurves curves;
    auto model = gait_train(
        set, cfg, v, seed, threads,
        [&](int layer, int unit, const EpochStats& st) {
            if (layer == 2 && unit < 0) rss_layer1 = peak_rss_mb();
            if (progress) progress(layer, unit, st);
        },
        &curves);
    if (!model) {
        std::fprintf(stderr, "tdbn: error: %s\n", model.error().message.c_str());
        return 1;
    }
    if (auto st = gait_model_save(model_path, model.value(), true); !st) {
        std::fprintf(stderr, "tdbn: error: %s\n", st.error().message.c_str());
        return 1;
    }
    nlohmann::json j;
    j["layer1_seconds"] = curves.layer1_seconds;
    j["layer2_seconds"] = curves.layer2_seconds;
    j["rss_layer1_mb"] = rss_layer1;
    j["rss_peak_mb"] = peak_rss_mb();
    nlohmann::json rbm = nlohmann::json::array();
    for (const auto& part : curves.rbm) {
        nlohmann::json p = nlohmann::json::array();
        for (const auto& s : part) p.push_back(stats_json(s));
        rbm.push_back(p);
    }
    j["rbm"] = rbm;
    nlohmann::json top = nlohmann::json::array();
    for (const auto& s : curves.top) top.push_back(stats_json(s));
    j["top"] = top;
    return file_write_atomic(json_path, j.dump(), true).ok() ? 0 : 1;
}

// Runs train_child in a child process, so its peak memory is its own; it dies with this process.
Status train_in_child(const TrainingSet& set, const GaitConfig& cfg, Variant v, std::uint64_t seed,
                      int threads, const std::string& model_path, const std::string& json_path,
                      const TrainingProgress& progress) {
    const auto code = child_run(
        [&] { return train_child(set, cfg, v, seed, threads, model_path, json_path, progress); },
        kTrainingTimeLimit);
    if (!code || code.value() != 0)
        return Error{"training " + model_path + " failed (" +
                     (code ? "see the message above" : code.error().message) + ")"};
    return Ok{};
}

// Trains one run in a child process and reads back its model and training figures; the
// training's epoch reports go to opt.progress as run `run` of `runs`, begun `began` seconds
// into the experiment.
Result<GaitModel> train_run(const TrainingSet& set, const GaitConfig& cfg,
                            const ExperimentOptions& opt, RunResult& r, int run, int runs,
                            double began) {
    const std::string stem = std::string(variant_name(r.variant)) +
                             (r.root_motion ? "_root_motion" : "") + "_seed" +
                             std::to_string(r.seed);
    const std::string model_path = opt.out + "/models/" + stem + ".tdbn",
                      json_path = opt.out + "/models/" + stem + ".json";
    TrainingProgress progress;
    if (opt.progress)
        progress = [&](int layer, int unit, const EpochStats& st) {
            opt.progress({run, runs, stem, began, layer, unit, st});
        };
    if (auto st = train_in_child(set, cfg, r.variant, r.seed, opt.threads, model_path, json_path,
                                 progress);
        !st)
        return st.error();
    auto text = file_read_all(json_path);
    if (!text) return text.error();
    try {
        const auto j = nlohmann::json::parse(text.value());
        r.layer1_seconds = j.at("layer1_seconds").get<double>();
        r.layer2_seconds = j.at("layer2_seconds").get<double>();
        r.rss_layer1_mb = j.at("rss_layer1_mb").get<double>();
        r.rss_peak_mb = j.at("rss_peak_mb").get<double>();
        for (const auto& part : j.at("rbm")) {
            r.curves.rbm.emplace_back();
            for (const auto& s : part) r.curves.rbm.back().push_back(stats_from(s));
        }
        for (const auto& s : j.at("top")) r.curves.top.push_back(stats_from(s));
    } catch (const std::exception& e) {
        return Error{json_path + ": " + e.what()};
    }
    std::error_code ec;
    std::filesystem::remove(json_path, ec);
    return gait_model_load(model_path);
}

// Gait `a` for `steps` steps, gait `b` over [first, second).
std::vector<GaitCommand> switch_script(int steps, int a, int b, int first, int second) {
    std::vector<GaitCommand> c(static_cast<std::size_t>(steps), GaitCommand::single(a));
    for (int t = first; t < second && t < steps; ++t)
        c[static_cast<std::size_t>(t)] = GaitCommand::single(b);
    return c;
}

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !(x > 0); }), v.end());
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// What every run is measured against: the recogniser and the data's own figures.
struct Context {
    const Skeleton* skeleton = nullptr;
    GaitVocabulary gaits, styles;
    GaitRecogniser recogniser;
    DataReference data;
    ClipSet held_out;
    ExperimentOptions options;
};

Result<Context> context_build(const TrainingSet& set, const ClipSet& held_out,
                              const GaitConfig& cfg, const ExperimentOptions& opt) {
    Context ctx;
    ctx.skeleton = &set.skeleton;
    ctx.gaits = set.gaits;
    ctx.held_out = held_out;
    ctx.options = opt;
    const Skeleton& skel = set.skeleton;
    const double step_rate = cfg.data.fps / cfg.model.frame_step;
    DataReference& d = ctx.data;
    std::vector<std::vector<Motion>> per_gait(static_cast<std::size_t>(set.gaits.count()));
    for (int i = 0; i < set.clips.size(); ++i)
        per_gait[static_cast<std::size_t>(set.clips.gait[static_cast<std::size_t>(i)])].push_back(
            motion_resample(skel, set.clips.motions[static_cast<std::size_t>(i)], step_rate));
    for (const auto& clips : per_gait) {
        std::vector<double> periods;
        for (const Motion& m : clips) periods.push_back(stride_period_steps(skel, m));
        d.stride_period.push_back(median(periods));
    }
    d.rules = cadence_rules(d.stride_period);
    auto recogniser =
        gait_recogniser_fit(skel, per_gait, d.rules.recogniser_window, {}, ctx.gaits.names);
    if (!recogniser)
        return Error{recogniser.error().message +
                     " (its training clips, config data.gaits[].clips, at the model's step rate)"};
    ctx.recogniser = recogniser.value();
    double amp_sum = 0, frames_total = 0;
    int amp_n = 0;
    std::vector<Smoothness> smoothness;
    for (const auto& clips : per_gait)
        for (const Motion& m : clips) {
            for (const Cycle& a : stride_foot_amplitudes(skel, m, 0, d.rules.min_stride_steps))
                amp_sum += a.amplitude, ++amp_n;
            d.hesitation_steps = std::max(d.hesitation_steps, longest_leg_hesitation(skel, m));
            const double w = m.frame_count();
            const FootSkating a = foot_skating(skel, m, false), b = foot_skating(skel, m, true);
            d.skating.speed += a.speed * w;
            d.skating.contact_fraction += a.contact_fraction * w;
            d.skating_in_place.speed += b.speed * w;
            d.skating_in_place.contact_fraction += b.contact_fraction * w;
            // Toe heights in contact: the frame-weighted mean of the clips' medians, the extremes
            // over all.
            d.skating.toe_median += a.toe_median * w;
            d.skating.toe_highest =
                frames_total > 0 ? std::max(d.skating.toe_highest, a.toe_highest) : a.toe_highest;
            d.skating.toe_lowest =
                frames_total > 0 ? std::min(d.skating.toe_lowest, a.toe_lowest) : a.toe_lowest;
            frames_total += w;
            auto sm = smoothness_measure(skel, m, table1_channels(skel));
            if (!sm) return sm.error();
            smoothness.push_back(sm.value());
        }
    if (amp_n == 0)
        return Error{
            "no strides found in the training data (are the ankles' and hips' flexion channels "
            "there? tdbn info shows the rig)"};
    d.cycle_amplitude = amp_sum / amp_n;
    for (FootSkating* f : {&d.skating, &d.skating_in_place}) {
        f->speed /= frames_total;
        f->contact_fraction /= frames_total;
    }
    d.skating.toe_median /= frames_total;
    d.smoothness = smoothness_mean(smoothness);
    d.speed.assign(static_cast<std::size_t>(set.gaits.count()), 0.0);
    for (int g = 0; g < set.gaits.count(); ++g) {
        int n = 0;
        for (int i = 0; i < set.clips.size(); ++i) {
            if (set.clips.gait[static_cast<std::size_t>(i)] != g) continue;
            const Motion& m = set.clips.motions[static_cast<std::size_t>(i)];
            d.speed[static_cast<std::size_t>(g)] += ground_speed(skel, m, 0, m.frame_count() - 1);
            ++n;
        }
        d.speed[static_cast<std::size_t>(g)] /= std::max(n, 1);
    }
    d.held_out_clips = held_out.size();
    for (const Motion& m : held_out.motions) d.held_out_frames += m.frame_count();
    d.centroid_recognition =
        centroid_recognition_figures(ctx.recogniser, skel, held_out, step_rate);
    if (style_figures_apply(cfg)) {
        d.cells =
            style_cells_of_data(skel, set.clips, set.gaits.count(), set.styles.count(), step_rate);
        ctx.styles = set.styles;
        if (auto root = root_channels_find(skel); root && cfg.turn_input)
            d.turns = turn_range(skel, root.value(), cfg.model.frame_step, set.clips.of_gait(0));
    }
    return ctx;
}

// The bifurcation tests, both ways, and a switch between every further pair of gaits, each way
// (every ordered pair of gaits is measured once).
void measure_transitions(RunResult& r, const GaitModel& model, const Context& ctx) {
    const Skeleton& skel = *ctx.skeleton;
    const std::string a = ctx.gaits.names[0], b = ctx.gaits.names[1];
    r.forward_motion =
        generate_motion(model, switch_script(kTestSteps, 0, 1, kFirstSwitch, kSecondSwitch));
    const Motion mirror =
        generate_motion(model, switch_script(kTestSteps, 1, 0, kFirstSwitch, kSecondSwitch));
    r.forward = smoothness_measure(skel, r.forward_motion, table1_channels(skel)).value();
    r.mirror = smoothness_measure(skel, mirror, table1_channels(skel)).value();
    const auto forward = gait_recognise(ctx.recogniser, r.forward_motion),
               backward = gait_recognise(ctx.recogniser, mirror);
    const auto add = [&](const std::string& test, const std::vector<int>& labels, int from, int to,
                         int at) {
        r.transitions.push_back({test, from, to, at, responsiveness_steps(labels, at, to)});
    };
    add(a + "-" + b + "-" + a, forward, 0, 1, kFirstSwitch);
    add(a + "-" + b + "-" + a, forward, 1, 0, kSecondSwitch);
    add(b + "-" + a + "-" + b, backward, 1, 0, kFirstSwitch);
    add(b + "-" + a + "-" + b, backward, 0, 1, kSecondSwitch);
    // Every further pair, each way: g-h-g for g < h (the first two gaits' pair is done above).
    const auto& names = ctx.gaits.names;
    for (int g = 0; g < ctx.gaits.count(); ++g)
        for (int h = g + 1; h < ctx.gaits.count(); ++h) {
            if (g == 0 && h == 1) continue;
            const std::string test = names[static_cast<std::size_t>(g)] + "-" +
                                     names[static_cast<std::size_t>(h)] + "-" +
                                     names[static_cast<std::size_t>(g)];
            const auto labels = gait_recognise(
                ctx.recogniser, generate_motion(model, switch_script(kTestSteps, g, h, kFirstSwitch,
                                                                     kSecondSwitch)));
            add(test, labels, g, h, kFirstSwitch);
            add(test, labels, h, g, kSecondSwitch);
        }
}

// In place: stability under commands cycling through every gait, foot skating against the data
// walking in place, the held-out prediction error.
void measure_in_place(RunResult& r, const GaitModel& model, const Context& ctx) {
    const ExperimentOptions& opt = ctx.options;
    std::vector<GaitCommand> cycling(static_cast<std::size_t>(opt.stability_steps));
    for (int t = 0; t < opt.stability_steps; ++t)
        cycling[static_cast<std::size_t>(t)] =
            GaitCommand::single((t / opt.stability_period) % ctx.gaits.count());
    r.skating = foot_skating(*ctx.skeleton, r.forward_motion, true);
    const Motion cycled = generate_motion(model, cycling);
    r.stability =
        stability_measure(*ctx.skeleton, cycled, cycling, ctx.data.cycle_amplitude, ctx.data.rules);
    r.hesitation_steps = longest_leg_hesitation(*ctx.skeleton, cycled);
    // Cadence: each gait held alone from the seed, its stride period after the first 60 steps.
    r.stride_period.clear();
    for (int g = 0; g < ctx.gaits.count(); ++g) {
        Motion held = generate_motion(model, std::vector<GaitCommand>(360, GaitCommand::single(g)));
        held.values = held.values.rightCols(300).eval();
        r.stride_period.push_back(stride_period_steps(*ctx.skeleton, held));
    }
    if (ctx.held_out.size() > 0)
        if (auto e = heldout_prediction_error(model, ctx.held_out.motions, ctx.held_out.gait))
            r.heldout_error = e.value();
    r.recognition = model_recognition_figures(model, ctx.held_out);
}

// With root motion: speeds per gait of the forward test, foot skating as it travels, heading drift.
void measure_travel(RunResult& r, const GaitModel& model, const Context& ctx) {
    const Skeleton& skel = *ctx.skeleton;
    const Motion& m = r.forward_motion;
    r.speed = {0.5 * (ground_speed(skel, m, 50, kFirstSwitch) +
                      ground_speed(skel, m, 250, kTestSteps - 1)),
               ground_speed(skel, m, 150, kSecondSwitch)};
    r.skating = foot_skating(skel, m, false);
    const RootChannels& root = model.layout.root;
    r.heading_drift = angle_unwrap_near(
        root_heading(root, m.frame(m.frame_count() - 1)) - root_heading(root, m.frame(0)), 0);
}

// On the ground: the forward test placed by locomotion (travel and planted feet), and a walk
// steered a quarter turn (target heading 90 degrees from step 150 of 400), by the same
// definitions as the data's figures.
void measure_on_ground(RunResult& r, const GaitModel& model, const Context& ctx) {
    const Skeleton& skel = *ctx.skeleton;
    LocomotionOptions o;
    o.travel = travel_mode_default(model);
    o.edit_turn = !model.config.turn_input;  // a learned turn is asked, never edited
    auto placed = locomote(model, r.forward_motion, {}, o);
    if (!placed) return;
    const Motion& m = placed.value();
    r.ground_skating = foot_skating(skel, m, false);
    r.ground_speed = {0.5 * (ground_speed(skel, m, 50, kFirstSwitch) +
                             ground_speed(skel, m, 250, kTestSteps - 1)),
                      ground_speed(skel, m, 150, kSecondSwitch)};
    constexpr int kTurnSteps = 400, kTurnAt = 150;
    std::vector<double> heading(kTurnSteps, 0.0);
    for (int t = kTurnAt; t < kTurnSteps; ++t) heading[static_cast<std::size_t>(t)] = 90.0;
    Result<Motion> turn = Error{"not generated"};
    if (model.config.turn_input) {
        // Asked of the model as `tdbn generate --heading` asks it (the locomotion steers only
        // models without a learned turn).
        ScriptGenerationOptions script;
        script.commands = model.gaits.names[0] + "@0";
        script.headings = "0@0,90@" + std::to_string(kTurnAt);
        script.steps = kTurnSteps;
        auto made = script_generate(model, script, "the model");
        if (!made) return;
        turn = std::move(made.value().motion);
    } else {
        turn = locomote(
            model,
            generate_motion(model, std::vector<GaitCommand>(kTurnSteps, GaitCommand::single(0))),
            heading, o);
    }
    if (!turn) return;
    const double turned = ground_direction(skel, turn.value(), kTurnSteps - 50, kTurnSteps - 1) -
                          ground_direction(skel, turn.value(), 0, 49);
    r.turn_error = std::abs(std::remainder(turned, 360.0) - 90.0);
}

// With styles or a learned turn: cell by cell, the confusion matrices and the turn response.
void measure_styles(RunResult& r, const GaitModel& model, const Context& ctx) {
    if (!style_figures_apply(model.config)) return;
    r.styles = style_figures(model, ctx.data.cells, ctx.held_out);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report_progress(const RunResult& r) {
    std::fprintf(stderr,
                 "%-8s%s seed %llu: train %.2f + %.2f s, smoothness %.4f, response %d/%d steps",
                 variant_name(r.variant), r.root_motion ? " + root motion" : "",
                 static_cast<unsigned long long>(r.seed), r.layer1_seconds, r.layer2_seconds,
                 r.forward.mean_step_change_sd, r.transitions[0].steps, r.transitions[1].steps);
    if (r.root_motion)
        std::fprintf(stderr, ", speeds %.2f/%.2f m/s, foot skating %.3f m/s\n", r.speed[0],
                     r.speed[1], r.skating.speed);
    else
        std::fprintf(stderr, ", settled strides %.2fx..%.2fx\n", r.stability.settled_min,
                     r.stability.settled_max);
}

}  // namespace

std::string ExperimentResults::forward_name() const {
    return gaits.names[0] + "-" + gaits.names[1] + "-" + gaits.names[0];
}
std::string ExperimentResults::mirror_name() const {
    return gaits.names[1] + "-" + gaits.names[0] + "-" + gaits.names[1];
}

bool experiment_uses_reference_data(const GaitConfig& config) {
    return gait_config_to_json(config)["data"] == gait_config_to_json(GaitConfig{})["data"];
}

Result<ExperimentResults> experiment_run(const GaitConfig& cfg, const ExperimentOptions& opt) {
    namespace fs = std::filesystem;
    const auto t0 = std::chrono::steady_clock::now();
    ExperimentResults res;
    res.config = cfg;
    res.options = opt;
    auto set = training_set_load(opt.data, cfg);
    if (!set) return set.error();
    res.skeleton = set.value().skeleton;
    res.config.parts = set.value().parts;
    res.gaits = set.value().gaits;
    res.styles = set.value().styles;
    res.warnings = set.value().warnings;
    for (const std::string& w : res.warnings) std::fprintf(stderr, "tdbn: %s\n", w.c_str());
    auto held_out = held_out_load(opt.data, cfg, res.skeleton);
    if (!held_out) return held_out.error();
    auto ctx = context_build(set.value(), held_out.value(), cfg, opt);
    if (!ctx) return ctx.error();
    res.data = ctx.value().data;
    std::error_code ec;
    fs::create_directories(opt.out + "/models", ec);
    if (ec) return Error{opt.out + ": cannot create the output folder: " + ec.message()};

    const int runs = opt.seeds * (opt.root_motion ? 5 : 4);
    for (Variant v : {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS})
        for (int k = 0; k < opt.seeds; ++k) {
            RunResult r;
            r.variant = v;
            r.seed = static_cast<std::uint64_t>(k + 1);
            auto model = train_run(set.value(), cfg, opt, r, static_cast<int>(res.runs.size()),
                                   runs, seconds_since(t0));
            if (!model) return model.error();
            measure_transitions(r, model.value(), ctx.value());
            measure_in_place(r, model.value(), ctx.value());
            measure_on_ground(r, model.value(), ctx.value());
            measure_styles(r, model.value(), ctx.value());
            report_progress(r);
            res.runs.push_back(std::move(r));
        }
    if (opt.root_motion) {
        GaitConfig travelling = cfg;
        travelling.root_motion = true;
        if (auto root = root_channels_find(res.skeleton); !root) return root.error();
        for (int k = 0; k < opt.seeds; ++k) {
            RunResult r;
            r.root_motion = true;
            r.seed = static_cast<std::uint64_t>(k + 1);
            auto model = train_run(set.value(), travelling, opt, r,
                                   static_cast<int>(res.runs.size()), runs, seconds_since(t0));
            if (!model) return model.error();
            measure_transitions(r, model.value(), ctx.value());
            measure_travel(r, model.value(), ctx.value());
            measure_on_ground(r, model.value(), ctx.value());
            measure_styles(r, model.value(), ctx.value());
            report_progress(r);
            res.runs.push_back(std::move(r));
        }
    }
    res.total_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace tdbn

#include "experiment.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/text_scanner.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"

namespace tdbn::cli {
namespace {

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

nlohmann::json stats_json(const EpochStats& s) {
    return {s.epoch, s.temperature, s.free_energy, s.recon_error, s.sparsity, s.regulariser, s.objective, s.seconds};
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
int train_child(const TrainingSet& set, const GaitConfig& cfg, Variant v, std::uint64_t seed, int threads,
                const std::string& model_path, const std::string& json_path) {
    double rss_layer1 = 0;
    TrainingCurves curves;
    auto model = gait_train(set, cfg, v, seed, threads,
                            [&](int layer, int unit, const EpochStats&) {
                                if (layer == 2 && unit < 0) rss_layer1 = peak_rss_mb();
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
Status train_in_child(const TrainingSet& set, const GaitConfig& cfg, Variant v, std::uint64_t seed, int threads,
                      const std::string& model_path, const std::string& json_path) {
    const auto code = child_run([&] { return train_child(set, cfg, v, seed, threads, model_path, json_path); });
    if (!code || code.value() != 0)
        return Error{"training " + model_path + " failed (" + (code ? "see the message above" : code.error().message) + ")"};
    return Ok{};
}

std::vector<double> commands_for(int steps, int first_switch, int second_switch, double first) {
    std::vector<double> c(static_cast<std::size_t>(steps), first);
    for (int t = first_switch; t < second_switch && t < steps; ++t) c[static_cast<std::size_t>(t)] = 1.0 - first;
    return c;
}

// The original variant with root motion, every seed: travel speeds against the data's, foot
// skating with the body travelling, and the heading it drifts through.
Status root_motion_runs(const TrainingSet& set, const GaitConfig& cfg, const ExperimentOptions& opt,
                        const GaitRecogniser& recogniser, ExperimentResults& res) {
    const Skeleton& skel = res.skeleton;
    int walks = 0, runs = 0;
    for (std::size_t i = 0; i < set.motions.size(); ++i) {
        const double v = ground_speed(skel, set.motions[i], 0, set.motions[i].frame_count() - 1);
        (set.labels[i] > 0.5f ? res.data_run_speed : res.data_walk_speed) += v;
        ++(set.labels[i] > 0.5f ? runs : walks);
    }
    res.data_walk_speed /= std::max(walks, 1);
    res.data_run_speed /= std::max(runs, 1);
    GaitConfig rcfg = cfg;
    rcfg.root_motion = true;
    auto root = root_channels_find(skel);
    if (!root) return root.error();
    for (int k = 0; k < opt.seeds; ++k) {
        RootMotionRun r;
        r.seed = static_cast<std::uint64_t>(k + 1);
        const std::string stem = "original_root_motion_seed" + std::to_string(r.seed);
        const std::string model_path = opt.out + "/models/" + stem + ".tdbn", json_path = opt.out + "/models/" + stem + ".json";
        if (auto st = train_in_child(set, rcfg, Variant::kOriginal, r.seed, opt.threads, model_path, json_path); !st)
            return st.error();
        std::error_code ec;
        std::filesystem::remove(json_path, ec);
        auto model = gait_model_load(model_path);
        if (!model) return model.error();
        const Motion m = generate_motion(model.value(), commands_for(300, 100, 200, 0.0));
        r.walk_speed = 0.5 * (ground_speed(skel, m, 50, 100) + ground_speed(skel, m, 250, 299));
        r.run_speed = ground_speed(skel, m, 150, 200);
        r.skating = foot_skating(skel, m, false);
        r.smoothness_mean = smoothness_measure(skel, m, table1_channels()).value().mean_step_change_sd;
        r.heading_drift = angle_unwrap_near(root_heading(root.value(), m.frame(m.frame_count() - 1)) - root_heading(root.value(), m.frame(0)), 0);
        const auto labels = gait_recognise(recogniser, m);
        r.resp_walk_to_run = responsiveness_steps(labels, 100, 1);
        r.resp_run_to_walk = responsiveness_steps(labels, 200, 0);
        std::fprintf(stderr, "root motion seed %llu: walk %.2f m/s, run %.2f m/s, foot skating %.3f m/s\n",
                     static_cast<unsigned long long>(r.seed), r.walk_speed, r.run_speed, r.skating.speed);
        res.root_runs.push_back(r);
    }
    return Ok{};
}

}  // namespace

Result<ExperimentResults> experiment_run(const GaitConfig& cfg, const ExperimentOptions& opt) {
    namespace fs = std::filesystem;
    const auto t0 = std::chrono::steady_clock::now();
    ExperimentResults res;
    res.config = cfg;
    res.options = opt;
    auto set = training_set_load(opt.data, cfg);
    if (!set) return set.error();
    res.skeleton = set.value().skeleton;
    const Skeleton& skel = res.skeleton;
    std::error_code ec;
    fs::create_directories(opt.out + "/models", ec);
    if (ec) return Error{opt.out + ": cannot create the output folder: " + ec.message()};

    // Recogniser and training-data references at the model's step rate.
    const double step_rate = cfg.data.fps / cfg.model.frame_step;
    std::vector<Motion> walks, runs;
    for (std::size_t i = 0; i < set.value().motions.size(); ++i)
        (set.value().labels[i] > 0.5f ? runs : walks).push_back(motion_resample(skel, set.value().motions[i], step_rate));
    auto recogniser = gait_recogniser_fit(skel, walks, runs);
    if (!recogniser) return recogniser.error();
    double amp_sum = 0;
    int amp_n = 0;
    for (const auto* group : {&walks, &runs})
        for (const Motion& m : *group)
            for (const Cycle& a : stride_foot_amplitudes(skel, m)) amp_sum += a.amplitude, ++amp_n;
    if (amp_n == 0) return Error{"no strides found in the training data (are lfoot/rfoot/lfemur/rfemur RX there?)"};
    double frames_total = 0;
    for (const auto* group : {&walks, &runs})
        for (const Motion& m : *group) {
            const double w = m.frame_count();
            const FootSkating a = foot_skating(skel, m, false), b = foot_skating(skel, m, true);
            res.data_skating.speed += a.speed * w;
            res.data_skating.contact_fraction += a.contact_fraction * w;
            res.data_skating_in_place.speed += b.speed * w;
            res.data_skating_in_place.contact_fraction += b.contact_fraction * w;
            frames_total += w;
        }
    int data_files = 0;
    for (const auto* group : {&walks, &runs})
        for (const Motion& m : *group) {
            auto sm = smoothness_measure(skel, m, table1_channels());
            if (!sm) return sm.error();
            if (data_files++ == 0) {
                res.data_smoothness = sm.value();
                continue;
            }
            for (std::size_t k = 0; k < sm.value().step_change_sd.size(); ++k) {
                res.data_smoothness.step_change_sd[k] += sm.value().step_change_sd[k];
                res.data_smoothness.angle_sd[k] += sm.value().angle_sd[k];
            }
            res.data_smoothness.mean_step_change_sd += sm.value().mean_step_change_sd;
            res.data_smoothness.mean_angle_sd += sm.value().mean_angle_sd;
        }
    for (double& v : res.data_smoothness.step_change_sd) v /= data_files;
    for (double& v : res.data_smoothness.angle_sd) v /= data_files;
    res.data_smoothness.mean_step_change_sd /= data_files;
    res.data_smoothness.mean_angle_sd /= data_files;
    for (FootSkating* f : {&res.data_skating, &res.data_skating_in_place}) {
        f->speed /= frames_total;
        f->contact_fraction /= frames_total;
    }
    res.data_cycle_amplitude = amp_n ? amp_sum / amp_n : 0;
    std::vector<Motion> heldout;
    std::vector<double> heldout_labels;
    for (const auto& [files, label] : {std::pair{cfg.data.held_out_walk, 0.0}, std::pair{cfg.data.held_out_run, 1.0}}) {
        auto ms = motions_load(opt.data, files, skel, cfg.data.fps);
        if (!ms) return ms.error();
        for (auto& m : ms.value()) {
            res.data_heldout_frames += m.frame_count();
            heldout.push_back(std::move(m));
            heldout_labels.push_back(label);
        }
    }

    for (Variant v : {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS}) {
        for (int k = 0; k < opt.seeds; ++k) {
            RunResult r;
            r.variant = v;
            r.seed = static_cast<std::uint64_t>(k + 1);
            const std::string stem = std::string(variant_name(v)) + "_seed" + std::to_string(r.seed);
            const std::string model_path = opt.out + "/models/" + stem + ".tdbn";
            const std::string json_path = opt.out + "/models/" + stem + ".json";
            if (auto st = train_in_child(set.value(), cfg, v, r.seed, opt.threads, model_path, json_path); !st)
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
            fs::remove(json_path, ec);
            auto model = gait_model_load(model_path);
            if (!model) return model.error();
            const GaitModel& m = model.value();
            // Bifurcation both ways.
            r.wrw_motion = generate_motion(m, commands_for(300, 100, 200, 0.0));
            const Motion rwr = generate_motion(m, commands_for(300, 100, 200, 1.0));
            r.wrw = smoothness_measure(skel, r.wrw_motion, table1_channels()).value();
            r.rwr = smoothness_measure(skel, rwr, table1_channels()).value();
            r.wrw_labels = gait_recognise(recogniser.value(), r.wrw_motion);
            const auto rwr_labels = gait_recognise(recogniser.value(), rwr);
            r.resp_walk_to_run = responsiveness_steps(r.wrw_labels, 100, 1);
            r.resp_run_to_walk = responsiveness_steps(r.wrw_labels, 200, 0);
            r.resp_rwr_run_to_walk = responsiveness_steps(rwr_labels, 100, 0);
            r.resp_rwr_walk_to_run = responsiveness_steps(rwr_labels, 200, 1);
            // Stability under alternating commands.
            std::vector<double> alt(static_cast<std::size_t>(opt.stability_steps));
            for (int t = 0; t < opt.stability_steps; ++t) alt[static_cast<std::size_t>(t)] = (t / opt.stability_period) % 2;
            r.skating = foot_skating(skel, r.wrw_motion, true);
            r.stability = stability_measure(skel, generate_motion(m, alt), alt, res.data_cycle_amplitude);
            r.heldout_error = heldout_prediction_error(m, heldout, heldout_labels);
            std::fprintf(stderr, "%-8s seed %llu: train %.2f + %.2f s, smoothness %.4f, response %d/%d steps, settled cycles %.2fx..%.2fx\n",
                         variant_name(v), static_cast<unsigned long long>(r.seed), r.layer1_seconds, r.layer2_seconds,
                         r.wrw.mean_step_change_sd, r.resp_walk_to_run, r.resp_run_to_walk, r.stability.settled_min, r.stability.settled_max);
            res.runs.push_back(std::move(r));
        }
    }
    if (opt.root_motion) {
        if (auto st = root_motion_runs(set.value(), cfg, opt, recogniser.value(), res); !st) return st.error();
    }
    res.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace tdbn::cli

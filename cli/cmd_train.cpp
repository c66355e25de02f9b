// `tdbn train`: train one TDBN variant on a data folder and write a .tdbn model.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "core/atomic_file.h"
#include "core/progress_line.h"
#include "data_options.h"
#include "evaluation/style_figures.h"
#include "gait/gait_training.h"
#include "gait/training_progress.h"
#include "metrics/gait_cycles.h"
#include "option_checks.h"
#include "synthesis/gait_generator.h"

namespace tdbn::cli {
namespace {

struct TrainArgs {
    std::string config, data, variant = "original", out, log;
    std::uint64_t seed = 1;
    int threads = 2;
    bool force = false, quiet = false;
    DataOptions data_options;
};

std::string curves_csv(const TrainingCurves& c, const std::vector<std::string>& part_names) {
    std::ostringstream out;
    out << "layer,unit,epoch,temperature,free_energy,recon_error,sparsity,regulariser,objective,"
           "seconds\n";
    out.precision(9);
    auto row = [&](int layer, const std::string& unit, const EpochStats& s) {
        out << layer << ',' << unit << ',' << s.epoch << ',' << s.temperature << ','
            << s.free_energy << ',' << s.recon_error << ',' << s.sparsity << ',' << s.regulariser
            << ',' << s.objective << ',' << s.seconds << '\n';
    };
    for (std::size_t p = 0; p < c.rbm.size(); ++p)
        for (const auto& s : c.rbm[p]) row(1, part_names[p], s);
    for (const auto& s : c.top) row(2, "top", s);
    return out.str();
}

// What to try when a model stands still: another seed, and, where its temporal layer made far
// more updates than the paper's (an epoch of every frame on much more data), fewer.
std::string still_advice(const GaitModel& m) {
    long frames = 0;
    for (const nlohmann::json& f : m.provenance.value("training_files", nlohmann::json::array()))
        frames += f.value("frames", 0L);
    const double ratio = layer2_updates_over_reference(m.config.model.layer2, frames);
    if (ratio < 2) return "another --seed may find its cycle";
    char times[32];
    std::snprintf(times, sizeof times, "%.1f", ratio);
    return "another --seed may find its cycle; its temporal layer made " + std::string(times) +
           " times the paper's updates, and \"layer2\": {\"samples_per_epoch\": " +
           std::to_string(kReferenceTrainingFrames) +
           "} in the --config file keeps the paper's (docs/data.md)";
}

// The commands (each gait, with each style) under which the model's own generation stands still
// (no stride in steps 100..399 of that command alone from the seed: a cycle the training did not
// find) or is not finite, each named as command scripts name it with what is wrong.
std::vector<std::string> still_commands(const GaitModel& m) {
    std::vector<std::string> out;
    for (int g = 0; g < m.gaits.count(); ++g)
        for (int k = 0; k < std::max(m.styles.count(), 1); ++k) {
            const Motion all =
                generate_motion(m, std::vector<GaitCommand>(400, GaitCommand::single(g, k)));
            Motion tail;
            tail.fps = all.fps;
            tail.values = all.values.rightCols(300);
            const std::string name = "'" + style_cell_name(m, g, k) + "'";
            if (!tail.values.allFinite())
                out.push_back("under " + name + " the model's generation is not finite");
            else if (stride_period_steps(m.skeleton, tail) <= 0)
                out.push_back("under " + name +
                              " the model stands still (its generation shows no stride in 300 "
                              "steps); " +
                              still_advice(m));
        }
    return out;
}

int run(const TrainArgs& a) {
    Variant variant = Variant::kOriginal;
    if (!variant_parse(a.variant, variant))
        return report_error("unknown variant '" + a.variant + "' (original, r, s, rs)");
    auto cfg = config_with_options(a.config, a.data_options, a.data);
    if (!cfg) return report_error(cfg.error().message);
    const GaitConfig& config = cfg.value();
    if (auto st = outputs_allowed({a.out, a.log}, a.force); !st)
        return report_error(st.error().message);
    auto set = training_set_load(a.data, config);
    if (!set) return report_error(set.error().message);
    for (const std::string& w : set.value().warnings) std::fprintf(stderr, "tdbn: %s\n", w.c_str());
    ProgressLine line(::isatty(2) != 0);
    TrainingReports reports(config.model, static_cast<int>(set.value().parts.size()));
    const auto started = std::chrono::steady_clock::now();
    auto progress = [&](int layer, int unit, const EpochStats& s) {
        if (a.quiet) return;
        const auto report = reports.on_epoch(layer, unit, s);
        if (!report) return;
        const std::string text = line.update(
            *report,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        std::fputs(text.c_str(), stderr);
        std::fflush(stderr);
    };
    TrainingCurves curves;
    // The monitoring figures (a fifth of the arithmetic on the reference split) every epoch for
    // --log's curves; otherwise every tenth and the last, which is what the progress line shows.
    const MonitorEpochs monitor{a.log.empty() ? kProgressMonitorEvery : 1};
    auto model =
        gait_train(set.value(), config, variant, a.seed, a.threads, progress, &curves, monitor);
    std::fputs(line.finish().c_str(), stderr);
    if (!model) return report_error(model.error().message + " (no model written)");
    // A model is written only when the model reader takes it back (every value in range and
    // finite in its precision).
    const std::string bytes = model_file_encode(gait_model_to_file(model.value()));
    auto back = model_file_decode(bytes, a.out);
    if (back) {
        if (auto m = gait_model_from_file(back.value(), a.out); !m) back = m.error();
    }
    if (!back)
        return report_error("the trained model would not load: " + back.error().message +
                            " (no model written)");
    // The model and the log appear together or not at all.
    FileTransaction outputs(a.force);
    if (auto st = outputs.add(a.out, bytes); !st) return report_error(st.error().message);
    if (!a.log.empty())
        if (auto st = outputs.add(a.log, curves_csv(curves, model.value().layout.part_names)); !st)
            return report_error(st.error().message + " (no model written)");
    if (auto st = outputs.commit(); !st) return report_error(st.error().message);
    const GaitVocabulary& styles = set.value().styles;
    std::printf(
        "wrote %s: variant %s, seed %llu, gaits %s%s%s, %d clips, layer 1 %.2f s, layer 2 %.2f s\n",
        a.out.c_str(), variant_name(variant), static_cast<unsigned long long>(a.seed),
        set.value().gaits.listed().c_str(), styles.count() ? ", styles " : "",
        styles.listed().c_str(), set.value().clips.size(), curves.layer1_seconds,
        curves.layer2_seconds);
    for (const std::string& w : still_commands(model.value()))
        std::fprintf(stderr, "tdbn: warning: %s\n", w.c_str());
    return 0;
}

}  // namespace

void register_train(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<TrainArgs>();
    CLI::App* cmd =
        app.add_subcommand("train", "Train a TDBN variant on motion capture of two or more gaits");
    cmd->add_option(
        "--config", a->config,
        "Configuration (JSON); default: the built-in reference values of configs/paper.json");
    cmd->add_option("--data", a->data, "Folder with the skeleton and motion files")->required();
    cmd->add_option("--variant", a->variant, "original | r | s | rs")->capture_default_str();
    cmd->add_option("--seed", a->seed, "Random seed")->check(seed_number())->capture_default_str();
    cmd->add_option("--out", a->out, "Model file to write (.tdbn)")->required();
    cmd->add_option("--log", a->log, "Write per-epoch curves as CSV");
    cmd->add_option("--threads", a->threads, "Worker threads (1..64)")
        ->check(bounded(1, 64, true))
        ->capture_default_str();
    add_data_options(*cmd, a->data_options);
    cmd->add_flag("--force", a->force, "Overwrite existing outputs");
    cmd->add_flag("--quiet", a->quiet, "No progress lines");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli

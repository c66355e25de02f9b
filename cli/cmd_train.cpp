// `tdbn train`: train one TDBN variant on a data folder and write a .tdbn model.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "core/atomic_file.h"
#include "data_options.h"
#include "gait/gait_training.h"
#include "option_checks.h"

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

int run(const TrainArgs& a) {
    Variant variant = Variant::kOriginal;
    if (!variant_parse(a.variant, variant))
        return report_error("unknown variant '" + a.variant + "' (original, r, s, rs)");
    auto cfg = config_with_options(a.config, a.data_options);
    if (!cfg) return report_error(cfg.error().message);
    const GaitConfig& config = cfg.value();
    if (auto st = output_allowed(a.out, a.force); !st) return report_error(st.error().message);
    if (!a.log.empty())
        if (auto st = output_allowed(a.log, a.force); !st) return report_error(st.error().message);
    auto set = training_set_load(a.data, config);
    if (!set) return report_error(set.error().message);
    for (const std::string& w : set.value().warnings) std::fprintf(stderr, "tdbn: %s\n", w.c_str());
    const bool tty = ::isatty(2);
    const std::vector<BodyPart>& body_parts = set.value().parts;
    const int parts = static_cast<int>(body_parts.size());
    std::vector<int> epoch_of(parts, -1);
    std::vector<double> err_of(parts, 0.0);
    int last_printed = -1;
    auto progress = [&](int layer, int unit, const EpochStats& s) {
        if (a.quiet || unit < 0) return;
        if (layer == 1) {
            epoch_of[unit] = s.epoch;
            err_of[unit] = s.recon_error;
            int done = epoch_of[0];
            for (int e : epoch_of) done = std::min(done, e);
            const int total = config.model.layer1.epochs;
            if (!tty && done / 20 == last_printed / 20 && done != total - 1) return;
            if (done == last_printed) return;
            last_printed = done;
            const double eta = s.seconds / (done + 1) * (total - done - 1);
            std::fprintf(stderr, "%slayer 1  epoch %3d/%d  recon", tty ? "\r" : "", done + 1,
                         total);
            for (int p = 0; p < parts; ++p)
                std::fprintf(stderr, " %s %.4f", body_parts[p].name.c_str(), err_of[p]);
            std::fprintf(stderr, "  ETA %.1f s%s", eta, (tty && done + 1 < total) ? "" : "\n");
        } else {
            const int total = config.model.layer2.epochs;
            if (!tty && s.epoch % 10 != 9 && s.epoch != total - 1) return;
            const double eta = s.seconds / (s.epoch + 1) * (total - s.epoch - 1);
            std::fprintf(
                stderr, "%slayer 2  epoch %3d/%d  prediction error %.5f  energy %.2f  ETA %.1f s%s",
                tty ? "\r" : "", s.epoch + 1, total, s.recon_error, s.free_energy, eta,
                (tty && s.epoch + 1 < total) ? "" : "\n");
        }
        std::fflush(stderr);
    };
    TrainingCurves curves;
    auto model = gait_train(set.value(), config, variant, a.seed, a.threads, progress, &curves);
    if (!model) return report_error(model.error().message + " (no model written)");
    // The model and the log appear together or not at all.
    FileTransaction outputs(a.force);
    if (auto st = outputs.add(a.out, model_file_encode(gait_model_to_file(model.value()))); !st)
        return report_error(st.error().message);
    if (!a.log.empty())
        if (auto st = outputs.add(a.log, curves_csv(curves, model.value().layout.part_names)); !st)
            return report_error(st.error().message + " (no model written)");
    if (auto st = outputs.commit(); !st) return report_error(st.error().message);
    std::printf("wrote %s: variant %s, seed %llu, gaits %s, layer 1 %.2f s, layer 2 %.2f s\n",
                a.out.c_str(), variant_name(variant), static_cast<unsigned long long>(a.seed),
                set.value().gaits.listed().c_str(), curves.layer1_seconds, curves.layer2_seconds);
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
    a->data_options.add_to(*cmd);
    cmd->add_flag("--force", a->force, "Overwrite existing outputs");
    cmd->add_flag("--quiet", a->quiet, "No progress lines");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli

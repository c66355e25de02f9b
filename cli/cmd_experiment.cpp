// `tdbn experiment`: train the four variants for several seeds on a described data set and
// write the report (engine/evaluation), with the figures drawn here as PNG and Figure 5 by
// tdbn-viewer.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/progress_line.h"
#include "data_options.h"
#include "evaluation/figures.h"
#include "evaluation/report.h"
#include "gait/training_progress.h"
#include "option_checks.h"
#include "report/figure_png.h"

namespace tdbn::cli {
namespace {

struct ExperimentArgs {
    std::string config, viewer;
    double viewer_timeout = 600;
    ExperimentOptions options;
    DataOptions data_options;
    bool force = false, quiet = false;
};

// tdbn-viewer beside this program (or `given`), or empty.
std::string find_viewer(const std::string& given) {
    namespace fs = std::filesystem;
    if (!given.empty()) return given;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec).parent_path();
    for (const fs::path& candidate : {self / "../viewer/tdbn-viewer", self / "tdbn-viewer"})
        if (!ec && fs::exists(candidate)) return candidate.lexically_normal().string();
    return "";
}

// Figure 5 from the viewer's offscreen renderer, run as a separate program (the command line
// links no GL), on the seed-1 models. Returns "" on success, else why not.
std::string contact_sheet(const ExperimentResults& r, const std::string& viewer_option,
                          double time_limit_s, bool force) {
    namespace fs = std::filesystem;
    const std::string viewer = find_viewer(viewer_option);
    if (viewer.empty()) return "tdbn-viewer was not found beside tdbn (build it, or pass --viewer)";
    const std::string& dir = r.options.out;
    std::vector<std::string> args{viewer, "--contact-sheet", dir + "/fig5_contact_sheet.png"};
    if (force) args.push_back("--force");  // the sheet of an earlier run, as the report
    for (Variant v : {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS}) {
        const std::string model = dir + "/models/" + variant_name(v) + "_seed1.tdbn";
        if (!fs::exists(model)) return model + " is missing";
        args.insert(args.end(), {"--model", model});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const auto code = child_run(
        [&] {
            ::execv(argv[0], argv.data());
            return 127;
        },
        time_limit_s);
    if (!code || code.value() != 0)
        return viewer + " failed (" + (code ? "see its message above" : code.error().message) + ")";
    return "";
}

int run(ExperimentArgs a) {
    auto cfg = config_with_options(a.config, a.data_options, a.options.data);
    if (!cfg) return report_error(cfg.error().message);
    const GaitConfig& config = cfg.value();
    if (auto st = output_folder_allowed(a.options.out); !st)
        return report_error("--out " + st.error().message);
    if (std::filesystem::is_directory(a.options.out))
        if (auto st = output_allowed(a.options.out + "/report.md", a.force); !st)
            return report_error(st.error().message);
    a.options.command_line = command_line();
    a.options.config_source = a.config;
    // Each run trains in a child process with its own copy of these (as they are here).
    ProgressLine line(::isatty(2) != 0);
    TrainingReports reports(config.model, static_cast<int>(config.parts.size()));
    const auto started = std::chrono::steady_clock::now();
    if (!a.quiet)
        a.options.progress = [&](const ExperimentProgress& p) {
            auto report = reports.on_epoch(p.layer, p.unit, p.stats);
            if (!report) return;
            const double now =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            if (p.run > 0) {  // the runs so far at their mean pace
                report->seconds_left =
                    std::max(0.0, p.began / p.run * (p.runs - p.run) - (now - p.began));
                report->left_of = "in the experiment";
            }
            report->stage = "run " + std::to_string(p.run + 1) + "/" + std::to_string(p.runs) +
                            " " + p.name + "  " + report->stage;
            std::fputs(line.update(*report, now).c_str(), stderr);
            std::fflush(stderr);
        };
    auto results = experiment_run(config, a.options);
    if (!results) return report_error(results.error().message);
    const ExperimentResults& r = results.value();
    std::vector<ReportFigure> figures;
    const std::string sheet = contact_sheet(r, a.viewer, a.viewer_timeout, a.force);
    figures.push_back({"fig5_contact_sheet.png",
                       "Figure 5, snapshots across the transitions (seed 1 of each variant, drawn "
                       "by `tdbn-viewer --contact-sheet`; " +
                           r.forward_name() + " with the commands at steps 100 and 200)",
                       sheet});
    for (const FigureData& f : experiment_figures(r)) {
        const Status st = figure_write_png(f, a.options.out + "/" + f.file);
        figures.push_back({f.file, f.caption, st ? "" : st.error().message});
    }
    if (auto st = experiment_write_report(r, figures); !st) return report_error(st.error().message);
    int root_runs = 0;
    for (const RunResult& x : r.runs) root_runs += x.root_motion;
    std::printf("wrote %s/report.md (%zu runs, %d of them with root motion, in %.1f s)\n",
                a.options.out.c_str(), r.runs.size(), root_runs, r.total_seconds);
    return 0;
}

}  // namespace

void register_experiment(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<ExperimentArgs>();
    a->options.out = "results";
    CLI::App* cmd = app.add_subcommand(
        "experiment", "The paper's evaluation over several seeds, on any described data set");
    cmd->add_option(
        "--config", a->config,
        "Configuration (JSON); default: the built-in reference values of configs/paper.json");
    cmd->add_option("--data", a->options.data, "Folder with the skeleton and motion files")
        ->required();
    add_data_options(*cmd, a->data_options);
    cmd->add_option("--seeds", a->options.seeds, "Seeds per variant (1..100)")
        ->check(bounded(1, 100, true))
        ->capture_default_str();
    cmd->add_option("--threads", a->options.threads, "Threads per training (1..64)")
        ->check(bounded(1, 64, true))
        ->capture_default_str();
    cmd->add_option("--stability-steps", a->options.stability_steps,
                    "Length of the stability run (300..100000 model steps)")
        ->check(bounded(300, kMaxSteps, true))
        ->capture_default_str();
    cmd->add_option("--out", a->options.out, "Output folder")->capture_default_str();
    cmd->add_option("--viewer", a->viewer,
                    "tdbn-viewer, for the contact sheet (default: found beside tdbn)");
    cmd->add_option("--viewer-timeout", a->viewer_timeout,
                    "Seconds the contact sheet's viewer may take; then it is stopped and the "
                    "report is written without the sheet (1..86400)")
        ->check(bounded(1, 86400))
        ->capture_default_str();
    cmd->add_flag("--force", a->force, "Overwrite an existing report");
    cmd->add_flag("--quiet", a->quiet, "No progress line");
    cmd->add_flag("!--no-root-motion", a->options.root_motion,
                  "Leave out the root-motion extension runs");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli

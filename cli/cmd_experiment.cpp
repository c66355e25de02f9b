// `tdbn experiment`: train the four variants for several seeds and write the report.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "experiment.h"

namespace tdbn::cli {
namespace {

struct ExperimentArgs {
    std::string config;
    ExperimentOptions options;
    bool force = false;
};

int run(ExperimentArgs a) {
    auto cfg = a.config.empty() ? Result<GaitConfig>(GaitConfig{}) : gait_config_load(a.config);
    if (!cfg) return report_error(cfg.error().message);
    if (!a.force && std::filesystem::exists(a.options.out + "/report.md"))
        return report_error(a.options.out + "/report.md: already exists (use --force to overwrite)");
    auto results = experiment_run(cfg.value(), a.options);
    if (!results) return report_error(results.error().message);
    if (auto st = experiment_write_report(results.value()); !st) return report_error(st.error().message);
    std::printf("wrote %s/report.md (%zu runs and %zu with root motion in %.1f s)\n", a.options.out.c_str(),
                results.value().runs.size(), results.value().root_runs.size(), results.value().total_seconds);
    return 0;
}

}  // namespace

void register_experiment(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<ExperimentArgs>();
    a->options.out = "results";
    CLI::App* cmd = app.add_subcommand("experiment", "Reproduce the paper's evaluation over several seeds");
    cmd->add_option("--config", a->config, "Configuration (JSON); default: the built-in reference values of configs/paper.json");
    cmd->add_option("--data", a->options.data, "Folder with the skeleton and motion files")->required();
    cmd->add_option("--seeds", a->options.seeds, "Seeds per variant (1..N)")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_option("--threads", a->options.threads, "Threads per training")->check(CLI::Range(1, 64))->capture_default_str();
    cmd->add_option("--stability-steps", a->options.stability_steps, "Length of the stability run")->check(CLI::Range(300, 10000000))->capture_default_str();
    cmd->add_option("--out", a->options.out, "Output folder")->capture_default_str();
    cmd->add_option("--viewer", a->options.viewer, "tdbn-viewer, for the contact sheet (default: found beside tdbn)");
    cmd->add_flag("--force", a->force, "Overwrite an existing report");
    cmd->add_flag("!--no-root-motion", a->options.root_motion, "Leave out the root-motion extension runs");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli

#pragma once
// `tdbn experiment`: the paper's evaluation (method.md section 8) over several seeds.
// Each (variant, seed) is trained in a child process, so its peak memory is its own; the parent
// then runs the bifurcation tests both ways, the 10,000-step stability run and the held-out
// prediction error, and writes the report (experiment_report.cpp).

#include <string>
#include <vector>

#include "gait/gait_training.h"
#include "metrics/gait_metrics.h"

namespace tdbn::cli {

struct ExperimentOptions {
    std::string data, out;
    int seeds = 5;
    int threads = 2;
    int stability_steps = 10000;
    int stability_period = 150;
    std::string viewer;  // tdbn-viewer for Figure 5; empty: look beside this program
    bool root_motion = true;  // also train the original variant with root motion (the extension)
};

// The original variant trained with root motion (method.md section 2, extension), one seed.
struct RootMotionRun {
    std::uint64_t seed = 0;
    double walk_speed = 0, run_speed = 0;  // m/s on walk-run-walk: steps 50-100 and 250-299; 150-200
    FootSkating skating;                   // walk-run-walk, with its own root motion
    double smoothness_mean = 0;            // Table 1 mean, definition A
    double heading_drift = 0;              // degrees turned over the 300 steps
    int resp_walk_to_run = -1, resp_run_to_walk = -1;
};

struct RunResult {
    Variant variant = Variant::kOriginal;
    std::uint64_t seed = 0;
    double layer1_seconds = 0, layer2_seconds = 0;
    double rss_layer1_mb = 0, rss_peak_mb = 0;  // process high-water marks at the end of each stage
    TrainingCurves curves;
    Smoothness wrw, rwr;                        // walk-run-walk and run-walk-run, 300 steps
    int resp_walk_to_run = -1, resp_run_to_walk = -1;        // walk-run-walk at steps 100 and 200
    int resp_rwr_run_to_walk = -1, resp_rwr_walk_to_run = -1;  // run-walk-run
    Stability stability;                        // cycle amplitude / data's, all and settled strides
    FootSkating skating;                        // walk-run-walk, in place (the model has no root motion)
    double heldout_error = 0;
    Motion wrw_motion;
    std::vector<int> wrw_labels;
};

struct ExperimentResults {
    GaitConfig config;
    ExperimentOptions options;
    std::vector<RunResult> runs;        // variant-major, then seed
    std::vector<RootMotionRun> root_runs;  // empty unless options.root_motion
    double data_walk_speed = 0, data_run_speed = 0;  // m/s, mean over the training files
    double data_cycle_amplitude = 0;    // mean foot RX cycle amplitude of the training data, degrees
    FootSkating data_skating, data_skating_in_place;  // training files at the step rate, frame-weighted
    Smoothness data_smoothness;         // Table 1 channels over each training file at the step rate, mean over files
    double data_heldout_frames = 0;
    double total_seconds = 0;
    Skeleton skeleton;
};

// Trains and evaluates everything; progress lines go to stderr.
Result<ExperimentResults> experiment_run(const GaitConfig& config, const ExperimentOptions& options);

// Writes report.md, summary.json, runs.csv, curves/*.csv and the figures into options.out.
Status experiment_write_report(const ExperimentResults& results);

}  // namespace tdbn::cli

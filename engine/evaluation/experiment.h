#pragma once
// The paper's evaluation (method.md section 8) on any described data set, over several seeds.
// For every variant and seed a model is trained in a child process (so its peak memory is its
// own), then generated from: the bifurcation test between the first two gaits both ways (the
// paper's walk-run-walk and run-walk-run), a switch between every further pair of gaits and
// back (so every ordered pair of gaits is a transition), the long stability run cycling
// through every gait, foot skating, and the one-step prediction error and the model's own
// recognition of the held-out clips (when the data names any), and the longest hesitation of a
// leg in the stability run. With `root_motion`, the
// original variant is trained again with root-motion channels (the extension), per seed.
// Every rule that depends on the data (recogniser window, settled strides) comes from the
// training clips' own cadence (metrics/gait_cycles.h).

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "evaluation/analysis_figures.h"
#include "evaluation/style_figures.h"
#include "gait/gait_training.h"
#include "metrics/foot_contact.h"
#include "metrics/gait_cycles.h"
#include "metrics/gait_recogniser.h"
#include "metrics/smoothness.h"

namespace tdbn {

// Where an experiment is: run `run` (0-based) of `runs`, its name ("original_seed3"), begun
// `began` seconds after the experiment began, and one epoch report of its training (the
// arguments of a TrainingProgress call).
struct ExperimentProgress {
    int run = 0, runs = 0;
    std::string name;
    double began = 0;
    int layer = 0, unit = 0;
    EpochStats stats;
};

struct ExperimentOptions {
    std::string data, out;
    int seeds = 5;
    int threads = 2;
    int stability_steps = 10000;
    int stability_period = 150;
    bool root_motion = true;    // also train the original variant with root motion
    std::string command_line;   // the exact command that ran, for the report
    std::string config_source;  // the configuration file, or empty for the built-in reference
    // Called for every epoch report of every run's training (in the run's child process); may be
    // empty.
    std::function<void(const ExperimentProgress&)> progress;
};

// A command change in a test script and the steps until the generated motion was recognised as
// the new gait (-1: never).
struct Transition {
    std::string test;                // e.g. "walk-run-walk"
    int from = 0, to = 1, at = 100;  // gaits, and the step of the change
    int steps = -1;
};

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// One trained model (a variant and a seed, in place or with root motion) and its figures.
// Figures a kind of run does not measure are kNotMeasured.
struct RunResult {
    Variant variant = Variant::kOriginal;
    bool root_motion = false;
    std::uint64_t seed = 0;
    double layer1_seconds = 0, layer2_seconds = 0;
    double rss_layer1_mb = 0, rss_peak_mb = 0;  // process high-water marks at the end of each stage
    TrainingCurves curves;
    Smoothness forward, mirror;  // gait 0-1-0 and 1-0-1, 300 steps, switches at 100 and 200
    std::vector<Transition> transitions;
    Stability stability;
    FootSkating skating;                  // on the forward test (in place unless root motion)
    std::vector<double> speed;            // per gait of the forward test, m/s (root motion)
    double heading_drift = kNotMeasured;  // degrees turned over the forward test (root motion)
    double heldout_error = kNotMeasured;
    RecognitionFigures recognition;  // the model's own analysis of the held-out clips (in place)
    double hesitation_steps = kNotMeasured;  // longest still leg in the stability run (in place)
    std::vector<double> stride_period;  // per gait held alone (300 steps after 60), model steps
    // On the ground (synthesis/locomotion.h: the model's default travel, feet planted by IK):
    FootSkating ground_skating;        // the forward test placed on the ground
    std::vector<double> ground_speed;  // per gait of the forward test, m/s
    double turn_error = kNotMeasured;  // |travel direction turned - 90| deg, scripted quarter turn
    // With styles or a learned turn (style_figures_apply): per cell, the confusion matrices, the
    // turn response.
    StyleFigures styles;
    Motion forward_motion;
};

// The captured data's own figures, by the definitions the models are measured with.
struct DataReference {
    std::vector<double> stride_period;  // per gait, steps at the model's rate
    CadenceRules rules;
    double cycle_amplitude = 0;             // mean foot RX stride amplitude, degrees
    std::vector<double> speed;              // per gait, m/s
    FootSkating skating, skating_in_place;  // frame-weighted over the training clips (toe heights:
                                            // their median, highest, lowest)
    Smoothness smoothness;                  // Table 1 channels, mean over the training clips
    int held_out_clips = 0, held_out_frames = 0;
    RecognitionFigures
        centroid_recognition;  // the nearest-centroid recogniser on the held-out clips
    int hesitation_steps = 0;  // longest still leg in any training clip
    // With styles or a learned turn: each gait and style's clips, stride and path speed, and the
    // turns the clips of the first gait make.
    std::vector<StyleCell> cells;
    TurnRange turns;
};

struct ExperimentResults {
    GaitConfig config;
    ExperimentOptions options;
    GaitVocabulary gaits, styles;
    Skeleton skeleton;
    std::vector<std::string> warnings;  // e.g. clips that do not fit the skeleton
    DataReference data;
    std::vector<RunResult> runs;  // in place: variant-major, then seed; then root motion
    double total_seconds = 0;

    // The name of a forward test: "walk-run-walk".
    std::string forward_name() const;
    std::string mirror_name() const;
};

// Trains and evaluates everything; progress lines go to stderr. Fails with a message naming the
// file or key when the data cannot be read, and when training fails.
Result<ExperimentResults> experiment_run(const GaitConfig& config,
                                         const ExperimentOptions& options);

// Whether `config` describes the paper's data (subject 35's reference split), so that the
// paper's figures apply.
bool experiment_uses_reference_data(const GaitConfig& config);

}  // namespace tdbn

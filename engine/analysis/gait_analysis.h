#pragma once
// Gait inference with the trained model itself (the paper's "analysis" half): which of the
// model's gaits a captured clip shows, step by step, and how well the model explains it.
//   1. the clip as the model sees it (analysis/clip_observation.h),
//   2. per step and gait, the error of the model's k-step mean-field rollout under that gait's
//      command against the observed continuation (analysis/gait_evidence.h),
//   3. log-evidence l_s(g) = -evidence_scale * rollout_error(g, s), smoothed over time by the
//      forward pass of a switching prior (analysis/switching_filter.h) into a posterior,
//   4. the recognised gait per step (the posterior's largest), the switch points (where it
//      changes), and the novelty score: the one-step prediction error under the recognised gait.
// A model with styles is analysed over every pair of gait and style (g, k) (hypothesis
// g * styles + k) as one switching state; the gait and the style posteriors are its marginals.
// Latency: the posterior of step s needs the clip up to step s + k - 1, so a live display trails
// the clip by k - 1 steps ((k - 1) / 40 s at the reference rate).
// The defaults were chosen on the reference training split alone, leaving one walk and one run
// out at a time (each analysed, alone and spliced, by a model trained without them), never on the
// held-out clips that the tests and the report judge: tests/analysis/selection says how, prints
// the figures, and fails when these defaults are not its choice.

#include <string>
#include <vector>

#include "analysis/clip_observation.h"
#include "analysis/gait_evidence.h"
#include "gait/gait_model.h"

namespace tdbn {

struct GaitAnalysisOptions {
    int rollout_steps = 1;             // k
    double evidence_scale = 500;       // log-evidence per unit of mean squared error per unit
    double switch_probability = 1e-4;  // r: per step, of leaving the current gait
};

// A change of the recognised gait: at `step` it is `to`, before it `from`.
struct GaitSwitch {
    int step = 0, from = 0, to = 0;
};

struct GaitAnalysis {
    double step_rate = 40;
    int first_step = 3;     // the first step with evidence (the model's history)
    int latency_steps = 0;  // k - 1
    GaitEvidence evidence;
    Eigen::MatrixXd posterior;        // gaits x steps (uniform before first_step)
    Eigen::MatrixXd style_posterior;  // styles x steps; no rows without styles
    std::vector<int> gait;            // per step; -1 before first_step
    std::vector<int> style;           // per step; -1 before first_step, 0 without styles
    std::vector<double>
        prediction_error;  // per step, under the recognised gait; NaN before first_step
    std::vector<GaitSwitch> switches;
    std::vector<GaitSwitch> style_switches;  // the same on the style axis (from/to: styles)

    int steps() const { return static_cast<int>(gait.size()); }
    // Share of the steps from first_step on recognised as each gait.
    std::vector<double> gait_shares() const;
    // The same for each style (empty without styles).
    std::vector<double> style_shares() const;
    // Mean prediction error over the steps that have one.
    double mean_prediction_error() const;
};

// Checks the options (rollout_steps in 1..1000, switch_probability in [0, 1), evidence_scale > 0);
// the message names the option.
Status gait_analysis_options_validate(const GaitAnalysisOptions& options);

// Most model steps one analysis may compute (the clips' steps x gaits x rollout length): a bound
// on the time and memory one request can take.
inline constexpr double kMaxAnalysisModelSteps = 2e7;

// The model steps analysing `steps` steps of `hypotheses` commands (gaits, or gaits x styles)
// with `options` computes.
double gait_analysis_cost(int steps, int hypotheses, const GaitAnalysisOptions& options);

// The commands gait_analyse tries for `model`: its gaits, or every gait with every style.
int gait_analysis_hypotheses(const GaitModel& model);

// The control values the clip itself gives each step (control_count x steps): a learned turn's
// input from the clip's own heading rate (ObservedClip::turn_rate), every other channel 0, to be
// added to each hypothesis's; empty when the clip has none.
Mat clip_turn_controls(const GaitModel& model, const ObservedClip& clip);

// Analyses an observed clip with the model's gaits (and styles), each under its own command.
GaitAnalysis gait_analyse(const GaitModel& model, const ObservedClip& clip,
                          const GaitAnalysisOptions& options = {});

// The steps of `analysis` from `begin` on whose recognised gait is `truth[s]` (truth[s] < 0:
// not counted), as a share; the figure the tests and the report give.
double gait_analysis_accuracy(const GaitAnalysis& analysis, const std::vector<int>& truth,
                              int begin);
// The same for the recognised style.
double style_analysis_accuracy(const GaitAnalysis& analysis, const std::vector<int>& truth,
                               int begin);

}  // namespace tdbn

#pragma once
// How well a trained model, with each gait's command clamped, explains an observed clip.
// For every start step s >= H (the model's history) and gait g, the mean-field rollout of
// method.md section 7 is started from the OBSERVED history o_{s-H} .. o_{s-1}:
//   q_s = sigmoid((b + A [o_{s-3}; o_{s-2}; o_{s-1}] + W y_g) / T),  q_{s+1} from [o_{s-2};
//   o_{s-1}; q_s], ...
// for k steps, and compared with the observed continuation o_s .. o_{s+k-1}:
//   rollout_error(g, s) = mean over j < k and over the units of (o_{s+j} - q_{s+j})^2
//   one_step_error(g, s) = the same for j = 0 alone (the novelty score: how well the model
//                          predicts this motion one step ahead)
// Near the end of the clip the window is cut short at the last step.
//
// The measure, in method terms. The observed features are probabilities, not binary states,
// so the Bernoulli log-likelihood of o_s under q_s is dominated by the entropy of o_s itself, the
// same under every command: the history dominates, and the walk and run commands' one-step
// log-likelihoods differ by about 1.6 % per step (leave-one-pair-out on the training split:
// 81 % of steps right, 95 % after the switching prior). The squared error in the same feature
// space differs by 10 to 30 % between the commands (held-out walks: 0.0058-0.0082 under walk,
// 0.0072-0.0092 under run), and with the switching prior recognises 99.8 % of the steps of
// left-out training clips, spliced ones included. Rollouts (k > 1) separate single steps better
// before smoothing (steps of left-out clips right by the smaller error alone: k = 1 88 %,
// k = 10 96 %, k = 20 97 %), but successive windows overlap, so their evidence is correlated and
// the prior gains less from it, and near a switch a window mixes both gaits for k steps, which
// delays detection (k = 20: more than 15 steps late on some spliced clips). The default is
// therefore k = 1 (analysis/gait_analysis.h says how it was chosen). Latency: the evidence for step
// s needs the clip up to step s + k - 1, so it trails the clip by k - 1 steps; with k = 1 the
// posterior of a step uses that step and its history only.
//
// Batched: the rollouts of a block of start steps under every gait are the columns of one state
// matrix, so each rollout step is one matrix product (top_layer_predict) over all of them.

#include "models/tdbn.h"

namespace tdbn {

struct GaitEvidence {
    int history = 3, rollout_steps = 1;
    Eigen::MatrixXd rollout_error;   // gaits x steps; NaN for steps < history
    Eigen::MatrixXd one_step_error;  // gaits x steps; NaN for steps < history
};

// `observed`: hidden_count x steps (analysis/clip_observation.h); `controls`: control_channels
// x gaits, the control values of each gait's command; `temperature`: the generation
// temperature. `rollout_steps` >= 1 (1: the one-step error alone). `step_controls`
// (control_channels x steps, or empty) is added to every gait's controls at each step of every
// rollout (the column of the clip's step that the rollout step predicts): inputs read from the
// clip itself, such as a learned turn's.
GaitEvidence gait_evidence(const TopLayer& top, const Mat& observed, const Mat& controls,
                           Real temperature, int rollout_steps, const Mat& step_controls = {});

}  // namespace tdbn

#pragma once
// A posterior over the gaits per step, smoothed over time with a switching prior: the forward
// pass of a hidden Markov model whose state is the gait being performed. From one step to the
// next the gait stays with probability 1 - r and switches to each other gait with r / (K - 1):
//   alpha_0 = uniform,   alpha_s(g) ∝ exp(l_s(g)) sum_h alpha_{s-1}(h) P(h -> g)
// where l_s(g) is the log-evidence of step s under gait g. The pass is causal (a step's posterior
// uses the evidence up to that step only) and runs in log space, so evidence of any size is safe.

#include <Eigen/Core>

namespace tdbn {

// `log_evidence`: gaits x steps; a column with a NaN is a step without evidence (the prior
// carried forward). `switch_probability` in [0, 1). Returns the filtered posterior, gaits x steps,
// each column summing to 1.
Eigen::MatrixXd switching_filter(const Eigen::MatrixXd& log_evidence, double switch_probability);

}  // namespace tdbn

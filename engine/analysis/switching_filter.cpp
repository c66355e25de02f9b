#include "analysis/switching_filter.h"

#include <cmath>

namespace tdbn {

Eigen::MatrixXd switching_filter(const Eigen::MatrixXd& log_evidence, double switch_probability) {
    const Eigen::Index gaits = log_evidence.rows(), steps = log_evidence.cols();
    Eigen::MatrixXd posterior(gaits, steps);
    if (gaits == 0) return posterior;
    const double stay = 1 - switch_probability,
                 move = gaits > 1 ? switch_probability / static_cast<double>(gaits - 1) : 0;
    Eigen::VectorXd belief = Eigen::VectorXd::Constant(gaits, 1.0 / static_cast<double>(gaits));
    Eigen::VectorXd log_belief(gaits);
    for (Eigen::Index s = 0; s < steps; ++s) {
        // Predict: each gait keeps `stay` of its mass and hands `move` to every other gait.
        const double total = belief.sum();
        const Eigen::VectorXd prior =
            (stay - move) * belief + Eigen::VectorXd::Constant(gaits, move * total);
        const auto evidence = log_evidence.col(s);
        if (!evidence.allFinite()) {
            belief = prior / prior.sum();
        } else {
            log_belief = prior.array().log() + evidence.array();
            belief = (log_belief.array() - log_belief.maxCoeff()).exp();
            belief /= belief.sum();
        }
        posterior.col(s) = belief;
    }
    return posterior;
}

}  // namespace tdbn

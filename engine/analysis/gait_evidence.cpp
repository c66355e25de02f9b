#include "analysis/gait_evidence.h"

#include <algorithm>
#include <limits>

namespace tdbn {
namespace {

// Start steps per block: the state matrix of a block (history * visible x block * gaits) stays
// within the cache, and memory does not grow with the clip.
constexpr int kBlockSteps = 256;

}  // namespace

GaitEvidence gait_evidence(const TopLayer& top, const Mat& observed, const Mat& controls,
                           Real temperature, int rollout_steps, const Mat& step_controls) {
    const int history = top.history, nv = top.visible_count();
    const int steps = static_cast<int>(observed.cols()), gaits = static_cast<int>(controls.cols());
    GaitEvidence e;
    e.history = history;
    e.rollout_steps = std::max(rollout_steps, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.rollout_error = Eigen::MatrixXd::Constant(gaits, steps, nan);
    e.one_step_error = Eigen::MatrixXd::Constant(gaits, steps, nan);
    Mat state, prediction, u;
    Eigen::VectorXd sum;
    Eigen::VectorXi count;
    for (int s0 = history; s0 < steps; s0 += kBlockSteps) {
        const int n = std::min(kBlockSteps, steps - s0), cols = n * gaits;
        // Column i * gaits + g: the rollout from start step s0 + i under gait g.
        state.resize(history * nv, cols);
        u.resize(cols, controls.rows());
        for (int i = 0; i < n; ++i)
            for (int g = 0; g < gaits; ++g) {
                const int col = i * gaits + g;
                for (int h = 0; h < history; ++h)
                    state.block(h * nv, col, nv, 1) = observed.col(s0 + i - history + h);
                u.row(col) = controls.col(g).transpose();
                if (step_controls.size()) u.row(col) += step_controls.col(s0 + i).transpose();
            }
        sum.setZero(cols);
        count.setZero(cols);
        const int horizon = std::min(e.rollout_steps, steps - s0);
        for (int j = 0; j < horizon; ++j) {
            // Rollout step j of the start step s is step s + j of the clip: its own inputs.
            if (j > 0 && step_controls.size())
                for (int i = 0; i < n; ++i)
                    for (int g = 0; g < gaits; ++g)
                        u.row(i * gaits + g) =
                            (controls.col(g) + step_controls.col(std::min(s0 + i + j, steps - 1)))
                                .transpose();
            prediction = top_layer_predict(top, state, u, temperature, state.bottomRows(nv));
            for (int i = 0; i < n && s0 + i + j < steps; ++i)
                for (int g = 0; g < gaits; ++g) {
                    const int col = i * gaits + g;
                    const double err =
                        static_cast<double>(
                            (prediction.col(col) - observed.col(s0 + i + j)).squaredNorm()) /
                        nv;
                    sum[col] += err;
                    ++count[col];
                    if (j == 0) e.one_step_error(g, s0 + i) = err;
                }
            if (j + 1 < horizon) {
                if (history > 1)
                    state.topRows((history - 1) * nv) = state.bottomRows((history - 1) * nv).eval();
                state.bottomRows(nv) = prediction;
            }
        }
        for (int i = 0; i < n; ++i)
            for (int g = 0; g < gaits; ++g)
                e.rollout_error(g, s0 + i) = sum[i * gaits + g] / count[i * gaits + g];
    }
    return e;
}

}  // namespace tdbn

// The gait evidence (analysis/gait_evidence.h): the batched rollouts against the generator's.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "analysis/clip_observation.h"
#include "analysis/clip_splice.h"
#include "analysis/gait_analysis.h"
#include "analysis/gait_prediction.h"
#include "analysis/switching_filter.h"
#include "core/random.h"
#include "gait/gait_training.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"
#include "support/bundled_models.h"
#include "synthesis/gait_generator.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::bundled_original;

namespace {

Mat gait_controls(const GaitModel& m) {
    Mat c(m.gaits.count() - 1, m.gaits.count());
    Vec u(m.gaits.count() - 1);
    for (int g = 0; g < m.gaits.count(); ++g) {
        gait_command_controls(GaitCommand::single(g), m.gaits.count(), u);
        c.col(g) = u;
    }
    return c;
}

}  // namespace

TEST_CASE("gait evidence: the batched rollouts are the generator's one-sample rollouts") {
    const GaitModel& m = bundled_original();
    const TopLayer& top = m.network.top;
    const int nv = top.visible_count(), steps = 300, k = 6;
    Rng rng(7);
    Mat observed(nv, steps);
    for (Eigen::Index i = 0; i < observed.size(); ++i)
        observed.data()[i] = static_cast<Real>(rng.uniform());
    const Mat controls = gait_controls(m);
    const Real t = m.config.generation.temperature;
    // Without inputs from the clip, and with one that changes at every step (as a learned turn's
    // heading rate does): each rollout step takes the clip's input at the step it predicts.
    Mat per_step(controls.rows(), steps);
    for (Eigen::Index i = 0; i < per_step.size(); ++i)
        per_step.data()[i] = static_cast<Real>(rng.uniform() - 0.5);
    for (const Mat& step_controls : {Mat(), per_step}) {
        CAPTURE(step_controls.size());
        const GaitEvidence e = gait_evidence(top, observed, controls, t, k, step_controls);
        CHECK(std::isnan(e.rollout_error(0, top.history - 1)));
        TopLayerScratch scratch = top_layer_scratch(top);
        Vec x(top.conditioning_count()), p(nv), u(controls.rows());
        // Start steps 3..258 are the first block of 256, 259 on the second.
        for (int s : {top.history, 17, 258, 259, 260, steps - 3, steps - 1})
            for (int g = 0; g < m.gaits.count(); ++g) {
                for (int h = 0; h < top.history; ++h)
                    x.segment(h * nv, nv) = observed.col(s - top.history + h);
                double sum = 0, first = 0;
                int n = 0;
                for (int j = 0; j < k && s + j < steps; ++j, ++n) {
                    u = controls.col(g);
                    if (step_controls.size()) u += step_controls.col(s + j);
                    top_layer_predict_into(top, x, u, t, scratch, p);
                    const double err =
                        static_cast<double>((p - observed.col(s + j)).squaredNorm()) / nv;
                    if (j == 0) first = err;
                    sum += err;
                    x.head((top.history - 1) * nv) = x.tail((top.history - 1) * nv).eval();
                    x.tail(nv) = p;
                }
                CHECK(e.one_step_error(g, s) == doctest::Approx(first).epsilon(1e-5));
                CHECK(e.rollout_error(g, s) == doctest::Approx(sum / n).epsilon(1e-5));
            }
    }
}

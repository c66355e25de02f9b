// Predicted frames (analysis/gait_prediction.h): the one-step prediction decoded into the
// modelled channels, the rest observed.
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

TEST_CASE(
    "predicted frames: the one-step prediction decoded into the modelled channels, the rest "
    "observed") {
    const GaitModel& m = bundled_original();
    const Motion generated =
        generate_motion(m, std::vector<GaitCommand>(80, GaitCommand::single(1)));
    const ObservedClip obs =
        clip_observe_model_motion(m, motion_resample(m.skeleton, generated, m.fps));
    REQUIRE(obs.steps() == 80);
    CHECK(obs.frames.values.col(20).isApprox(generated.values.col(20)));
    std::vector<int> gait(80, 1);
    gait[30] = -1;
    const Motion predicted = predicted_frames(m, obs, gait);
    REQUIRE(predicted.frame_count() == 80);
    const TopLayer& top = m.network.top;
    const int nv = top.visible_count();
    TopLayerScratch scratch = top_layer_scratch(top);
    Vec x(top.conditioning_count()), p(nv), u(1), f(m.layout.feature_count());
    u[0] = 1;
    for (int h = 0; h < top.history; ++h)
        x.segment(h * nv, nv) = obs.hidden.col(40 - top.history + h);
    top_layer_predict_into(top, x, u, m.config.generation.temperature, scratch, p);
    tdbn_decode_into(m.network, p, f);
    for (int k = 0; k < m.layout.feature_count(); ++k) {
        const double want = m.normaliser.is_constant(k)
                                ? m.normaliser.mean[k]
                                : f[k] * m.normaliser.sd[k] + m.normaliser.mean[k];
        CHECK(predicted.values(m.layout.channel[static_cast<std::size_t>(k)], 40) ==
              doctest::Approx(want).epsilon(1e-4));
    }
    const int tx = m.skeleton.find_channel("root", Channel::kTx);
    CHECK(predicted.values(tx, 40) == obs.frames.values(tx, 40));
    CHECK(predicted.values.col(30).isApprox(obs.frames.values.col(30)));  // no gait: observed
    CHECK(predicted.values.col(2).isApprox(obs.frames.values.col(2)));    // before the history
    CHECK(!predicted.values.col(41).isApprox(obs.frames.values.col(41)));
}

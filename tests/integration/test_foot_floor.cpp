// Feet on the floor (issue 23): every bundled model through walk-run-walk, measured on the BVH
// that `tdbn generate --out x.bvh` writes (the same calls, the text parsed back), against the
// captured training data measured the same way. The floor is at height 0 in both.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>

#include "gait/gait_training.h"
#include "metrics/foot_contact.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "support/bundled_models.h"
#include "support/foot_floor.h"
#include "synthesis/locomotion.h"
#include "synthesis/script_generation.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::bundled_model;
using tdbn::test::foot_heights_add;
using tdbn::test::FootHeights;
using tdbn::test::generated_bvh;
using tdbn::test::kBundledModels;

TEST_CASE(
    "feet on the floor: every bundled model's walk-run-walk BVH keeps toe tips on the floor, "
    "ankles at the data's stance height and skates no more than the data") {
    const auto dir = test::cmu_dir();
    if (!dir) return;
    auto set = training_set_load(*dir + "/35", GaitConfig{});
    REQUIRE(set.ok());
    const Skeleton& s = set.value().skeleton;
    FootHeights data;
    double skating = 0, frames = 0;
    for (const Motion& clip : set.value().clips.motions) {
        foot_heights_add(s, clip, data);
        // Skating at the model's step rate, as the experiment measures the data.
        const Motion at_step_rate = motion_resample(s, clip, 40.0);
        skating += foot_skating(s, at_step_rate, false).speed * at_step_rate.frame_count();
        frames += at_step_rate.frame_count();
    }
    skating /= frames;
    std::printf(
        "data (%d training clips): lowest ankle %.1f cm (in stance %.1f cm), toe joint %.1f cm, "
        "toe tip %.1f cm; toe speed in contact %.3f m/s\n",
        set.value().clips.size(), 100 * data.ankle, 100 * data.ankle_stance, 100 * data.toe,
        100 * data.tip, skating);
    for (const char* name : kBundledModels) {
        INFO("model " << std::string(name));
        const GaitModel m = bundled_model(name);
        const BvhData bvh = generated_bvh(m, name);
        FootHeights h;
        foot_heights_add(bvh.skeleton, bvh.motion, h);
        const FootSkating f = foot_skating(bvh.skeleton, bvh.motion, false);
        auto walk = Locomotion::create(m, LocomotionOptions{});
        REQUIRE(walk.ok());
        std::printf("%-20s heel height from its stance %.1f cm\n", name,
                    100 * walk.value().heel_height());
        std::printf(
            "%-20s lowest ankle %.1f cm, toe joint %.1f cm, toe tip %.1f cm; toe speed in contact "
            "%.3f m/s\n",
            name, 100 * h.ankle, 100 * h.toe, 100 * h.tip, f.speed);
        CHECK(h.tip >= -0.005);
        CHECK(h.ankle >= data.ankle_stance - 0.01);
        CHECK(h.toe >= -0.005);
        CHECK(f.speed <= skating);
    }
}

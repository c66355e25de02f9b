// Splices and switch delays (analysis/clip_splice.h) on known labels.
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

TEST_CASE("splices and switch delays on known labels") {
    Motion a, b;
    a.values = Eigen::MatrixXd::Constant(2, 10, 1.0);
    b.values = Eigen::MatrixXd::Constant(2, 5, 2.0);
    const Motion s = motion_splice(a, 4, b);
    REQUIRE(s.frame_count() == 9);
    CHECK(s.values(0, 3) == 1.0);
    CHECK(s.values(0, 4) == 2.0);
    CHECK(splice_step(4, 3) == 2);
    CHECK(splice_step(6, 3) == 2);
    CHECK(switch_detection_delay({-1, 0, 0, 1, 1, 0, 0, 0, 1, 1}, 7, 1) == 1);
    CHECK(switch_detection_delay({-1, 0, 0, 1, 1, 0, 0, 0, 1, 1}, 4, 1) == -1);
    CHECK(switch_detection_delay({-1, 1, 1, 1}, 2, 1) == kSwitchNotDetected);
    CHECK(switch_detection_delay({0, 0, 0, 0}, 2, 1) == kSwitchNotDetected);
}

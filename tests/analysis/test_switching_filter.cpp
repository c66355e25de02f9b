// The switching filter (analysis/switching_filter.h): the forward pass by hand.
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

TEST_CASE("switching filter: the forward pass by hand, no evidence, overwhelming evidence") {
    Eigen::MatrixXd l(2, 3);
    const double nan = std::nan("");
    l << 0, 0, nan, std::log(2.0), std::log(2.0), nan;
    const Eigen::MatrixXd p = switching_filter(l, 0.1);
    // Step 0: uniform prior times (1, 2). Step 1: prior 0.9 p0 + 0.1 (1 - p0), times (1, 2).
    CHECK(p(1, 0) == doctest::Approx(2.0 / 3));
    const double prior1 = 0.9 * (2.0 / 3) + 0.1 * (1.0 / 3);
    CHECK(p(1, 1) == doctest::Approx(2 * prior1 / (2 * prior1 + (1 - prior1))));
    // No evidence: the prior carried forward, which drifts towards uniform.
    CHECK(p(1, 2) == doctest::Approx(0.9 * p(1, 1) + 0.1 * p(0, 1)));
    CHECK(p.colwise().sum().isApprox(Eigen::RowVectorXd::Ones(3)));
    Eigen::MatrixXd huge(3, 2);
    huge << -1e6, -1e6, 0, -1e6, -1e6, 0;
    const Eigen::MatrixXd q = switching_filter(huge, 1e-4);
    CHECK(q.allFinite());
    CHECK(q(1, 0) == doctest::Approx(1.0));
    CHECK(q(2, 1) == doctest::Approx(1.0));
}

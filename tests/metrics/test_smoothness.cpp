// Smoothness (metrics/smoothness.h) on a sine with known answers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "metrics/smoothness.h"
#include "mocap/asf_reader.h"
#include "mocap/motion_convert.h"
#include "support/sine_motion.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::sine_motion;
using tdbn::test::tiny;

TEST_CASE("smoothness: SD of per-step change and SD of the angle, in radians") {
    const Skeleton s = tiny();
    const int c = s.find_channel("spine", Channel::kRx);
    const Motion m = sine_motion(s, c, 10.0, 40.0, 4000);
    auto r = smoothness_measure(s, m, {"spine.RX", "spine.RY"});
    REQUIRE(r.ok());
    const double a = 10.0 * std::numbers::pi / 180.0;
    // SD of a sine is A / sqrt(2); its per-step change is a sine of amplitude 2 A sin(pi / 40).
    CHECK(r.value().angle_sd[0] == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-3));
    CHECK(r.value().step_change_sd[0] ==
          doctest::Approx(2 * a * std::sin(std::numbers::pi / 40) / std::sqrt(2.0)).epsilon(1e-3));
    CHECK(r.value().step_change_sd[1] == 0.0);
    CHECK(r.value().mean_step_change_sd == doctest::Approx(r.value().step_change_sd[0] / 2));
    CHECK(!smoothness_measure(s, m, {"spine.RW"}).ok());
}

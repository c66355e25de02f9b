// Gait cycles (metrics/gait_cycles.h): amplitudes and responsiveness on known signals, and the
// stride period of a hip whose Euler angle wraps.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "metrics/gait_cycles.h"
#include "metrics/gait_recogniser.h"
#include "metrics/smoothness.h"
#include "mocap/asf_reader.h"
#include "mocap/motion_convert.h"
#include "support/sine_motion.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::sine_motion;
using tdbn::test::tiny;

namespace {

// Subject 35's skeleton and the flexion channels of its hips; nothing without the CMU data.
struct Subject35Hips {
    Skeleton skeleton;
    int left = -1, right = -1;
};
std::optional<Subject35Hips> subject35_hips() {
    auto dir = test::cmu_dir();
    if (!dir) return std::nullopt;
    auto s = asf_read(*dir + "/35/35.asf");
    REQUIRE(s.ok());
    Subject35Hips h{s.value()};
    h.left = rig_flexion_channel(h.skeleton, h.skeleton.rig().joint(Role::kLeftHip));
    h.right = rig_flexion_channel(h.skeleton, h.skeleton.rig().joint(Role::kRightHip));
    return h;
}

}  // namespace

TEST_CASE("cycle amplitudes and responsiveness on known signals") {
    const Skeleton s = tiny();
    const int c = s.find_channel("spine", Channel::kRx);
    const Motion m = sine_motion(s, c, 15.0, 45.0, 460);
    const auto amps = cycle_amplitudes(m, c, c, 20);
    REQUIRE(amps.size() == 9);
    for (const Cycle& a : amps) {
        CHECK(a.amplitude == doctest::Approx(30.0).epsilon(0.01));
        CHECK(a.end - a.begin == 45);
    }
    // A second, smaller hump per cycle splits cycles when segmenting on the channel itself, not
    // when segmenting on a clean reference channel of the same period.
    Motion humped = m;
    const int ref = s.find_channel("spine", Channel::kRy);
    for (int t = 0; t < humped.frame_count(); ++t) {
        humped.values(c, t) += 8.0 * std::sin(4 * std::numbers::pi * t / 45.0 + 1.0);
        humped.values(ref, t) = std::sin(2 * std::numbers::pi * t / 45.0);
    }
    CHECK(cycle_amplitudes(humped, c, ref, 20).size() == 9);
    CHECK(responsiveness_steps({0, 0, 1, 0, 1, 1, 1}, 0, 1, 3) == 4);
    CHECK(responsiveness_steps({0, 0, 1, 1}, 1, 1, 2) == 1);
    CHECK(responsiveness_steps({0, 0, 0}, 0, 1, 2) == -1);
}

TEST_CASE("stride period: one hip swinging about +-180 degrees counts as one stride, not two") {
    const auto hips = subject35_hips();
    if (!hips) return;
    const Skeleton& sk = hips->skeleton;
    const int left = hips->left, right = hips->right;
    REQUIRE(left >= 0);
    REQUIRE(right >= 0);
    Motion m = sine_motion(sk, right, 20.0, 33.0, 300);
    // The left hip the same swing about 185 degrees, as an Euler reader writes it: in (-180, 180]
    // (wrapped, its autocorrelation peaks at 17 steps).
    for (int t = 0; t < m.frame_count(); ++t) {
        const double a = 185.0 + m.values(right, t);
        m.values(left, t) = a > 180.0 ? a - 360.0 : a;
    }
    CHECK(stride_period_steps(sk, m) == doctest::Approx(33.0).epsilon(0.02));
}

TEST_CASE("stride period: hips that tremble but do not swing (a body standing still) have none") {
    const auto hips = subject35_hips();
    if (!hips) return;
    const Skeleton& sk = hips->skeleton;
    const int left = hips->left, right = hips->right;
    const auto both = [&](double amplitude) {
        Motion m = sine_motion(sk, right, amplitude, 33.0, 300);
        m.values.row(left) = -m.values.row(right);
        return stride_period_steps(sk, m);
    };
    CHECK(both(0.02) == -1);  // the autocorrelation alone would find 33 steps here
    CHECK(both(0.9) == -1);   // 1.8 degrees from end to end: below kMinStrideSwingDegrees
    CHECK(both(1.5) == doctest::Approx(33.0).epsilon(0.02));
    CHECK(both(20.0) == doctest::Approx(33.0).epsilon(0.02));
}

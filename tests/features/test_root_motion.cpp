// Root-motion channels (features/root_motion.h): a synthetic turning walk whose speed, heading
// rate and height are known, the integrator bringing the trajectory back from the channels, and
// the same on a real CMU walk and run.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "features/pose_features.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "test_support.h"

using namespace tdbn;

namespace {

// Integrates every `step`-th frame's root-motion channels of `m` and returns the final ground
// position, starting from the first frame's position and heading; `frame_out` gets the last frame.
Vec3 integrate(const RootChannels& root, const Motion& m, int step, Eigen::VectorXd& frame_out) {
    const Eigen::MatrixXd ch = root_motion_from_motion(root, m, step);
    RootIntegrator integ(root);
    frame_out = m.values.col(0);
    integ.reset(m.values(root.tx, 0), m.values(root.tz, 0),
                root_heading(root, {frame_out.data(), static_cast<std::size_t>(frame_out.size())}));
    for (int t = step; t < m.frame_count(); t += step) {
        frame_out = m.values.col(t);
        const Eigen::VectorXd c = ch.col(t);
        integ.apply({c.data(), 4}, step / m.fps,
                    {frame_out.data(), static_cast<std::size_t>(frame_out.size())});
    }
    return {integ.x(), 0, integ.z()};
}

}  // namespace

TEST_CASE(
    "root motion: a synthetic turning walk gives its speed, heading rate and height, and "
    "integrates back") {
    auto skel = asf_read(test::fixture("tiny.asf"));
    REQUIRE(skel.ok());
    const Skeleton& s = skel.value();
    auto root = root_channels_find(s);
    REQUIRE(root.ok());
    // 2 units/s forward while turning at 30 deg/s, a small sway in RZ, 120 fps, 4 s.
    const double fps = 120, speed = 2, rate = 30;
    Motion m;
    m.fps = fps;
    m.values = Eigen::MatrixXd::Zero(s.channel_count(), 480);
    double x = 0, z = 0;
    for (int t = 0; t < m.frame_count(); ++t) {
        const double h = rate * t / fps;
        m.values(root.value().tx, t) = x;
        m.values(root.value().ty, t) = 7 + 0.1 * std::sin(t * 0.2);
        m.values(root.value().tz, t) = z;
        m.values(s.find_channel("root", Channel::kRy), t) = h;
        m.values(s.find_channel("root", Channel::kRx), t) = 5 * std::sin(t * 0.1);
        const double hr = (h + 0.5 * rate / fps) * std::numbers::pi / 180;
        x += speed / fps * std::sin(hr);
        z += speed / fps * std::cos(hr);
    }
    const Eigen::MatrixXd ch = root_motion_from_motion(root.value(), m, 1);
    for (int t = 1; t + 1 < m.frame_count(); ++t) {
        CHECK(ch(0, t) == doctest::Approx(speed).epsilon(0.01));
        CHECK(std::abs(ch(1, t)) < 0.02);
        CHECK(ch(2, t) == doctest::Approx(rate).epsilon(0.01));
        CHECK(ch(3, t) == doctest::Approx(m.values(root.value().ty, t)));
    }
    // Back from the channels at the model's step (every third frame): same place, same heading.
    Eigen::VectorXd last;
    const Vec3 end = integrate(root.value(), m, 3, last);
    const int final_frame = (m.frame_count() - 1) / 3 * 3;
    const double path = speed * final_frame / fps;
    CHECK(std::hypot(end.x() - m.values(root.value().tx, final_frame),
                     end.z() - m.values(root.value().tz, final_frame)) < 0.01 * path);
    CHECK(root_heading(root.value(), {last.data(), static_cast<std::size_t>(last.size())}) ==
          doctest::Approx(rate * final_frame / fps).epsilon(0.01));  // 119 degrees
    // The sway survives the turn to the integrated heading, on the branch of Euler angles the
    // motion was on (RY past 90 degrees here).
    for (const Channel c : {Channel::kRx, Channel::kRy, Channel::kRz})
        CHECK(last[s.find_channel("root", c)] ==
              doctest::Approx(m.values(s.find_channel("root", c), final_frame)).epsilon(0.02));
}

TEST_CASE("root motion: a skeleton whose root cannot travel is refused by name") {
    auto skel = asf_read(test::fixture("tiny.asf"));
    REQUIRE(skel.ok());
    SkeletonDesc d = skel.value().describe();
    d.joints[0].channels = {Channel::kRx, Channel::kRy, Channel::kRz};
    auto fixed = skeleton_build(d, "fixed");
    REQUIRE(fixed.ok());
    auto r = root_channels_find(fixed.value());
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("TX, TY and TZ") != std::string::npos);
    auto layout = feature_layout_build(fixed.value(), {{"all", {"root", "thigh"}}}, true);
    CHECK_FALSE(layout.ok());
    auto no_root = feature_layout_build(skel.value(), {{"leg", {"thigh"}}}, true);
    REQUIRE_FALSE(no_root.ok());
    CHECK(no_root.error().message.find("no body part lists the root") != std::string::npos);
    auto with_root = feature_layout_build(skel.value(), {{"all", {"root", "thigh"}}}, true);
    REQUIRE(with_root.ok());
    CHECK(with_root.value().feature_count() == 3 + 2 + kRootMotionChannels);
    CHECK(feature_label(skel.value(), with_root.value(), 5) == "root.forward_speed");
    CHECK(feature_label(skel.value(), with_root.value(), 8) == "root.height");
}

TEST_CASE(
    "root motion on CMU 35: walk and run speeds, and the integrated path ends where the capture "
    "does") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    auto skel = asf_read(*dir + "/35/35.asf");
    REQUIRE(skel.ok());
    auto root = root_channels_find(skel.value());
    REQUIRE(root.ok());
    const double unit = skel.value().metres_per_unit();
    double walk_speed = 0, run_speed = 0;
    for (const char* file : {"35_01.amc", "35_17.amc"}) {
        auto m = amc_read(*dir + "/35/" + file, skel.value());
        REQUIRE(m.ok());
        const Motion& mo = m.value();
        const Eigen::MatrixXd ch = root_motion_from_motion(root.value(), mo, 3);
        (std::string(file) == "35_01.amc" ? walk_speed : run_speed) = ch.row(0).mean() * unit;
        Eigen::VectorXd last;
        const Vec3 end = integrate(root.value(), mo, 3, last);
        const int final_frame = (mo.frame_count() - 1) / 3 * 3;
        const double dx = mo.values(root.value().tx, final_frame) - mo.values(root.value().tx, 0);
        const double dz = mo.values(root.value().tz, final_frame) - mo.values(root.value().tz, 0);
        const double err = std::hypot(end.x() - mo.values(root.value().tx, final_frame),
                                      end.z() - mo.values(root.value().tz, final_frame));
        MESSAGE(std::string(file) << ": travelled " << std::hypot(dx, dz) * unit
                                  << " m, integration error " << err * unit << " m");
        CHECK(err < 0.02 * std::hypot(dx, dz));
    }
    MESSAGE("walk " << walk_speed << " m/s, run " << run_speed << " m/s");
    CHECK(walk_speed > 1.0);
    CHECK(walk_speed < 2.0);
    CHECK(run_speed > 1.5 * walk_speed);
}

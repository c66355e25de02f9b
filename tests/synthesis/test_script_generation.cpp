// Steering by a learned turn (issue 24) through script generation (synthesis/script_generation.h):
// the bundled style model, which turns by its own turn input, walks a heading script of left and
// right turns for 10,000 steps as `tdbn generate` places it: it stays on its feet, reaches every
// heading asked, keeps walking, and every turn it makes is asked of the model (the locomotion never
// rotates it).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/rotation.h"
#include "mocap/forward_kinematics.h"
#include "mocap/rig.h"
#include "support/bundled_models.h"
#include "synthesis/script_generation.h"

using namespace tdbn;

namespace {

// The heading script: hold each heading for `hold` steps, turning left and right by
// different amounts (degrees from the first facing), for `steps` steps.
std::string left_and_right(int steps, int hold, std::vector<double>& targets) {
    const double turns[] = {90, -45, 60, -120, 30, -60, 120, -90};
    std::string script = "0@0";
    double heading = 0;
    targets.assign(1, 0.0);
    for (int s = hold, k = 0; s < steps; s += hold, ++k) {
        heading += turns[k % 8];
        targets.push_back(heading);
        script += "," + std::to_string(heading) + "@" + std::to_string(s);
    }
    return script;
}

}  // namespace

TEST_CASE("a learned turn: 10,000 steps of left and right turns on the bundled style model") {
    const GaitModel m = test::bundled_model("bandai_styles");
    REQUIRE(m.config.turn_input);
    constexpr int kSteps = 10000, kHold = 250;
    std::vector<double> targets;
    ScriptGenerationOptions o;
    o.commands = "walk+normal@0,walk+exhausted@2500,walk+active@5000,walk+youthful@7500";
    o.headings = left_and_right(kSteps, kHold, targets);
    o.steps = kSteps;
    auto made = script_generate(m, o, "bandai_styles");
    REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
    const Motion& motion = made.value().motion;
    REQUIRE(motion.frame_count() == kSteps);
    CHECK(motion.values.allFinite());
    CHECK_FALSE(made.value().locomotion.edit_turn);

    // On its feet: the pelvis stays between 70 % and 115 % of its median height above the lower
    // foot, at every step.
    const Skeleton& s = m.skeleton;
    std::vector<Vec3> at(static_cast<std::size_t>(s.joint_count()));
    std::vector<Mat3> turned(at.size());
    const auto joint = [&](Role r) { return static_cast<std::size_t>(s.rig().joint(r)); };
    std::vector<double> height(kSteps);
    std::vector<double> heading(kSteps);
    // And no foot turns over: neither foot's world rotation changes by more than 90 degrees from
    // one step to the next (a stride pitches a foot by 40 at the most).
    std::array<Mat3, 2> foot_before;
    double foot_turn = 0;
    for (int t = 0; t < kSteps; ++t) {
        fk_pose(s, motion.frame(t), at, turned);
        for (int side = 0; side < 2; ++side) {
            const Mat3& now = turned[joint(side == 0 ? Role::kLeftAnkle : Role::kRightAnkle)];
            if (t > 0) {
                const Mat3 d = foot_before[static_cast<std::size_t>(side)].transpose() * now;
                foot_turn =
                    std::max(foot_turn, std::acos(std::clamp((d.trace() - 1) / 2, -1.0, 1.0)) *
                                            180 / 3.141592653589793);
            }
            foot_before[static_cast<std::size_t>(side)] = now;
        }
        const double foot =
            std::min(at[joint(Role::kLeftAnkle)].y(), at[joint(Role::kRightAnkle)].y());
        height[static_cast<std::size_t>(t)] = at[joint(Role::kPelvis)].y() - foot;
        const double h = root_heading(m.layout.root, motion.frame(t));
        heading[static_cast<std::size_t>(t)] =
            t ? angle_unwrap_near(h, heading[static_cast<std::size_t>(t - 1)]) : h;
    }
    std::vector<double> sorted = height;
    std::nth_element(sorted.begin(), sorted.begin() + kSteps / 2, sorted.end());
    const double median = sorted[kSteps / 2];
    const auto [low, high] = std::minmax_element(height.begin(), height.end());
    std::printf("pelvis above the lower ankle: median %.2f m, lowest %.2f, highest %.2f\n", median,
                *low, *high);
    std::printf("largest turn of a foot in one step: %.1f degrees\n", foot_turn);
    CHECK(foot_turn <= 90);
    CHECK(*low >= 0.7 * median);
    CHECK(*high <= 1.15 * median);

    // Every heading reached: the mean over the last 50 steps of each hold (the pelvis sways by
    // some 10 degrees with each step) within 10 degrees of it; and walking on (at least 0.5 m/s
    // over each hold).
    const double facing = heading[0];
    const auto root = root_channels_find(s);
    REQUIRE(root.ok());
    const double unit = s.metres_per_unit(), dt = 1.0 / m.step_rate();
    int reached = 0;
    double worst = 0;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        const int begin = static_cast<int>(k) * kHold, end = std::min(kSteps, begin + kHold) - 1;
        double mean = 0;
        for (int t = end - 50; t <= end; ++t)
            mean += heading[static_cast<std::size_t>(t)] - facing - targets[k];
        mean /= 51;
        reached += std::fabs(mean) <= 10;
        worst = std::max(worst, std::fabs(mean));
        const auto a = motion.frame(begin), b = motion.frame(end);
        const double metres = std::hypot(b[static_cast<std::size_t>(root.value().tx)] -
                                             a[static_cast<std::size_t>(root.value().tx)],
                                         b[static_cast<std::size_t>(root.value().tz)] -
                                             a[static_cast<std::size_t>(root.value().tz)]) *
                              unit;
        CAPTURE(k);
        CHECK(metres / ((end - begin) * dt) >= 0.5);
    }
    std::printf("headings reached within 10 degrees: %d of %zu (furthest off %.1f)\n", reached,
                targets.size(), worst);
    CHECK(reached == static_cast<int>(targets.size()));

    // The turns were asked of the model: its commands carry them, up to the steering's bound.
    double largest = 0;
    for (const GaitCommand& c : made.value().commands)
        largest = std::max(largest, std::fabs(c.turn_rate));
    CHECK(largest > 30);
    CHECK(largest <= made.value().locomotion.turn_rate_walk);
}

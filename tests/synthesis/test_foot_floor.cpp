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
#include "synthesis/locomotion.h"
#include "synthesis/script_generation.h"
#include "test_support.h"

using namespace tdbn;

namespace {

constexpr const char* kModels[] = {"original", "r", "s", "rs", "original_root_motion"};

// Lowest heights (metres) of the foot's points over a motion, both feet: the ankle, the toe
// joint and the toe tip (the toe joint's end site). `ankle_stance` is the lowest ankle over the
// frames in which its toe is in contact (foot_skating's definition: within 3 cm of the lowest
// height that toe reaches within a second either way).
struct FootHeights {
    double ankle = 1e9, toe = 1e9, tip = 1e9, ankle_stance = 1e9;
};

void foot_heights_add(const Skeleton& s, const Motion& m, FootHeights& h) {
    const int n = m.frame_count(), nj = s.joint_count();
    std::vector<Vec3> p(static_cast<std::size_t>(nj));
    std::vector<Mat3> r(static_cast<std::size_t>(nj));
    std::array<std::vector<double>, 2> ankle, toe;
    for (int t = 0; t < n; ++t) {
        fk_pose(s, m.frame(t), p, r);
        for (int side = 0; side < 2; ++side) {
            const int a = s.rig().joint(sided(Role::kLeftAnkle, side)),
                      j = s.rig().joint(sided(Role::kLeftToe, side));
            REQUIRE(s.has_end_site(j));
            const std::size_t k = static_cast<std::size_t>(j);
            const Vec3 tip = p[k] + r[k] * (s.end_site(j) * s.metres_per_unit());
            ankle[static_cast<std::size_t>(side)].push_back(p[static_cast<std::size_t>(a)].y());
            toe[static_cast<std::size_t>(side)].push_back(p[k].y());
            h.tip = std::min(h.tip, tip.y());
        }
    }
    const int w = std::max(1, static_cast<int>(std::lround(m.fps)));
    for (int side = 0; side < 2; ++side) {
        const auto& a = ankle[static_cast<std::size_t>(side)];
        const auto& y = toe[static_cast<std::size_t>(side)];
        for (int t = 0; t < n; ++t) {
            const auto u = static_cast<std::size_t>(t);
            h.ankle = std::min(h.ankle, a[u]);
            h.toe = std::min(h.toe, y[u]);
            const double lowest = *std::min_element(y.begin() + std::max(0, t - w),
                                                    y.begin() + std::min(n, t + w + 1));
            if (y[u] <= lowest + 0.03) h.ankle_stance = std::min(h.ankle_stance, a[u]);
        }
    }
}

GaitModel bundled(const std::string& name) {
    auto m = gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/" + name + ".tdbn");
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
    return std::move(m).value();
}

// What `tdbn generate --model M --commands walk@0,run@100,walk@200 --steps 300 --out x.bvh`
// writes, parsed back.
BvhData generated_bvh(const GaitModel& m, const std::string& name) {
    ScriptGenerationOptions o;
    o.commands = "walk@0,run@100,walk@200";
    o.steps = 300;
    auto g = script_generate(m, o, name);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    auto bvh = bvh_from_acclaim(m.skeleton, g.value().motion, 0.01);
    REQUIRE(bvh.ok());
    auto text = bvh_format(bvh.value().skeleton, bvh.value().motion);
    REQUIRE(text.ok());
    auto back = bvh_parse(text.value(), name + ".bvh");
    REQUIRE(back.ok());
    return std::move(back).value();
}

}  // namespace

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
    for (const char* name : kModels) {
        INFO("model " << std::string(name));
        const GaitModel m = bundled(name);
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

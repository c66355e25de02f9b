// Clips observed by a model (analysis/clip_observation.h): channels matched by joint name,
// refused when one is missing, too short, or resampled to the model's rate.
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

// The model's own skeleton with one change applied to its description.
template <class Edit>
Skeleton edited_skeleton(const Skeleton& s, Edit edit) {
    SkeletonDesc d = s.describe();
    edit(d);
    return skeleton_build(d, "edited").value();
}

}  // namespace

TEST_CASE(
    "clip observation: channels matched by joint name, refused when one the model needs is "
    "missing") {
    const GaitModel& m = bundled_original();
    const Motion generated =
        generate_motion(m, std::vector<GaitCommand>(60, GaitCommand::single(0)));
    Motion clip = generated;
    clip.fps = m.fps;  // as if captured at the training rate
    std::vector<std::string> warnings;
    auto same = clip_on_model_skeleton(m, m.skeleton, clip, "same.amc", warnings);
    REQUIRE(same.ok());
    CHECK(warnings.empty());
    CHECK(same.value().values.isApprox(clip.values));

    // Bones 5 cm longer and a unit twice as long: a warning naming the difference, and root
    // translations rescaled into the model's unit.
    const int femur = m.skeleton.find_joint("lfemur");
    const Skeleton longer = edited_skeleton(m.skeleton, [&](SkeletonDesc& d) {
        d.joints[static_cast<std::size_t>(femur)].offset *=
            1.0 +
            0.05 / (d.joints[static_cast<std::size_t>(femur)].offset.norm() * d.metres_per_unit);
    });
    auto moved = clip_on_model_skeleton(m, longer, clip, "longer.amc", warnings);
    REQUIRE(moved.ok());
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find("longer.amc: warning: the clip's skeleton differs") !=
          std::string::npos);
    CHECK(warnings[0].find("lfemur") != std::string::npos);
    warnings.clear();
    const Skeleton doubled =
        edited_skeleton(m.skeleton, [](SkeletonDesc& d) { d.metres_per_unit *= 2; });
    auto scaled = clip_on_model_skeleton(m, doubled, clip, "doubled.amc", warnings);
    REQUIRE(scaled.ok());
    const int tx = m.skeleton.find_channel("root", Channel::kTx),
              rx = m.skeleton.find_channel("root", Channel::kRx);
    CHECK(scaled.value().values.row(tx).isApprox(2 * clip.values.row(tx)));
    CHECK(scaled.value().values.row(rx).isApprox(clip.values.row(rx)));

    // Without lfemur's RY (a channel the model reads) it is refused, naming it.
    const Skeleton no_ry = edited_skeleton(m.skeleton, [&](SkeletonDesc& d) {
        auto& ch = d.joints[static_cast<std::size_t>(femur)].channels;
        ch.erase(std::find(ch.begin(), ch.end(), Channel::kRy));
        d.joints[static_cast<std::size_t>(femur)].limits.clear();
    });
    Motion narrower;
    narrower.fps = clip.fps;
    narrower.values.resize(no_ry.channel_count(), clip.frame_count());
    for (int c = 0; c < no_ry.channel_count(); ++c)
        narrower.values.row(c) = clip.values.row(m.skeleton.find_channel(no_ry.channel_label(c)));
    auto refused = clip_observe(m, no_ry, narrower, "narrow.amc");
    REQUIRE(!refused.ok());
    CHECK(refused.error().message.find(
              "narrow.amc: the clip lacks 1 channel the model needs: lfemur.RY") !=
          std::string::npos);

    // A channel whose training values were constant (not needed) may be missing.
    int constant = -1;
    for (int f = 0; f < m.layout.feature_count() && constant < 0; ++f)
        if (m.normaliser.is_constant(f)) constant = m.layout.channel[static_cast<std::size_t>(f)];
    REQUIRE(constant >= 0);
    const int joint = m.skeleton.channel_joint(constant);
    const Skeleton no_constant = edited_skeleton(m.skeleton, [&](SkeletonDesc& d) {
        auto& ch = d.joints[static_cast<std::size_t>(joint)].channels;
        ch.erase(ch.begin() + (constant - m.skeleton.channel_begin(joint)));
        d.joints[static_cast<std::size_t>(joint)].limits.clear();
    });
    Motion fewer;
    fewer.fps = clip.fps;
    fewer.values.resize(no_constant.channel_count(), clip.frame_count());
    for (int c = 0; c < no_constant.channel_count(); ++c)
        fewer.values.row(c) =
            clip.values.row(m.skeleton.find_channel(no_constant.channel_label(c)));
    CHECK(clip_observe(m, no_constant, fewer, "fewer.amc").ok());
}

TEST_CASE(
    "clip observation: empty and too short clips are refused; resampled to the model's rate") {
    const GaitModel& m = bundled_original();
    const int need = m.network.top.history * m.network.top.frame_step + 1;
    Motion clip;
    clip.fps = m.fps;
    clip.values = m.fill.replicate(1, need - 1);
    auto empty = clip_observe(
        m, m.skeleton, Motion{Eigen::MatrixXd(m.skeleton.channel_count(), 0), m.fps}, "empty.amc");
    REQUIRE(!empty.ok());
    CHECK(empty.error().message == "empty.amc: the clip has no frames");
    auto short_clip = clip_observe(m, m.skeleton, clip, "short.amc");
    REQUIRE(!short_clip.ok());
    CHECK(short_clip.error().message.find(
              "short.amc: the clip is too short: 9 frames at 120 fps, and the model needs 10") ==
          0);
    clip.values = m.fill.replicate(1, need);
    auto enough = clip_observe(m, m.skeleton, clip, "enough.amc");
    REQUIRE(enough.ok());
    CHECK(enough.value().steps() == m.network.top.history + 1);
    // The same 10 frames recorded at 60 fps are 19 frames at 120 fps: 7 model steps.
    clip.fps = m.fps / 2;
    auto slower = clip_observe(m, m.skeleton, clip, "slow.amc");
    REQUIRE(slower.ok());
    CHECK(slower.value().steps() == 7);
}

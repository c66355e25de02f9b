// Gait analysis with the model itself (engine/analysis): the pieces against hand-computed
// values, and the bundled original model on the held-out clips, spliced clips and another
// subject (when the CMU data is there).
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
#include "synthesis/gait_generator.h"
#include "test_support.h"

using namespace tdbn;

namespace {

const GaitModel& bundled() {
    static const GaitModel m =
        gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn").value();
    return m;
}

// The model's own skeleton with one change applied to its description.
template <class Edit>
Skeleton edited_skeleton(const Skeleton& s, Edit edit) {
    SkeletonDesc d = s.describe();
    edit(d);
    return skeleton_build(d, "edited").value();
}

Mat gait_controls(const GaitModel& m) {
    Mat c(m.gaits.count() - 1, m.gaits.count());
    Vec u(m.gaits.count() - 1);
    for (int g = 0; g < m.gaits.count(); ++g) {
        gait_command_controls(GaitCommand::single(g), m.gaits.count(), u);
        c.col(g) = u;
    }
    return c;
}

}  // namespace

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

TEST_CASE("gait evidence: the batched rollouts are the generator's one-sample rollouts") {
    const GaitModel& m = bundled();
    const TopLayer& top = m.network.top;
    const int nv = top.visible_count(), steps = 40, k = 6;
    Rng rng(7);
    Mat observed(nv, steps);
    for (Eigen::Index i = 0; i < observed.size(); ++i)
        observed.data()[i] = static_cast<Real>(rng.uniform());
    const Mat controls = gait_controls(m);
    const Real t = m.config.generation.temperature;
    const GaitEvidence e = gait_evidence(top, observed, controls, t, k);
    CHECK(std::isnan(e.rollout_error(0, top.history - 1)));
    TopLayerScratch scratch = top_layer_scratch(top);
    Vec x(top.conditioning_count()), p(nv), u(controls.rows());
    for (int s : {top.history, 17, steps - 3, steps - 1})
        for (int g = 0; g < m.gaits.count(); ++g) {
            for (int h = 0; h < top.history; ++h)
                x.segment(h * nv, nv) = observed.col(s - top.history + h);
            u = controls.col(g);
            double sum = 0, first = 0;
            int n = 0;
            for (int j = 0; j < k && s + j < steps; ++j, ++n) {
                top_layer_predict_into(top, x, u, t, scratch, p);
                const double err =
                    static_cast<double>((p - observed.col(s + j)).squaredNorm()) / nv;
                if (j == 0) first = err;
                sum += err;
                x.head((top.history - 1) * nv) = x.tail((top.history - 1) * nv).eval();
                x.tail(nv) = p;
            }
            CHECK(e.one_step_error(g, s) == doctest::Approx(first).epsilon(1e-5));
            CHECK(e.rollout_error(g, s) == doctest::Approx(sum / n).epsilon(1e-5));
        }
}

TEST_CASE(
    "clip observation: channels matched by joint name, refused when one the model needs is "
    "missing") {
    const GaitModel& m = bundled();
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
    const GaitModel& m = bundled();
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

TEST_CASE(
    "predicted frames: the one-step prediction decoded into the modelled channels, the rest "
    "observed") {
    const GaitModel& m = bundled();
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

TEST_CASE("the model recognises its own generated walk and run") {
    const GaitModel& m = bundled();
    std::vector<GaitCommand> commands(400, GaitCommand::single(0));
    for (int t = 200; t < 400; ++t) commands[static_cast<std::size_t>(t)] = GaitCommand::single(1);
    Motion motion = generate_motion(m, commands);
    // Generated at the step rate: as a clip at the training rate, every step is frame_step frames.
    Motion clip = motion_resample(m.skeleton, motion, m.fps);
    auto obs = clip_observe(m, m.skeleton, clip, "generated");
    REQUIRE(obs.ok());
    const GaitAnalysis a = gait_analyse(m, obs.value());
    std::vector<int> truth;  // walk over steps 20-199, run from 260 on, the transition not counted
    for (int s = 0; s < a.steps(); ++s) truth.push_back(s >= 20 && s < 200 ? 0 : s >= 260 ? 1 : -1);
    const double accuracy = gait_analysis_accuracy(a, truth, 0);
    MESSAGE("generated walk (steps 20-199) and run (260 on): " << accuracy
                                                               << " of the steps recognised");
    CHECK(accuracy > 0.95);
    REQUIRE(!a.switches.empty());
    CHECK(a.gait_shares()[0] + a.gait_shares()[1] == doctest::Approx(1.0));
}

TEST_CASE("bundled original model: held-out clips, splices, another subject") {
    const auto cmu = test::cmu_dir();
    if (!cmu) {
        MESSAGE("CMU data not found; skipped");
        return;
    }
    const GaitModel& m = bundled();
    const std::string dir = *cmu + "/35";
    const GaitConfig reference;
    auto held = held_out_load(dir, reference, m.skeleton);
    REQUIRE(held.ok());
    const ClipSet& clips = held.value();
    REQUIRE(clips.size() == 9);

    SUBCASE("at least 98 % of held-out steps recognised, after the first 10 steps of each clip") {
        int right = 0, n = 0;
        for (int i = 0; i < clips.size(); ++i) {
            const GaitAnalysis a = gait_analyse(
                m, clip_observe_model_motion(m, clips.motions[static_cast<std::size_t>(i)]));
            const std::vector<int> truth(static_cast<std::size_t>(a.steps()),
                                         clips.gait[static_cast<std::size_t>(i)]);
            const int counted = a.steps() - 10;
            const double share = gait_analysis_accuracy(a, truth, 10);
            std::printf(
                "  %s (%s): %.1f %% of %d steps\n",
                clips.files[static_cast<std::size_t>(i)].c_str(),
                m.gaits.names[static_cast<std::size_t>(clips.gait[static_cast<std::size_t>(i)])]
                    .c_str(),
                100 * share, counted);
            right += static_cast<int>(std::lround(share * counted));
            n += counted;
        }
        std::printf("held-out clips together: %.2f %% of %d steps\n", 100.0 * right / n, n);
        CHECK(static_cast<double>(right) / n >= 0.98);
    }

    SUBCASE(
        "each held-out walk spliced with 35_23, both ways: the switch is detected within 15 steps "
        "of the join") {
        const int run = clips.size() - 1;
        REQUIRE(clips.gait[static_cast<std::size_t>(run)] == 1);
        for (int i = 0; i < run; ++i)
            for (bool walk_first : {true, false}) {
                const Motion& first = clips.motions[static_cast<std::size_t>(walk_first ? i : run)];
                const Motion& second =
                    clips.motions[static_cast<std::size_t>(walk_first ? run : i)];
                const int join = first.frame_count() / 2;
                const GaitAnalysis a = gait_analyse(
                    m, clip_observe_model_motion(m, motion_splice(first, join, second)));
                const int delay = switch_detection_delay(
                    a.gait, splice_step(join, m.network.top.frame_step), walk_first ? 1 : 0);
                std::printf(
                    "  %s %s 35_23 at frame %d: switch %+d steps from the join, %zu switches\n",
                    clips.files[static_cast<std::size_t>(i)].c_str(), walk_first ? "then" : "after",
                    join, delay, a.switches.size());
                CAPTURE(clips.files[static_cast<std::size_t>(i)]);
                CAPTURE(walk_first);
                REQUIRE(delay != kSwitchNotDetected);
                CHECK(std::abs(delay) <= 15);
            }
    }

    SUBCASE(
        "each held-out walk's one-step prediction error is lower under the walk command than under "
        "run") {
        for (int i = 0; i < clips.size(); ++i) {
            if (clips.gait[static_cast<std::size_t>(i)] != 0) continue;
            const GaitAnalysis a = gait_analyse(
                m, clip_observe_model_motion(m, clips.motions[static_cast<std::size_t>(i)]));
            const Eigen::MatrixXd& e = a.evidence.one_step_error;
            const int n = static_cast<int>(e.cols()) - a.first_step;
            const double walk = e.row(0).tail(n).mean(), run = e.row(1).tail(n).mean();
            std::printf("  %s: one-step error %.5f under walk, %.5f under run\n",
                        clips.files[static_cast<std::size_t>(i)].c_str(), walk, run);
            CAPTURE(clips.files[static_cast<std::size_t>(i)]);
            CHECK(walk < run);
        }
    }

    SUBCASE(
        "subject 16's walk 16_15 on its own skeleton: at least 90 % walk, with a warning that the "
        "skeleton differs") {
        auto skel16 = asf_read(*cmu + "/16/16.asf");
        REQUIRE(skel16.ok());
        auto clip = amc_read(*cmu + "/16/16_15.amc", skel16.value());
        REQUIRE(clip.ok());
        auto obs = clip_observe(m, skel16.value(), clip.value(), "16_15.amc");
        REQUIRE(obs.ok());
        REQUIRE(!obs.value().warnings.empty());
        CHECK(obs.value().warnings[0].find("the clip's skeleton differs from the model's") !=
              std::string::npos);
        const GaitAnalysis a = gait_analyse(m, obs.value());
        const double walk = a.gait_shares()[0];
        std::printf("16_15: %.1f %% of %d steps recognised as walk\n", 100 * walk,
                    a.steps() - a.first_step);
        CHECK(walk >= 0.9);
        // The BVH of the same take, read through 16.asf, is analysed the same way.
        auto bvh = bvh_read(*cmu + "/16/16_15.bvh");
        REQUIRE(bvh.ok());
        auto from_bvh = acclaim_from_bvh(skel16.value(), bvh.value());
        REQUIRE_MESSAGE(from_bvh.ok(), (from_bvh.ok() ? "" : from_bvh.error().message));
        // CMU's BVH has its bones along the ASF axis frames at rest: the leg angles come back.
        for (const char* label : {"lfemur.RX", "rfemur.RX", "ltibia.RX", "rfoot.RX"}) {
            const int c = skel16.value().find_channel(label);
            const double mean_diff =
                (from_bvh.value().values.row(c) - clip.value().values.row(c)).cwiseAbs().mean();
            CAPTURE(label);
            CHECK(mean_diff < 0.5);
        }
        auto obs_bvh = clip_observe(m, skel16.value(), from_bvh.value(), "16_15.bvh");
        REQUIRE(obs_bvh.ok());
        CHECK(gait_analyse(m, obs_bvh.value()).gait_shares()[0] ==
              doctest::Approx(walk).epsilon(0.02));
    }
}

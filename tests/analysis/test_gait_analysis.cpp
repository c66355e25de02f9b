// Gait analysis (analysis/gait_analysis.h) with the bundled original model: its own generated
// walk and run, and the held-out clips, spliced clips and another subject (when the CMU data is
// there).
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

TEST_CASE("the model recognises its own generated walk and run") {
    const GaitModel& m = bundled_original();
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
    const GaitModel& m = bundled_original();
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

// The gait recogniser (metrics/gait_recogniser.h) on the CMU data, and the bundled models judged
// by it and the experiment's measures: steering, stability, walk-run-walk, travel and skating.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "gait/gait_training.h"
#include "metrics/foot_contact.h"
#include "metrics/gait_cycles.h"
#include "metrics/gait_recogniser.h"
#include "metrics/smoothness.h"
#include "mocap/asf_reader.h"
#include "mocap/motion_convert.h"
#include "mocap/rig.h"
#include "synthesis/gait_generator.h"
#include "test_support.h"

using namespace tdbn;

TEST_CASE(
    "CMU data: the recogniser names every held-out walk and run frame; bundled models steer and "
    "stay stable") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    const GaitConfig cfg;
    auto set = training_set_load(*dir + "/35", cfg);
    REQUIRE(set.ok());
    const Skeleton& skel = set.value().skeleton;
    std::vector<std::vector<Motion>> per_gait(2);
    for (int i = 0; i < set.value().clips.size(); ++i)
        per_gait[static_cast<std::size_t>(set.value().clips.gait[static_cast<std::size_t>(i)])]
            .push_back(motion_resample(skel, set.value().clips.motions[static_cast<std::size_t>(i)],
                                       40.0));
    auto rec = gait_recogniser_fit(skel, per_gait, 32);
    REQUIRE(rec.ok());
    int right = 0, total = 0, after_window = 0;
    auto held = held_out_load(*dir + "/35", cfg, skel);
    REQUIRE(held.ok());
    for (int i = 0; i < held.value().size(); ++i) {
        const Motion at_step_rate =
            motion_resample(skel, held.value().motions[static_cast<std::size_t>(i)], 40.0);
        after_window += std::max(0, at_step_rate.frame_count() - rec.value().window);
        for (int l : gait_recognise(rec.value(), at_step_rate))
            if (l >= 0) {
                ++total;
                right += l == held.value().gait[static_cast<std::size_t>(i)];
            }
    }
    std::printf("recogniser on held-out files: %d of %d steps right\n", right, total);
    // Every step once the window is full gets a verdict, and 98% of them are right.
    CHECK(total == after_window);
    REQUIRE(total > 0);
    CHECK(right * 100 >= total * 98);
}

namespace {
// The recogniser and the per-cycle foot RX amplitude of the training data, at the step rate.
struct Reference {
    Skeleton skeleton;
    GaitRecogniser recogniser;
    double cycle_amplitude = 0;
};
Reference reference_from(const std::string& dir) {
    const GaitConfig cfg;
    auto set = training_set_load(dir, cfg).value();
    std::vector<std::vector<Motion>> per_gait(2);
    for (int i = 0; i < set.clips.size(); ++i)
        per_gait[static_cast<std::size_t>(set.clips.gait[static_cast<std::size_t>(i)])].push_back(
            motion_resample(set.skeleton, set.clips.motions[static_cast<std::size_t>(i)], 40.0));
    Reference r{set.skeleton, gait_recogniser_fit(set.skeleton, per_gait, 32).value(), 0};
    double sum = 0;
    int n = 0;
    for (const auto& group : per_gait)
        for (const Motion& m : group)
            for (const Cycle& a : stride_foot_amplitudes(set.skeleton, m)) sum += a.amplitude, ++n;
    r.cycle_amplitude = sum / n;
    return r;
}
}  // namespace

// Bifurcation and stability of the bundled models. Strides that begin within one walking stride
// (45 steps) of a command change are transitional: they are reported, and the 0.5x-1.5x
// criterion ("neither dies out nor explodes") is checked on the settled strides. Over the
// training data itself (one command per file) every stride is settled and within range.
TEST_CASE(
    "bundled models: walk-run-walk is recognised and 10,000 alternating steps stay within "
    "0.5x-1.5x") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    const Reference ref = reference_from(*dir + "/35");
    const Skeleton& skel = ref.skeleton;
    const double reference = ref.cycle_amplitude;
    {
        const GaitConfig cfg;
        auto set = training_set_load(*dir + "/35", cfg).value();
        const Motion walk = motion_resample(set.skeleton, set.clips.motions[0], 40.0);
        const Stability st =
            stability_measure(skel, walk,
                              std::vector<GaitCommand>(static_cast<std::size_t>(walk.frame_count()),
                                                       GaitCommand::single(0)),
                              reference, CadenceRules{}, 0);
        CHECK(st.settled == st.strides);
        // Foot skating: with root translation a planted toe stays put; walking in place it moves
        // back at about the walking speed (subject 35 walks at about 1.2 m/s).
        const FootSkating planted = foot_skating(skel, walk, false),
                          in_place = foot_skating(skel, walk, true);
        std::printf(
            "data 35_01: toe speed in contact %.3f m/s with root motion, %.3f m/s in place "
            "(contact %.0f%%)\n",
            planted.speed, in_place.speed, 100 * planted.contact_fraction);
        CHECK(planted.speed < in_place.speed / 3);
        CHECK(in_place.speed > 0.8);
        CHECK(in_place.speed < 2.0);
        CHECK(planted.contact_fraction > 0.2);
        CHECK(st.settled_min >= 0.5);
        CHECK(st.settled_max <= 1.5);
    }
    for (const char* v : {"original", "r", "s", "rs"}) {
        auto model =
            gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/" + v + ".tdbn");
        REQUIRE(model.ok());
        // Walk-run-walk: the recogniser's verdict in the settled part of each phase.
        std::vector<GaitCommand> cmd(300, GaitCommand::single(0));
        for (int t = 100; t < 200; ++t) cmd[static_cast<std::size_t>(t)] = GaitCommand::single(1);
        const auto labels = gait_recognise(ref.recogniser, generate_motion(model.value(), cmd));
        int walk_ok = 0, run_ok = 0;
        for (int t = 50; t < 100; ++t) walk_ok += labels[static_cast<std::size_t>(t)] == 0;
        for (int t = 250; t < 300; ++t) walk_ok += labels[static_cast<std::size_t>(t)] == 0;
        for (int t = 150; t < 200; ++t) run_ok += labels[static_cast<std::size_t>(t)] == 1;
        std::printf("%-8s walk-run-walk: walk %d/100 steps, run %d/50 steps recognised\n", v,
                    walk_ok, run_ok);
        // Every variant: every settled step is recognised as the commanded gait.
        INFO("variant " << v);
        CHECK(walk_ok == 100);
        CHECK(run_ok == 50);
        // 10,000 steps alternating every 150.
        std::vector<GaitCommand> alt(10000);
        for (int t = 0; t < 10000; ++t)
            alt[static_cast<std::size_t>(t)] = GaitCommand::single((t / 150) % 2);
        const Stability st = stability_measure(skel, generate_motion(model.value(), alt), alt,
                                               reference, CadenceRules{});
        std::printf(
            "%-8s 10,000 steps: settled strides %.2fx .. %.2fx (%d), all strides %.2fx .. %.2fx "
            "(%d, %.1f%% within) of the "
            "training data's %.1f deg\n",
            v, st.settled_min, st.settled_max, st.settled, st.min, st.max, st.strides,
            100 * st.within, reference);
        CHECK(st.settled > 200);
        CHECK(st.settled_min >= 0.5);
        CHECK(st.settled_max <= 1.5);
        CHECK(st.max <= 1.5);  // nothing explodes, transitions included
    }
}

TEST_CASE(
    "bundled root-motion model: travels at the data's walking and running speeds, steers, heading "
    "held") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    const Reference ref = reference_from(*dir + "/35");
    const Skeleton& skel = ref.skeleton;
    auto set = training_set_load(*dir + "/35", GaitConfig{}).value();
    double data_walk = 0, data_run = 0;
    for (int i = 0; i < set.clips.size(); ++i) {
        const Motion& m = set.clips.motions[static_cast<std::size_t>(i)];
        (set.clips.gait[static_cast<std::size_t>(i)] == 1 ? data_run : data_walk) +=
            ground_speed(skel, m, 0, m.frame_count() - 1) / 5;
    }
    auto model =
        gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original_root_motion.tdbn");
    REQUIRE(model.ok());
    REQUIRE(model.value().layout.has_root_motion());
    std::vector<GaitCommand> cmd(300, GaitCommand::single(0));
    for (int t = 100; t < 200; ++t) cmd[static_cast<std::size_t>(t)] = GaitCommand::single(1);
    const Motion m = generate_motion(model.value(), cmd);
    const double walk = 0.5 * (ground_speed(skel, m, 50, 100) + ground_speed(skel, m, 250, 299));
    const double run = ground_speed(skel, m, 150, 200);
    const FootSkating skating = foot_skating(skel, m, false),
                      in_place = foot_skating(skel, m, true);
    auto root = root_channels_find(skel);
    REQUIRE(root.ok());
    const double turned = angle_unwrap_near(
        root_heading(root.value(), m.frame(299)) - root_heading(root.value(), m.frame(0)), 0);
    std::printf(
        "root motion: walk %.2f m/s (data %.2f), run %.2f m/s (data %.2f), toe speed in contact "
        "%.3f m/s (in place %.3f), "
        "heading turned %.1f deg\n",
        walk, data_walk, run, data_run, skating.speed, in_place.speed, turned);
    CHECK(walk == doctest::Approx(data_walk).epsilon(0.3));
    CHECK(run == doctest::Approx(data_run).epsilon(0.3));
    // The body's travel agrees with the legs: planted toes slide less than with the body held in
    // place (they still slide, about 1.0 m/s against the data's 0.3).
    CHECK(skating.speed < 0.8 * in_place.speed);
    CHECK(std::abs(turned) < 20);
    // It still steers like the in-place model.
    const auto labels = gait_recognise(ref.recogniser, m);
    int right = 0;
    for (int t = 50; t < 100; ++t) right += labels[static_cast<std::size_t>(t)] == 0;
    for (int t = 150; t < 200; ++t) right += labels[static_cast<std::size_t>(t)] == 1;
    for (int t = 250; t < 300; ++t) right += labels[static_cast<std::size_t>(t)] == 0;
    CHECK(right >= 140);
}

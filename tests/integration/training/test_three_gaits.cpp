// Any set of gaits: a three-gait model trained on a small synthetic data set made here (a leg
// skeleton and clips of three gaits with clearly different cadences and swings), generated on
// command gait by gait and as a blend, and told apart by the recogniser.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
#include "metrics/gait_recogniser.h"
#include "mocap/motion_convert.h"
#include "support/synthetic_body.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;
using tdbn::test::GaitShape;
using tdbn::test::hip_swing;
using tdbn::test::synthetic_body;
using tdbn::test::synthetic_clip;

namespace {

constexpr GaitShape kGaits[] = {{"stroll", 48, 20, 2, 5, 55, 10},
                                {"jog", 32, 32, 8, 20, 80, 60},
                                {"sprint", 22, 45, 15, 35, 100, 90}};

GaitConfig three_gait_config() {
    GaitConfig c;
    c.data.skeleton = "body.asf";
    c.data.gaits.clear();
    for (const GaitShape& g : kGaits)
        c.data.gaits.push_back(
            {g.name, {std::string(g.name) + "_a.amc", std::string(g.name) + "_b.amc"}, {}});
    c.data.seed_clip.clear();
    c.parts = tdbn::test::synthetic_parts();
    return c;
}

TrainingSet three_gait_set(const Skeleton& s) {
    TrainingSet set;
    set.skeleton = s;
    set.gaits = three_gait_config().data.vocabulary();
    for (int g = 0; g < 3; ++g)
        for (int k = 0; k < 2; ++k) {
            set.clips.motions.push_back(synthetic_clip(s, kGaits[g], 900, 1.3 * k + 0.4 * g,
                                                       static_cast<std::uint64_t>(10 * g + k + 1)));
            set.clips.files.push_back(three_gait_config()
                                          .data.gaits[static_cast<std::size_t>(g)]
                                          .clips[static_cast<std::size_t>(k)]);
            set.clips.sha256.push_back("synthetic");
            set.clips.gait.push_back(g);
        }
    set.seed_clip = set.clips.motions[0];
    return set;
}

// Steps 100..399 of the model under one command (past the start from the seed).
Motion steady(const GaitModel& m, const GaitCommand& c) {
    const Motion all = generate_motion(m, std::vector<GaitCommand>(400, c));
    Motion tail;
    tail.fps = all.fps;
    tail.values = all.values.rightCols(300);
    return tail;
}

}  // namespace

TEST_CASE(
    "three gaits: each generated on command with its own cadence, a blend between two, all three "
    "recognised") {
    const Skeleton s = synthetic_body();
    const GaitConfig cfg = three_gait_config();
    const TrainingSet set = three_gait_set(s);
    auto model = gait_train(set, cfg, Variant::kOriginal, 1, 2, nullptr, nullptr);
    REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
    const GaitModel& m = model.value();
    REQUIRE(m.gaits.count() == 3);
    CHECK(m.network.top.control_channels == 2);
    CHECK(m.network.top.W.cols() == 2 * cfg.model.label_units);
    // The vocabulary survives the model file.
    auto back = gait_model_from_file(
        model_file_decode(model_file_encode(gait_model_to_file(m)), "mem").value(), "mem");
    REQUIRE(back.ok());
    CHECK(back.value().gaits.names == std::vector<std::string>{"stroll", "jog", "sprint"});

    // The recogniser, fitted on the clips at the model's rate with a window from their cadence.
    std::vector<std::vector<Motion>> per_gait(3);
    std::vector<double> data_period(3);
    for (int i = 0; i < set.clips.size(); ++i)
        per_gait[static_cast<std::size_t>(set.clips.gait[static_cast<std::size_t>(i)])].push_back(
            motion_resample(s, set.clips.motions[static_cast<std::size_t>(i)], m.step_rate()));
    for (int g = 0; g < 3; ++g) {
        data_period[static_cast<std::size_t>(g)] =
            stride_period_steps(s, per_gait[static_cast<std::size_t>(g)][0]);
        CHECK(data_period[static_cast<std::size_t>(g)] ==
              doctest::Approx(kGaits[g].period_steps).epsilon(0.03));
    }
    const CadenceRules rules = cadence_rules(data_period);
    CHECK(rules.recogniser_window == static_cast<int>(std::ceil(1.05 * data_period[2])));
    auto recogniser = gait_recogniser_fit(s, per_gait, rules.recogniser_window);
    REQUIRE(recogniser.ok());
    // On fresh clips of each gait (other seeds), the recogniser's three classes are right.
    for (int g = 0; g < 3; ++g) {
        int right = 0, total = 0;
        for (int label :
             gait_recognise(recogniser.value(),
                            motion_resample(s, synthetic_clip(s, kGaits[g], 600, 0.7, 100 + g),
                                            m.step_rate())))
            if (label >= 0) ++total, right += label == g;
        REQUIRE(total > 0);
        CHECK(right >= total * 98 / 100);
    }

    // Generated on command: each gait at its own cadence, the swing growing from gait to gait,
    // and recognised as itself on most steps (the mean-field model swings wider than the data,
    // which the recogniser, reading step-to-step changes, takes for a faster gait at times).
    std::vector<double> period(3), amplitude(3);
    for (int g = 0; g < 3; ++g) {
        const Motion motion = steady(m, GaitCommand::single(g));
        period[static_cast<std::size_t>(g)] = stride_period_steps(s, motion);
        amplitude[static_cast<std::size_t>(g)] = hip_swing(s, motion);
        std::array<int, 3> votes{};
        int total = 0;
        for (int label : gait_recognise(recogniser.value(), motion))
            if (label >= 0) ++total, ++votes[static_cast<std::size_t>(label)];
        std::printf(
            "%-6s generated: stride %.1f steps (data %.1f), femur swing %.1f deg (data %.1f), "
            "recognised %d of %d steps\n",
            kGaits[g].name, period[static_cast<std::size_t>(g)],
            data_period[static_cast<std::size_t>(g)], amplitude[static_cast<std::size_t>(g)],
            2 * kGaits[g].swing, votes[static_cast<std::size_t>(g)], total);
        CHECK(period[static_cast<std::size_t>(g)] ==
              doctest::Approx(data_period[static_cast<std::size_t>(g)]).epsilon(0.15));
        REQUIRE(total > 0);
        CHECK(votes[static_cast<std::size_t>(g)] >= total * 6 / 10);
        if (g > 0)
            CHECK(amplitude[static_cast<std::size_t>(g)] >
                  amplitude[static_cast<std::size_t>(g - 1)]);
    }
    // Half stroll, half jog, by name: a gait between the two, neither dead nor exploding.
    auto script = command_script_parse("stroll:0.5+jog:0.5@0", m.gaits);
    REQUIRE(script.ok());
    const Motion blend = steady(m, script.value().front().command);
    const double blend_period = stride_period_steps(s, blend), blend_swing = hip_swing(s, blend);
    std::printf("stroll:0.5+jog:0.5: stride %.1f steps, femur swing %.1f deg\n", blend_period,
                blend_swing);
    CHECK(blend_period > period[1]);
    CHECK(blend_period < period[0]);
    CHECK(blend_swing > 0.8 * amplitude[0]);
    CHECK(blend_swing < 1.2 * amplitude[1]);
}

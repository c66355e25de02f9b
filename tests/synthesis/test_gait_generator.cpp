// A running generator step allocates nothing, counted at the malloc level (Eigen's heap
// temporaries included), with the clamped top layer of the bundled models and with a free one;
// the free layer's allocation-free step predicts what top_layer_predict predicts.
#include <doctest/doctest.h>

#include <Eigen/Core>

#include "core/random.h"
#include "gait/gait_training.h"
#include "support/allocation_counter.h"
#include "support/small_model.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;
using tdbn::test::small_config;
using tdbn::test::small_set;

namespace {

GaitModel bundled_original() {
    auto m = gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn");
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
    return std::move(m).value();
}

// The bundled model with its top layer replaced by a free one of random parameters.
GaitModel with_free_top_layer(GaitModel m) {
    const TopLayer& t = m.network.top;
    Rng rng(5);
    m.network.top =
        top_layer_create(TopLayerMode::kFree, t.visible_count(), t.history, t.frame_step,
                         t.label_units, t.control_channels, 15, 0.05f, rng);
    return m;
}

// Allocations made by 40 running steps alternating walk and run every 7 steps.
long allocations_while_stepping(GaitGenerator& g) {
    g.step(GaitCommand::single(0));  // not measured: the claim is about running steps
    const long before = allocation_count();
    for (int s = 0; s < 40; ++s) g.step(GaitCommand::single((s / 7) % 2));
    return allocation_count() - before;
}

}  // namespace

TEST_CASE(
    "the allocation counter sees operator new, Eigen's heap (std::malloc) and allocations inside "
    "the engine") {
    long probe = allocation_count();
    { std::vector<int> v(10); }
    CHECK(allocation_count() > probe);
    probe = allocation_count();
    { Eigen::VectorXf v(1000); }
    CHECK(allocation_count() > probe);
    const GaitModel m = bundled_original();
    const TopLayer& t = m.network.top;
    const Mat x = Mat::Zero(t.conditioning_count(), 1);
    const Mat y = Mat::Zero(1, t.control_channels);
    probe = allocation_count();
    const Mat p = top_layer_predict(t, x, y, 0.6f,
                                    Mat());  // its result and temporaries are Eigen heap arrays
    CHECK(allocation_count() > probe);
    CHECK(p.rows() == t.visible_count());
}

TEST_CASE(
    "a running generator step allocates nothing: clamped top layer (bundled model) and free top "
    "layer") {
    const GaitModel clamped = bundled_original();
    REQUIRE(clamped.network.top.mode == TopLayerMode::kClamped);
    GaitGenerator a(clamped);
    CHECK(allocations_while_stepping(a) == 0);
    const GaitModel free_model = with_free_top_layer(clamped);
    GaitGenerator b(free_model);
    CHECK(allocations_while_stepping(b) == 0);
}

TEST_CASE("the free top layer's generator step equals top_layer_predict on the same history") {
    const GaitModel m = with_free_top_layer(bundled_original());
    const TopLayer& t = m.network.top;
    const int nh = t.visible_count();
    // The generator's starting history: the seed frames' hidden probabilities, oldest first.
    const Mat seed = tdbn_encode(m.network, m.normaliser.encode(m.seed_features).cast<Real>(),
                                 m.network.feature_temperature);
    REQUIRE(seed.cols() >= t.history);
    Mat x(t.conditioning_count(), 1);
    for (int k = 0; k < t.history; ++k) x.block(k * nh, 0, nh, 1) = seed.col(k);
    GaitGenerator g(m);
    const Real temperature = m.config.generation.temperature;
    double worst = 0;
    for (int s = 0; s < 12; ++s) {
        const int gait = s < 6 ? 0 : 1;
        const Mat expected = top_layer_predict(t, x, Mat::Constant(1, 1, static_cast<Real>(gait)),
                                               temperature, x.bottomRows(nh));
        g.step(GaitCommand::single(gait));
        worst = std::max(worst,
                         static_cast<double>((g.hidden() - expected.col(0)).cwiseAbs().maxCoeff()));
        // Oldest out, the prediction in.
        x.topRows(x.rows() - nh) = x.bottomRows(x.rows() - nh).eval();
        x.bottomRows(nh) = g.hidden();
    }
    MESSAGE("largest difference from top_layer_predict over 12 steps: " << worst);
    CHECK(worst < 1e-5);
    // The prediction is not trivially the history: the free layer moves it.
    CHECK((g.hidden() - seed.col(t.history - 1)).cwiseAbs().maxCoeff() > 1e-3);
}

TEST_CASE(
    "a clamped generator step allocates nothing and is deterministic, with and without root "
    "motion") {
    for (const bool root_motion : {false, true}) {
        CAPTURE(root_motion);
        GaitConfig cfg = small_config();
        cfg.root_motion = root_motion;
        auto m = gait_train(small_set(), cfg, Variant::kOriginal, 2, 1, nullptr, nullptr).value();
        CHECK(m.layout.has_root_motion() == root_motion);
        CHECK(m.layout.feature_count() == 3 + 3 + 3 + (root_motion ? kRootMotionChannels : 0));
        // The layout comes back from the saved configuration.
        auto back = gait_model_from_file(
            model_file_decode(model_file_encode(gait_model_to_file(m)), "mem").value(), "mem");
        REQUIRE(back.ok());
        CHECK(back.value().layout.has_root_motion() == root_motion);
        GaitGenerator a(m), b(m);
        a.step(GaitCommand::single(0));
        b.step(GaitCommand::single(0));
        {
            const long probe = allocation_count();
            std::vector<int> v(10);  // the counter sees allocations
            CHECK(allocation_count() > probe);
        }
        const long before = allocation_count();
        for (int s = 1; s < 30; ++s) a.step(GaitCommand::single(s % 2));
        CHECK(allocation_count() == before);
        for (int s = 1; s < 30; ++s) b.step(GaitCommand::single(s % 2));
        CHECK(std::equal(a.frame().begin(), a.frame().end(), b.frame().begin()));
        a.reset();
        b.reset();
        a.step(GaitCommand::single(1));
        b.step(GaitCommand::single(1));
        CHECK(std::equal(a.frame().begin(), a.frame().end(), b.frame().begin()));
    }
}

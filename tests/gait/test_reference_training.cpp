// Training on the reference split (CMU data, see test_support.h): quality of every layer after
// 200 + 40 epochs, and byte-for-byte regeneration of the bundled original model from its seed.
#include <doctest/doctest.h>

#include <cstdio>

#include "core/text_scanner.h"
#include "gait/gait_training.h"
#include "test_support.h"

using namespace tdbn;

TEST_CASE(
    "reference split: RBM reconstruction <= 0.12, top-layer prediction <= 0.02, bundled model "
    "regenerates") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    auto cfg = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/paper.json");
    REQUIRE(cfg.ok());
    auto set = training_set_load(*dir + "/35", cfg.value());
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().message));
    TrainingCurves curves;
    auto model = gait_train(set.value(), cfg.value(), Variant::kOriginal, 1, 2, nullptr, &curves);
    REQUIRE(model.ok());
    std::printf(
        "reference training (original, seed 1, 2 threads): layer 1 %.2f s, layer 2 %.2f s\n",
        curves.layer1_seconds, curves.layer2_seconds);
    for (std::size_t p = 0; p < curves.rbm.size(); ++p) {
        const EpochStats& last = curves.rbm[p].back();
        std::printf("  RBM %-10s reconstruction MSE %.4f  free energy %.3f\n",
                    model.value().layout.part_names[p].c_str(), last.recon_error, last.free_energy);
        CHECK(last.recon_error <= 0.12);
    }
    std::printf("  top layer one-step prediction MSE %.5f\n", curves.top.back().recon_error);
    CHECK(curves.top.back().recon_error <= 0.02);
    auto bundled = file_read_all(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn");
    REQUIRE(bundled.ok());
    CHECK_MESSAGE(
        model_file_encode(gait_model_to_file(model.value())) == bundled.value(),
        "assets/models/original.tdbn differs from a model retrained with seed 1 and 2 threads");
}

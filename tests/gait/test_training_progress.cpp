// A training's epoch reports as progress reports: layer 1 once every RBM has finished an epoch.
#include <doctest/doctest.h>

#include <cmath>

#include "gait/training_progress.h"

using namespace tdbn;

TEST_CASE("TrainingReports: layer 1 when every RBM has finished the epoch, then layer 2") {
    TdbnConfig cfg;
    cfg.layer1.epochs = 4;
    cfg.layer2.epochs = 2;
    TrainingReports reports(cfg, 2);
    EpochStats s;
    s.epoch = 0;
    s.seconds = 1.0;
    s.recon_error = 0.2;
    CHECK(!reports.on_epoch(1, 0, s));  // RBM 1 has not finished epoch 0
    s.recon_error = 0.4;
    const auto first = reports.on_epoch(1, 1, s);
    REQUIRE(first);
    CHECK(first->stage == "layer 1 (2 RBMs)");
    CHECK(first->step == 1);
    CHECK(first->total == 4);
    CHECK(first->figures == "recon error 0.3000 (mean)");
    CHECK(first->seconds_left == doctest::Approx(3.0));  // 1 s an epoch, 3 to go
    CHECK(!reports.on_epoch(1, 5, s));                   // no such RBM
    CHECK(!reports.on_epoch(2, -1, EpochStats{}));       // layer 2 begins
    s.epoch = 1;
    s.seconds = 0.5;
    s.recon_error = 0.0125;
    const auto top = reports.on_epoch(2, 0, s);
    REQUIRE(top);
    CHECK(top->stage == "layer 2 (temporal)");
    CHECK(top->step == 2);
    CHECK(top->total == 2);
    CHECK(top->figures == "prediction error 0.01250");
    CHECK(top->seconds_left == 0.0);
}

TEST_CASE("TrainingReports: an epoch without monitoring figures shows the last ones computed") {
    TdbnConfig cfg;
    cfg.layer1.epochs = 3;
    cfg.layer2.epochs = 3;
    TrainingReports reports(cfg, 1);
    EpochStats s;
    s.recon_error = 0.25;
    REQUIRE(reports.on_epoch(1, 0, s));
    EpochStats skipped = unmonitored_epoch();
    skipped.epoch = 1;
    const auto layer1 = reports.on_epoch(1, 0, skipped);
    REQUIRE(layer1);
    CHECK(layer1->step == 2);
    CHECK(layer1->figures == "recon error 0.2500 (mean)");
    s.recon_error = 0.03;
    REQUIRE(reports.on_epoch(2, 0, s));
    skipped.epoch = 2;
    const auto layer2 = reports.on_epoch(2, 0, skipped);
    REQUIRE(layer2);
    CHECK(layer2->step == 3);
    CHECK(layer2->figures == "prediction error 0.03000");
}

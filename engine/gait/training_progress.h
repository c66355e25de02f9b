#pragma once
// A training's epoch reports (models/tdbn.h's TrainingProgress calls) as progress reports
// (core/progress_line.h): layer 1 once every RBM has finished an epoch, with the mean of their
// reconstruction errors; layer 2 at every epoch, with its prediction error; each with the time
// left in its layer. An epoch without monitoring figures shows the last ones computed.

#include <optional>
#include <vector>

#include "core/progress_line.h"
#include "models/tdbn.h"

namespace tdbn {

// The monitoring cadence of a training that only a progress line reads (`tdbn train` without
// --log): every tenth epoch and the last (MonitorEpochs, models/rbm.h).
constexpr int kProgressMonitorEvery = 10;

class TrainingReports {
  public:
    // For a training of `config`'s schedules with `parts` RBMs.
    TrainingReports(const TdbnConfig& config, int parts);
    // The report after TrainingProgress(layer, unit, stats), or nothing (a layer-1 epoch some RBM
    // has not finished yet; the call that says layer 2 begins).
    std::optional<ProgressReport> on_epoch(int layer, int unit, const EpochStats& stats);

  private:
    int layer1_epochs_, layer2_epochs_;
    std::vector<int> epoch_of_;  // per RBM: epochs finished
    std::vector<double> error_of_;
    int reported_ = 0;  // layer 1: epochs reported
    double layer2_error_ = 0;
};

}  // namespace tdbn

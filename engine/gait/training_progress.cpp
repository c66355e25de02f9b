#include "gait/training_progress.h"

#include <algorithm>
#include <cstdio>

namespace tdbn {

TrainingReports::TrainingReports(const TdbnConfig& config, int parts)
    : layer1_epochs_(config.layer1.epochs),
      layer2_epochs_(config.layer2.epochs),
      epoch_of_(static_cast<std::size_t>(std::max(parts, 0)), 0),
      error_of_(epoch_of_.size(), 0.0) {}

std::optional<ProgressReport> TrainingReports::on_epoch(int layer, int unit, const EpochStats& s) {
    ProgressReport r;
    char figures[96];
    if (layer == 1) {
        if (unit < 0 || unit >= static_cast<int>(epoch_of_.size())) return std::nullopt;
        epoch_of_[static_cast<std::size_t>(unit)] = s.epoch + 1;
        if (s.monitored) error_of_[static_cast<std::size_t>(unit)] = s.recon_error;
        const int done = *std::min_element(epoch_of_.begin(), epoch_of_.end());
        if (done <= reported_) return std::nullopt;
        reported_ = done;
        double error = 0;
        for (double e : error_of_) error += e / static_cast<double>(error_of_.size());
        r.stage = "layer 1 (" + std::to_string(error_of_.size()) + " RBMs)";
        r.step = done;
        r.total = layer1_epochs_;
        std::snprintf(figures, sizeof figures, "recon error %.4f (mean)", error);
        r.left_of = "in layer 1";
    } else {
        if (unit < 0) return std::nullopt;
        if (s.monitored) layer2_error_ = s.recon_error;
        r.stage = "layer 2 (temporal)";
        r.step = s.epoch + 1;
        r.total = layer2_epochs_;
        std::snprintf(figures, sizeof figures, "prediction error %.5f", layer2_error_);
        r.left_of = "in layer 2";
    }
    r.figures = figures;
    r.seconds_left = eta_seconds(s.seconds, r.step, r.total);
    return r;
}

}  // namespace tdbn

#include "app/frame_stages.h"

namespace tdbn::viewer {
namespace {

constexpr const char* kStageNames[] = {"events", "ui_build",  "model_steps",  "posing",  "update",
                                       "scene",  "ui_render", "plots_render", "capture", "swap"};
static_assert(std::size(kStageNames) == static_cast<std::size_t>(FrameStage::kCount));

}  // namespace

double FrameStages::lap(FrameStage stage) {
    if (!enabled_) return 0;
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    frame_[static_cast<std::size_t>(stage)] += seconds;
    last_ = now;
    return seconds;
}

void FrameStages::move(FrameStage from, FrameStage to, double seconds) {
    if (!enabled_) return;
    frame_[static_cast<std::size_t>(from)] -= seconds;
    frame_[static_cast<std::size_t>(to)] += seconds;
}

void FrameStages::frame_done() {
    if (!enabled_) return;
    if (++frames_ > kWarmupFrames) {
        for (std::size_t s = 0; s < total_.size(); ++s) total_[s] += frame_[s];
        plots_vertices_ += frame_plots_vertices_;
        ui_vertices_ += frame_ui_vertices_;
        ++timed_;
    }
    frame_.fill(0.0);
    frame_plots_vertices_ = frame_ui_vertices_ = 0;
}

void FrameStages::print_json(std::FILE* out, const char* indent) const {
    const double n = timed_ > 0 ? timed_ : 1;
    double sum = 0;
    std::fprintf(out, ",\n%s\"stages_frames\": %d,\n%s\"stages_ms\": {", indent, timed_, indent);
    for (std::size_t s = 0; s < total_.size(); ++s) {
        std::fprintf(out, "%s\"%s\": %.3f", s ? ", " : "", kStageNames[s], total_[s] / n * 1000.0);
        sum += total_[s];
    }
    std::fprintf(out,
                 "},\n%s\"stages_sum_ms\": %.3f,\n%s\"stages_fps\": "
                 "%.1f,\n%s\"imgui_vertices_per_frame\": {\"plots\": %.0f, \"rest\": %.0f}",
                 indent, sum / n * 1000.0, indent, sum > 0 ? n / sum : 0.0, indent,
                 static_cast<double>(plots_vertices_) / n, static_cast<double>(ui_vertices_) / n);
}

}  // namespace tdbn::viewer

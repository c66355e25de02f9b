#pragma once
// Where a displayed frame's time goes, for --benchmark: the wall time of each stage summed over
// the frames after a warm-up (the software renderer compiles its shader variants in the first
// frames). The GL stages end with glFinish while timing is on, so that each holds its own
// rasterisation (under a software renderer most of a frame) rather than leaving it all to the
// swap. Off (the default), every call returns at once.

#include <array>
#include <chrono>
#include <cstdio>

namespace tdbn::viewer {

enum class FrameStage : int {
    kEvents,       // the window's events (window only)
    kUiBuild,      // ImGui's new frame and the panels, plots included (CPU)
    kModelSteps,   // every character's generator steps
    kPosing,       // FK and skin matrices for every character (the CPU side of skinning)
    kUpdate,       // the rest of the app's update: input, requests, camera, the panels' figures
    kScene,        // the scene's draw calls (bodies, shadows, ground), rasterised
    kUiRender,     // ImGui's draw lists but the Plots window's, rasterised
    kPlotsRender,  // the Plots window's draw list, rasterised
    kCapture,      // screenshots and recording; headless, reading the frame back
    kSwap,         // presenting the frame (window only)
    kCount
};

class FrameStages {
  public:
    static constexpr int kWarmupFrames = 10;

    void enable() { enabled_ = true; }
    bool enabled() const { return enabled_; }
    // Starts a frame's clock (before its first stage).
    void start() {
        if (enabled_) last_ = Clock::now();
    }
    // The time since the last lap (or start) goes to `stage`; returns it (seconds).
    double lap(FrameStage stage);
    // Adds ImGui vertices drawn this frame, of the Plots panel or of the rest.
    void count_vertices(bool plots, int vertices) {
        if (enabled_) (plots ? frame_plots_vertices_ : frame_ui_vertices_) += vertices;
    }
    // Moves `seconds` already counted in `from` to `to` (a stage timed inside another).
    void move(FrameStage from, FrameStage to, double seconds);
    // Ends a frame: its stages count once the warm-up is over.
    void frame_done();
    int frames_timed() const { return timed_; }
    // ,"stages_ms": {...} (mean per timed frame), "stages_frames", the frame rate their sum
    // gives, and ImGui's vertices per frame, as JSON members after `indent`.
    void print_json(std::FILE* out, const char* indent) const;

  private:
    using Clock = std::chrono::steady_clock;
    bool enabled_ = false;
    Clock::time_point last_{};
    std::array<double, static_cast<int>(FrameStage::kCount)> frame_{}, total_{};
    int frames_ = 0, timed_ = 0;
    long frame_plots_vertices_ = 0, frame_ui_vertices_ = 0, plots_vertices_ = 0, ui_vertices_ = 0;
};

}  // namespace tdbn::viewer

#pragma once
// The viewer's Dear ImGui panels. They edit a plain UiState and read plain figures; the app
// applies the state to the engine. The only module that includes imgui.h (with the backends'
// frame calls in ui/imgui_frame.cpp).

#include <array>
#include <string>
#include <vector>

#include "gait/gait_vocabulary.h"
#include "ui/clip_view.h"

namespace tdbn::viewer {

struct UiState {
    GaitCommand command_target = GaitCommand::single(0);  // over the view's gaits; buttons and keys set one gait
    bool paused = false;
    bool step_once = false;
    float speed = 1.0f;           // 0.1x .. 4x
    int scrub = 0;                // steps behind live (0: live)
    int variant = 0;              // bundled variant shown in single mode
    bool side_by_side = false;
    bool follow_root = true;
    bool reset_camera = false;
    bool show_plots = true;
    bool screenshot = false;
    bool show_joints = false;
    // Model panel: open a .tdbn file, save the shown model.
    std::array<char, 512> model_path{};
    bool open_model = false, save_model = false;
    // Training panel.
    std::array<char, 512> data_path{};
    int train_variant = 0, train_seed = 1, train_layer1_epochs = 200, train_layer2_epochs = 40;
    bool start_training = false;
    bool show_training = false;  // the Training panel starts expanded
    // Export panel: the recorded steps as motion files; PNG frames while recording.
    std::array<char, 512> export_dir{};
    bool export_bvh = true, export_amc = false, export_csv = true;
    bool export_motion = false;
    bool record_frames = false;
    ClipControls clip;  // the Clip panel (ui/clip_view.h)
};

inline constexpr int kPlotChannels = 11;
inline constexpr int kPlotSteps = 300;
inline constexpr int kMaxSeries = 8;

// What the panels show; filled by the app each frame into fixed-size storage.
struct UiView {
    std::vector<std::string> gaits;  // the command's gaits, in order (the first character's)
    GaitCommand command;          // command in force (after smoothing)
    int step = 0;                 // model steps so far
    double step_rate = 40;
    double fps = 0, frame_ms = 0, step_us = 0;
    int series = 0;
    std::array<std::string, kMaxSeries> labels;
    std::array<std::array<float, 3>, kMaxSeries> colours{};
    std::array<const char*, kPlotChannels> channel_names{};
    // values[series][channel][k], k = 0 oldest .. kPlotSteps-1 newest (degrees)
    std::array<std::array<std::array<float, kPlotSteps>, kPlotChannels>, kMaxSeries> values{};
    int valid_steps = 0;          // how many of the kPlotSteps are filled
    // The command of each plotted step: the weight of each gait.
    std::array<std::array<float, kMaxGaits>, kPlotSteps> commands{};
    std::array<int, 16> markers{};  // positions (0..kPlotSteps-1) where a command change began
    int marker_count = 0;
    std::array<std::array<float, 2>, kMaxSeries> label_at{};  // screen position of each label (pixels)
    std::array<const char*, kMaxSeries> recognised{};  // the gait the recogniser names per series, or nullptr
    std::array<const char*, kMaxSeries> recogniser_source{};  // what each was fitted on
    std::array<float, kMaxSeries> ground_speed{};  // m/s over the last second; < 0: walks in place
    std::vector<std::string> variant_names;
    std::string message;          // last error or notice
    // Training panel.
    bool training_running = false;
    double training_fraction = 0;
    std::string training_stage;
    std::vector<float> curve_rbm_recon, curve_rbm_free_energy, curve_top_recon;  // per epoch
    // Export panel.
    int recorded_steps = 0, recorded_frames = 0;
    ClipView clip;  // the Clip panel
};

// Draws every panel; returns true if the UI wants the mouse (the camera should ignore it).
bool ui_draw(UiState& state, const UiView& view);
// The Clip panel (ui/clip_panel.cpp): a captured clip, its playback and the model's analysis.
void clip_panel(UiState& state, const UiView& view);

// Text and plain rectangles at pixel positions over the scene (figures such as the contact sheet).
struct OverlayText {
    float x = 0, y = 0;             // top left, pixels from the top left of the image
    std::string text;
    std::array<float, 3> colour{0.1f, 0.1f, 0.1f};
};
struct OverlayRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::array<float, 3> colour{1.0f, 1.0f, 1.0f};
};
void ui_draw_overlay(const std::vector<OverlayRect>& rects, const std::vector<OverlayText>& texts);

// ImGui context and the OpenGL3 backend, around the platform's own backend calls.
void ui_create();
bool ui_gl_init();
void ui_new_frame();   // after the platform's new frame
// Without a platform backend (headless): display size and frame time set here.
void ui_new_frame_headless(int width, int height, double dt);
void ui_render();      // draws ImGui over the scene
void ui_gl_shutdown();  // before the platform backend's shutdown
void ui_destroy();     // last

}  // namespace tdbn::viewer

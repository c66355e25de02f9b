#pragma once
// The viewer's Dear ImGui panels. They edit a plain UiState and read plain figures; the app
// applies the state to the engine. The only module that includes imgui.h (with the backends'
// frame calls in ui/imgui_frame.cpp). Where the panels go is ui/layout.h's; the 3-D view is the
// region they leave free, which ui_draw writes into UiState::view_region for the camera.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gait/gait_vocabulary.h"
#include "ui/clip_view.h"
#include "ui/layout.h"

namespace tdbn::viewer {

// The panels, in the order of the layout's table (ui/panels.cpp); a new panel is a new entry.
enum PanelId : int {
    kGaitPanel,
    kModelPanel,
    kExportPanel,
    kStatsPanel,
    kClipPanel,
    kTrainingPanel,
    kPlotsPanel,
    kPanelCount
};

struct UiState {
    GaitCommand command_target =
        GaitCommand::single(0);  // over the view's gaits and styles; buttons and keys set one
    bool paused = false;
    bool step_once = false;
    float speed = 1.0f;  // 0.1x .. 4x
    int scrub = 0;       // steps behind live (0: live), below the recorded steps
    int variant = 0;     // the character shown in single mode
    bool side_by_side = false;
    int highlight = -1;  // side by side: the character in full colour, the others faded (-1: none)
    bool follow_root = true;
    float heading = 0.0f;  // the heading the characters steer towards, degrees (+ left): A/D,
                           // arrows, the slider
    bool reset_camera = false;
    bool show_plots = true;
    bool screenshot = false;
    bool show_joints = false;
    // Model panel: open a .tdbn file, save the shown model.
    std::array<char, 512> model_path{};
    bool open_model = false, save_model = false;
    // Training panel: the data folder and its skeleton ("": the configuration's), the variant,
    // the seed (0..2^64-1, typed as text: digits only) and the epochs (1..kMaxEpochs).
    // A configuration file ("": the reference) gives the data description (BVH clips by labels,
    // styles) and the schedule; the epochs fields replace its own.
    std::array<char, 512> data_path{}, skeleton_path{}, config_path{};
    int train_variant = 0, train_layer1_epochs = 200, train_layer2_epochs = 40;
    std::uint64_t train_seed = 1;
    std::array<char, 24> seed_text{'1'};
    bool start_training = false;
    bool show_training = false;  // the Training panel starts expanded
    // Export panel: the recorded steps as motion files; PNG frames while recording.
    std::array<char, 512> export_dir{};
    bool export_bvh = true, export_amc = false, export_csv = true;
    bool export_motion = false;
    bool record_frames = false;
    ClipControls clip;  // the Clip panel (ui/clip_view.h)
    // Layout: each panel's state (collapsed, moved, measured), and a request to start afresh.
    std::array<PanelState, kPanelCount> panels{};
    bool layout_ready = false;  // false: the panels get their default states on the next frame
    bool reset_layout = false;
    // Written by ui_draw: where the 3-D view shows (the region the panels leave free), as
    // fractions of the display's width and height from the top left.
    Rect view_region{0.0f, 0.0f, 1.0f, 1.0f};
    // Written by ui_draw: true when no panel floats, so none overlaps another; then the expanded
    // panels leave their background to the renderer, which fills their rectangles with
    // `panel_background` (RGB) after the scene: a software renderer clears pixels for much less
    // than it blends them.
    bool panels_prefilled = false;
    std::array<float, 3> panel_background{};
};

inline constexpr int kMaxEpochs = 5000;
inline constexpr int kPlotChannels = 11;
inline constexpr int kPlotSteps = 300;
inline constexpr int kMaxSeries = 8;

// A panel's one status line: the outcome of the last action taken in it.
struct StatusLine {
    std::string text;
    bool error = false;
};

// What the panels show; filled by the app each frame into fixed-size storage.
struct UiView {
    std::vector<std::string> gaits;   // the command's gaits, in order (the first character's)
    std::vector<std::string> styles;  // its styles, in order; empty when its model has none
    GaitCommand command;              // command in force (after smoothing)
    int step = 0;                     // model steps so far
    double step_rate = 40;
    double fps = 0, frame_ms = 0, step_us = 0;
    int series = 0;
    std::array<std::string, kMaxSeries> labels;
    std::array<std::string, kMaxSeries> short_labels;  // for labels with little room
    std::array<std::array<float, 3>, kMaxSeries> colours{};
    std::array<bool, kMaxSeries> faded{};  // drawn faded (another is highlighted)
    std::array<const char*, kPlotChannels> channel_names{};
    // values[series][channel][k], k = 0 oldest .. kPlotSteps-1 newest (degrees)
    std::array<std::array<std::array<float, kPlotSteps>, kPlotChannels>, kMaxSeries> values{};
    int valid_steps = 0;  // how many of the kPlotSteps are filled
    // The command of each plotted step: the weight of each gait, and of each style (style 0 has
    // what the others leave).
    std::array<std::array<float, kMaxGaits>, kPlotSteps> commands{};
    std::array<std::array<float, kMaxStyles>, kPlotSteps> style_commands{};
    std::array<int, 16> markers{};  // positions (0..kPlotSteps-1) where a command change began
    int marker_count = 0;
    std::array<std::array<float, 2>, kMaxSeries>
        label_at{};  // screen position of each label (pixels)
    std::array<const char*, kMaxSeries>
        recognised{};  // the gait the recogniser names per series, or nullptr
    std::array<const char*, kMaxSeries> recognised_style{};   // and the style, or nullptr
    std::array<const char*, kMaxSeries> recogniser_source{};  // what each was fitted on
    std::array<float, kMaxSeries> ground_speed{};  // m/s over the last second; < 0: walks in place
    float heading = 0.0f;  // the first shown character's facing now, degrees (+ left)
    bool travels = false;  // some character travels (steering means something)
    // The first shown character turns by its model's learned turn input: the turn it asks of the
    // model now and the turn the model makes (degrees per second, smoothed).
    bool learned_turn = false;
    float turn_asked = 0.0f, turning = 0.0f;
    std::vector<std::string> variant_names;             // every character's label
    std::vector<std::array<float, 3>> variant_colours;  // and colour
    float content_aspect =
        0.5f;  // width over height of the shown characters, as the camera sees them
    std::array<StatusLine, kPanelCount> status;  // per panel; errors also go to stderr
    // Training panel.
    bool training_running = false;
    double training_fraction = 0;
    std::string training_stage;
    // Per epoch: layer 1's mean over the RBMs that have reached the epoch, and each RBM's own.
    std::vector<float> curve_rbm_recon, curve_rbm_free_energy, curve_top_recon;
    std::vector<std::vector<float>> curve_part_recon, curve_part_free_energy;
    int layer1_epochs = 0, layer2_epochs = 0;  // of the run in progress
    // The clicked goal's ring on the floor (pixels), goal_points of them (0: no goal).
    std::array<std::array<float, 2>, 24> goal_ring{};
    int goal_points = 0;
    // The timeline and the Export panel: steps recorded (the scrub slider's range), frames.
    int recorded_steps = 0, recorded_frames = 0;
    ClipView clip;  // the Clip panel
};

// Draws every panel where the layout puts it, and the hint line; returns true if the UI wants
// the mouse (the camera should ignore it).
bool ui_draw(UiState& state, const UiView& view);

// Text and plain rectangles at pixel positions over the scene (figures such as the contact sheet).
struct OverlayText {
    float x = 0, y = 0;  // top left, pixels from the top left of the image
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
void ui_new_frame();  // after the platform's new frame
// Without a platform backend (headless): display size and frame time set here.
void ui_new_frame_headless(int width, int height, double dt);
void ui_render();  // draws ImGui over the scene
// ui_render in runs of draw lists, for the frame stages: those of the Plots panel and the others
// apart, in ImGui's order (the same pixels); after each run, `after(plots, vertices, context)`.
void ui_render_parts(void (*after)(bool plots, int vertices, void* context), void* context);
// The GL name of ImGui's font atlas (made by the first ui_new_frame; 0 before).
unsigned ui_font_texture();
void ui_gl_shutdown();  // before the platform backend's shutdown
void ui_destroy();      // last

}  // namespace tdbn::viewer

#pragma once
// The viewer application: characters driven by the gait models, a fixed-timestep loop that
// steps them at the model's rate while rendering interpolates between steps, the camera, and the
// glue between the UI state and the engine. Knows neither GLFW nor ImGui (see app/run.cpp).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/background_training.h"
#include "app/character.h"
#include "capture/png_sequence.h"
#include "metrics/gait_metrics.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "synthesis/command_script.h"
#include "ui/panels.h"

namespace tdbn::viewer {

struct ViewerOptions {
    std::string assets = TDBN_ASSETS_DIR;     // holds models/{original,r,s,rs}.tdbn
    std::string shaders = TDBN_SHADERS_DIR;
    std::vector<std::string> models;          // .tdbn files instead of the bundled variants
    std::string variant = "original";
    std::string commands;                     // command script, steps at the model's rate
    std::string screenshot;                   // PNG written after the last frame
    std::string frame_log;                    // CSV: one row per rendered frame
    bool side_by_side = false;
    bool quit = false;                        // exit after --frames
    bool benchmark = false;                   // print frame timing as JSON at exit
    bool no_plots = false;
    bool joints = false;                      // joint markers over the bodies
    // Headless (OSMesa, no display): PNG frames into `out`, with the UI drawn when `ui`.
    bool headless = false, ui = false, video = true;
    std::string out = "frames";
    std::string data;                         // CMU folder for the recogniser and training (default: found)
    std::string train;                        // start training this variant at launch (Training panel)
    std::string export_dir = "tdbn-export";   // Export panel folder
    std::string contact_sheet;                // headless: write the transition contact sheet here
    int threads = 2;                          // headless PNG encoders
    int frames = 0;                           // 0: run until closed
    int width = 1280, height = 720;
    double speed = 1.0;
    double blend_rate = 0.1;                  // command change per step for buttons and keys
};

class ViewerApp {
public:
    bool init(const ViewerOptions& options, std::string& error);
    // Input, UI state and simulation for one displayed frame of length `dt` seconds.
    void update(double dt, const InputState& input, bool ui_has_mouse);
    void render(int width, int height);
    // Numbers for the panels (fixed storage, no allocation).
    UiView& view() { return view_; }
    UiState& state() { return state_; }
    bool finished() const;
    void shutdown();
    // After the last frame: screenshot, frame log, benchmark.
    bool write_outputs(int width, int height, std::string& error);
    bool screenshot_requested();
    // After the frame is drawn (UI included): PNG recording, when on.
    void capture_frame(int width, int height);
    // Adds a character (selected in single mode); used by model opening and training.
    void add_character(GaitModel model, const std::string& label);
    bool save_screenshot(const std::string& path, int width, int height, std::string& error);
    // The framebuffer as RGB, top row first.
    void read_pixels(int width, int height, std::vector<unsigned char>& rgb) { renderer_.read_pixels(width, height, rgb); }

    // For image tests and the contact sheet.
    void set_joint_markers(JointMarkers mode) { forced_markers_ = mode; }
    // The camera of the last render for a width x height image: world positions (metres) to clip
    // space.
    glm::mat4 view_projection(int width, int height) const;
    int character_count() const { return static_cast<int>(characters_.size()); }
    const Character& character(int i) const { return *characters_[static_cast<std::size_t>(i)]; }
    // Draws character i alone, seen from its side, into a rectangle of the framebuffer (x, y
    // from the bottom left).
    void render_tile(int i, int x, int y, int width, int height);

private:
    void step_all();
    void fill_view();
    void handle_requests();
    // A notice or an error for the panel; errors also go to stderr.
    void report(const std::string& message, bool is_error);
    void fit_recogniser();
    void export_motion();
    float offset_of(std::size_t i) const;
    static std::string default_data_dir(const ViewerOptions& o);
    glm::mat4 camera(int width, int height, glm::vec3& eye) const;
    JointMarkers markers() const;

    ViewerOptions options_;
    Renderer renderer_;
    std::vector<std::unique_ptr<Character>> characters_;
    std::vector<GpuMesh> meshes_, joint_meshes_;
    JointMarkers forced_markers_ = JointMarkers::kOff;
    std::vector<CommandChange> script_;
    UiState state_;
    UiView view_;
    double accumulator_ = 0, command_ = 0;
    int frame_ = 0;
    double yaw_ = 0.6, pitch_ = 0.25, distance_ = 4.5;
    glm::vec3 target_{0.0f, 0.9f, 0.0f}, pan_{0.0f};
    double last_x_ = 0, last_y_ = 0;
    bool dragging_ = false;
    float ground_ = 0;
    double step_seconds_total_ = 0, frame_seconds_total_ = 0, wall_seconds_ = 0;
    long steps_timed_ = 0;
    std::vector<std::array<double, 6>> log_;  // frame, step, command, root.RY, lfoot.RX, rfoot.RX
    std::array<int, 3> log_channels_{};
    std::vector<Shadow> shadow_scratch_ = std::vector<Shadow>(kMaxSeries);
    // The gait recogniser and each character's latest label.
    std::optional<GaitRecogniser> recogniser_;
    std::vector<int> labels_;
    std::vector<std::array<int, kPlotChannels>> plot_channels_;
    BackgroundTraining training_;
    TrainingSnapshot training_view_;
    std::unique_ptr<PngSequence> recording_;
    int recording_width_ = 0, recording_height_ = 0, recorded_frames_ = 0;
    static constexpr int kHistorySteps = 4096;
};

}  // namespace tdbn::viewer

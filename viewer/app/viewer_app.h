#pragma once
// The viewer application: the glue between the UI state and the engine. It owns the
// simulation (characters and their clock, app/simulation.h) and each character's slot in the
// scene (app/character_slot.h), the camera and its mouse (app/camera_controller.h), the steering
// (app/steering.h), the clip player, the panels' request handlers (app/panel_requests.h), the
// scene's passes (app/scene_pass.h), the frame log (app/frame_log.h) and the renderer; each frame
// it applies input and the panels' state, advances the simulation, and fills the panels' view.
// Knows neither GLFW nor ImGui (the loops in app/run.cpp and app/frame.cpp do).

#include <array>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/camera.h"
#include "app/camera_controller.h"
#include "app/character.h"
#include "app/character_slot.h"
#include "app/clip_player.h"
#include "app/frame_log.h"
#include "app/frame_stages.h"
#include "app/lanes.h"
#include "app/panel_requests.h"
#include "app/scene_pass.h"
#include "app/simulation.h"
#include "app/steering.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "ui/panels.h"

namespace tdbn::viewer {

struct ViewerOptions {
    std::string assets = TDBN_ASSETS_DIR;  // holds models/{original,r,s,rs}.tdbn
    std::string shaders = TDBN_SHADERS_DIR;
    std::vector<std::string> models;  // .tdbn files instead of the bundled variants
    std::string variant = "original";
    std::string commands;    // command script, steps at the model's rate
    std::string headings;    // heading script ("0@0,90@150"): target heading in degrees from a step
    std::string screenshot;  // PNG written after the last frame
    std::string frame_log;   // CSV: one row per rendered frame
    bool side_by_side = false;
    bool quit = false;       // exit after --frames
    bool benchmark = false;  // print frame timing, stage by stage, as JSON at exit
    bool no_plots = false;
    bool joints = false;  // joint markers over the bodies
    // Headless (OSMesa, no display): PNG frames into `out`, with the UI drawn when `ui`.
    bool headless = false, ui = false, video = true;
    bool force = false;  // headless: overwrite frames already in `out`
    std::string out = "frames";
    std::string data;   // data folder for the recognisers and training (default: found)
    std::string train;  // start training this variant at launch (Training panel)
    std::string export_dir = "tdbn-export";  // Export panel folder
    std::string contact_sheet;               // headless: write the transition contact sheet here
    int threads = 2;                         // headless PNG encoders
    int frames = 0;                          // 0: run until closed
    int width = 1280, height = 720;
    double speed = 1.0;
    double blend_rate = 0.1;     // command change per step for buttons and keys
    std::string clip, clip_asf;  // a captured clip to play and analyse (app/clip_player.h), its ASF
};

class ViewerApp {
  public:
    ViewerApp() : simulation_(kHistorySteps) {}

    bool init(const ViewerOptions& options, std::string& error);
    // Input, UI state and simulation for one displayed frame of length `dt` seconds, and the
    // camera for a width x height image (it frames the shown characters into the region the
    // panels leave free, UiState::view_region).
    void update(double dt, const InputState& input, bool ui_has_mouse, int width, int height);
    void render(int width, int height);
    // Numbers for the panels (fixed storage, no allocation).
    UiView& view() { return view_; }
    UiState& state() { return state_; }
    bool finished() const;
    void shutdown();
    // After the last frame: screenshot, frame log, benchmark.
    bool write_outputs(int width, int height, std::string& error);
    // After a frame is drawn (UI included): a screenshot when one was asked for (F12 or the
    // button), and PNG recording when it is on.
    void after_frame(int width, int height);
    // Adds a character (selected in single mode); used by model opening and training.
    void add_character(GaitModel model, const std::string& label);
    bool save_screenshot(const std::string& path, int width, int height, std::string& error);
    // Per-stage frame timing (on with --benchmark; app/frame_stages.h).
    FrameStages& stages() { return stages_; }
    // The panels' font atlas (ui_font_texture): sampled with nearest filtering (the same pixels,
    // cheaper under a software renderer); 0 is ignored.
    void set_ui_texture(unsigned texture) {
        if (texture != 0 && texture != ui_texture_)
            renderer_.use_nearest_filtering(ui_texture_ = texture);
    }
    // Waits until GL has drawn everything asked so far (for the stage timing).
    void finish_gl() { renderer_.finish(); }
    // The framebuffer as RGB, top row first.
    void read_pixels(int width, int height, std::vector<unsigned char>& rgb) {
        renderer_.read_pixels(width, height, rgb);
    }

    // For image tests and the contact sheet.
    void set_joint_markers(JointMarkers mode) { scene_.force_joint_markers(mode); }
    // Where FK puts each joint of the shown (single mode) character in a width x height image:
    // pixel coordinates from the top left, as the camera of the last render projects them.
    void joint_pixels(int width, int height, std::vector<glm::vec2>& out) const;
    // The same for character i (wherever it stands, side by side or not).
    void joint_pixels(int i, int width, int height, std::vector<glm::vec2>& out) const;
    // Whether character i is drawn: all side by side, else the chosen one.
    bool shown(int i) const { return state_.side_by_side || i == state_.variant; }
    const OrbitCamera& camera() const { return camera_.camera(); }
    int character_count() const { return simulation_.count(); }
    const Character& character(int i) const { return simulation_.character(i); }
    // Where character i's root is drawn (world, metres): side by side, in its lane of the group.
    glm::vec3 drawn_root(int i) const;
    // The clicked point on the floor the shown characters walk to (x, z), if any.
    const std::optional<glm::vec2>& goal() const { return steering_.goal(); }
    // The camera of the last render for a width x height image: world positions (metres) to clip
    // space.
    glm::mat4 view_projection(int width, int height) const;
    // The body character i is drawn with under camera `vp` in a width x height image: the coarse
    // one while the body is under kCoarseBelowPixels tall on the screen (software GL sets up every
    // triangle, however small), or off it.
    BodyDetail body_detail(int i, const glm::mat4& vp, int width, int height) const;
    static constexpr float kCoarseBelowPixels = 260.0f;
    // Draws character i alone, seen from its side, into a rectangle of the framebuffer (x, y
    // from the bottom left).
    void render_tile(int i, int x, int y, int width, int height);

  private:
    static constexpr int kHistorySteps = 4096;
    // Set-up: the characters of `o` (the bundled variants or the models named), then the
    // scripts; false with `error` set.
    bool load_characters(const ViewerOptions& o, std::string& error);
    bool load_scripts(const ViewerOptions& o, std::string& error);
    // The panels' first state and figures from `o` and the first character.
    void set_up_panels(const ViewerOptions& o);
    // The Training and Clip panels' start (--train, --clip); false with `error` set.
    bool start_panels(const ViewerOptions& o, std::string& error);

    void apply_input(const InputState& input, bool ui_has_mouse);
    // The keys and a clicked goal set the target heading (app/steering.h).
    void steer(const InputState& input, double dt);
    // The clock and the simulation for this frame (timed as the model's stages).
    void advance(double dt);
    // Frames the shown characters again when which are shown, the region or the image size has
    // changed (or the camera was reset); otherwise follows them.
    void frame_characters(double dt, int width, int height);
    // A box around the shown characters that holds them in any pose of their gait (their
    // joints, an envelope about each root, the head and the label above it).
    Bounds shown_bounds() const;
    // Where character i is drawn relative to where it is (side by side: its lane in the group).
    glm::vec3 offset_of(int i) const;
    void settle_timeline();
    void fill_view();
    // The Clip panel's requests (app/clip_player.h) and the clip's clock; a clip opened or
    // closed is framed afresh.
    void update_clip(double dt, bool per_frame);
    // The panels' requests (app/panel_requests.h), acting on this app.
    void handle_requests();
    // The shown characters' shadows and the clicked goal's spot, for the ground.
    void gather_shadows();
    // The clicked goal's ring on the floor, in pixels, for the panels to draw over the scene.
    void project_goal(const glm::mat4& vp, int width, int height);
    // The shown characters' bodies, joint markers and label positions.
    void draw_characters(const glm::mat4& vp, int width, int height);

    ViewerOptions options_;
    Renderer renderer_;
    Simulation simulation_;
    std::vector<CharacterSlot> slots_;  // one per character of the simulation, in its order
    Lanes lanes_;
    CameraController camera_;
    Steering steering_;
    ClipPlayer clip_player_;
    PanelRequests requests_;
    UiState state_;
    UiView view_;
    ScenePass scene_;
    FrameLog frame_log_;
    FrameStages stages_;
    float ground_ = 0;         // the floor's height, metres (the first character's)
    bool was_paused_ = false;  // the clock was paused last frame
    unsigned ui_texture_ = 0;  // the panels' font atlas, once filtered
};

}  // namespace tdbn::viewer

#pragma once
// What the app does with the panels' buttons (UiState's requests): one handler per panel, in a
// table beside the panels' own (ui/panels.cpp). Each outcome goes to the status line of its panel
// (errors also to stderr); none stops the viewer. The Gait panel's keys and sliders and the Clip
// panel's requests are applied where the clock runs (app/viewer_app.cpp, app/clip_player.h).

#include <functional>
#include <string>

#include "app/background_training.h"
#include "app/recorder.h"
#include "app/simulation.h"
#include "render/renderer.h"
#include "ui/panels.h"

namespace tdbn::viewer {

// A notice or an error on the status line of `panel`; errors also go to stderr.
void report(UiView& view, PanelId panel, const std::string& message, bool is_error);

// What the handlers act on this frame.
struct PanelContext {
    UiState& state;
    UiView& view;
    const Simulation& simulation;
    // Adds a character to the simulation and the scene (a model opened or trained).
    const std::function<void(GaitModel, const std::string&)>& add_character;
    bool clip_shown;  // a clip is open: the view shows it rather than the models
};

class PanelRequests {
  public:
    // The Model, Training and Export panels' requests, in that order, and the training's
    // progress. A model opened or trained is added and selected.
    void handle(const PanelContext& context);
    // After a frame is drawn (UI included): a screenshot when one was asked for (F12 or the
    // button), a new numbered file in the export folder; and a frame when recording is on.
    void after_frame(UiState& state, UiView& view, Renderer& renderer, int width, int height);
    // Ends a recording under way.
    void shutdown();

  private:
    void model_panel(const PanelContext& c);
    void training_panel(const PanelContext& c);
    void export_panel(const PanelContext& c);
    void start_training(const PanelContext& c);
    void poll_training(const PanelContext& c);
    void clear_training_view(UiView& view);

    FrameRecorder recorder_;
    BackgroundTraining training_;
    std::string training_label_;  // the name of the model being trained, from its request
    TrainingSnapshot training_view_;
};

// The framebuffer of `renderer` (width x height) as a PNG at `path`; false with `error` set.
bool save_screenshot(Renderer& renderer, const std::string& path, int width, int height,
                     std::string& error);

}  // namespace tdbn::viewer

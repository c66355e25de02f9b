#include "app/panel_requests.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "app/user_paths.h"
#include "capture/png_file.h"

namespace tdbn::viewer {

// The panels with requests, in the order they are handled each frame (a panel's requests may act
// on what an earlier one did: a model opened, then saved).
struct RequestHandler {
    PanelId panel;
    void (PanelRequests::*handle)(const PanelContext&);
};

void report(UiView& view, PanelId panel, const std::string& message, bool is_error) {
    StatusLine& line = view.status[static_cast<std::size_t>(panel)];
    line.text = message;
    line.error = is_error;
    if (is_error) std::fprintf(stderr, "tdbn-viewer: error: %s\n", message.c_str());
}

void PanelRequests::handle(const PanelContext& c) {
    static constexpr std::array<RequestHandler, 3> kHandlers = {{
        {kModelPanel, &PanelRequests::model_panel},
        {kTrainingPanel, &PanelRequests::training_panel},
        {kExportPanel, &PanelRequests::export_panel},
    }};
    for (const RequestHandler& h : kHandlers) (this->*h.handle)(c);
}

// Open a .tdbn file (added and selected); save the shown model, never over a file.
void PanelRequests::model_panel(const PanelContext& c) {
    UiState& st = c.state;
    if (st.open_model) {
        st.open_model = false;
        const std::string path = st.model_path.data();
        if (const std::string problem = model_file_problem(path); !problem.empty()) {
            report(c.view, kModelPanel, problem, true);
        } else if (auto m = gait_model_load(path)) {
            c.add_character(std::move(m).value(), model_label(path));
            st.variant = c.simulation.count() - 1;
            report(c.view, kModelPanel, "opened " + path, false);
        } else {
            report(c.view, kModelPanel, m.error().message, true);
        }
    }
    if (!st.save_model) return;
    st.save_model = false;
    const std::string path = st.model_path.data();
    const Character& ch = c.simulation.character(st.variant);
    const Result<std::string> target = unused_model_path(path);
    if (const std::string problem = save_path_problem(path); !problem.empty())
        report(c.view, kModelPanel, problem, true);
    else if (!target)
        report(c.view, kModelPanel, target.error().message, true);
    else if (auto saved = gait_model_save(target.value(), ch.model(), true))
        report(c.view, kModelPanel, "saved " + ch.label() + " as " + target.value(), false);
    else
        report(c.view, kModelPanel, saved.error().message, true);
}

void PanelRequests::training_panel(const PanelContext& c) {
    if (c.state.start_training) start_training(c);
    if (c.view.training_running) poll_training(c);
}

void PanelRequests::start_training(const PanelContext& c) {
    UiState& st = c.state;
    st.start_training = false;
    TrainingRequest r;
    r.data = st.data_path.data();
    r.skeleton = st.skeleton_path.data();
    r.config = st.config_path.data();
    r.variant = static_cast<Variant>(std::clamp(st.train_variant, 0, 3));
    r.seed = st.train_seed;
    r.layer1_epochs = std::clamp(st.train_layer1_epochs, 1, kMaxEpochs);
    r.layer2_epochs = std::clamp(st.train_layer2_epochs, 1, kMaxEpochs);
    clear_training_view(c.view);  // the last run's outcome is not this one's
    std::string error = data_folder_problem(r.data, r.skeleton, r.config);
    if (error.empty() && training_.start(r, error)) {
        c.view.training_running = true;
        training_label_ =
            "trained " + std::string(variant_name(r.variant)) + " s" + std::to_string(r.seed);
        report(c.view, kTrainingPanel,
               "training " + std::string(variant_name(r.variant)) + ", seed " +
                   std::to_string(r.seed) + " on " + r.data,
               false);
    } else {
        report(c.view, kTrainingPanel, error, true);
    }
}

void PanelRequests::clear_training_view(UiView& view) {
    training_view_ = TrainingSnapshot{};
    view.training_fraction = 0;
    view.training_stage.clear();
    view.curve_rbm_recon.clear();
    view.curve_rbm_free_energy.clear();
    view.curve_top_recon.clear();
    view.curve_part_recon.clear();
    view.curve_part_free_energy.clear();
    view.status[kTrainingPanel] = StatusLine{};
}

// The curves so far; when the run is over, its error or its model (added and selected).
void PanelRequests::poll_training(const PanelContext& c) {
    UiView& v = c.view;
    training_.snapshot(training_view_);
    v.training_fraction = training_view_.fraction;
    v.training_stage = training_view_.stage;
    v.curve_rbm_recon = training_view_.rbm_recon;
    v.curve_rbm_free_energy = training_view_.rbm_free_energy;
    v.curve_top_recon = training_view_.top_recon;
    v.curve_part_recon = training_view_.part_recon;
    v.curve_part_free_energy = training_view_.part_free_energy;
    v.layer1_epochs = training_view_.layer1_epochs;
    v.layer2_epochs = training_view_.layer2_epochs;
    if (!training_view_.finished) return;
    v.training_running = false;
    if (!training_view_.error.empty()) {
        v.training_stage = "failed";
        report(v, kTrainingPanel, training_view_.error, true);
    }
    if (auto m = training_.take_model()) {
        c.add_character(std::move(*m),
                        training_label_);  // the variant and seed it was started with
        c.state.variant = c.simulation.count() - 1;
        const std::string& label = c.simulation.character(c.state.variant).label();
        report(v, kTrainingPanel,
               c.clip_shown ? "training done: " + label +
                                  " added (the view shows the clip until it is closed)"
                            : "training done: now playing " + label,
               false);
    }
}

// The shown characters' recorded steps as motion files; PNG frames while recording is ticked.
void PanelRequests::export_panel(const PanelContext& c) {
    UiState& st = c.state;
    if (st.export_motion) {
        st.export_motion = false;
        std::vector<const Character*> shown;
        for (int i = 0; i < c.simulation.count(); ++i)
            if (st.side_by_side || i == st.variant) shown.push_back(&c.simulation.character(i));
        auto notice = export_recorded(shown, st.export_dir.data(),
                                      {st.export_bvh, st.export_amc, st.export_csv});
        if (notice)
            report(c.view, kExportPanel, notice.value(), false);
        else
            report(c.view, kExportPanel, notice.error().message, true);
    }
    if (st.record_frames != recorder_.recording()) {
        auto notice = recorder_.set_recording(st.record_frames, st.export_dir.data());
        if (!notice) {
            report(c.view, kExportPanel, notice.error().message, true);
            st.record_frames = recorder_.recording();
        } else if (!notice.value().empty()) {
            report(c.view, kExportPanel, notice.value(), false);
        }
    }
    c.view.recorded_frames = recorder_.frames();
}

void PanelRequests::after_frame(UiState& st, UiView& view, Renderer& renderer, int w, int h) {
    if (st.screenshot) {
        st.screenshot = false;
        auto path = numbered_path(st.export_dir.data(), "screenshot-", ".png");
        std::string error;
        if (!path)
            report(view, kExportPanel, path.error().message, true);
        else if (save_screenshot(renderer, path.value(), w, h, error))
            report(view, kExportPanel, "saved " + path.value(), false);
        else
            report(view, kExportPanel, error, true);
    }
    const std::string stopped = recorder_.capture(
        w, h, [&renderer](int width, int height, std::vector<unsigned char>& rgb) {
            renderer.read_pixels(width, height, rgb);
        });
    if (!stopped.empty()) {
        st.record_frames = false;  // the next update closes the sequence
        report(view, kExportPanel, stopped, stopped.rfind("recording stopped", 0) != 0);
    }
}

void PanelRequests::shutdown() {
    if (recorder_.recording()) (void)recorder_.set_recording(false, "");
}

bool save_screenshot(Renderer& renderer, const std::string& path, int w, int h,
                     std::string& error) {
    std::vector<unsigned char> rgb;
    renderer.read_pixels(w, h, rgb);
    return png_write_rgb(path, w, h, rgb.data(), error);
}

}  // namespace tdbn::viewer

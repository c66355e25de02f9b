#include "app/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include "capture/png_file.h"
#include "core/atomic_file.h"
#include "gait/gait_training.h"
#include "mocap/amc_io.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"
#include "synthesis/motion_csv.h"

namespace tdbn::viewer {
namespace {

constexpr const char* kVariants[] = {"original", "r", "s", "rs"};
constexpr const char* kVariantLabels[] = {"original", "R", "S", "R+S"};
constexpr std::array<float, 3> kColours[] = {{0.18f, 0.45f, 0.75f}, {0.80f, 0.22f, 0.20f}, {0.20f, 0.62f, 0.25f}, {0.55f, 0.38f, 0.72f},
                                             {0.90f, 0.55f, 0.10f}, {0.10f, 0.60f, 0.65f}, {0.45f, 0.45f, 0.45f}, {0.75f, 0.30f, 0.55f}};
constexpr int kColourCount = 8;
constexpr float kSpacing = 1.3f;  // metres between characters side by side
constexpr const char* kPlotNames[kPlotChannels] = {"root.RX", "root.RY", "root.RZ", "lhand.RX", "lhand.RZ", "rhand.RX",
                                                   "rhand.RZ", "lfoot.RX", "lfoot.RZ", "rfoot.RX", "rfoot.RZ"};

int labelled_channel(const Skeleton& s, const char* label) {
    const std::string l(label);
    const auto dot = l.find('.');
    const std::string ch = l.substr(dot + 1);
    const Channel c = ch == "RX" ? Channel::kRx : ch == "RY" ? Channel::kRy : Channel::kRz;
    return s.find_channel(l.substr(0, dot), c);
}

// A model's label: its file name without the folder and the .tdbn extension.
std::string model_label(const std::string& path) {
    std::string label = path.substr(path.find_last_of('/') + 1);
    if (label.size() > 5 && label.ends_with(".tdbn")) label.resize(label.size() - 5);
    return label;
}

// Pixel position (from the top left) of a world point in a width x height image; false behind the camera.
bool to_pixels(const glm::mat4& vp, const glm::vec3& p, int w, int h, glm::vec2& out) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    out = {(clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(w), (0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(h)};
    return clip.w > 0;
}

}  // namespace

bool ViewerApp::init(const ViewerOptions& o, std::string& error) {
    options_ = o;
    if (!o.commands.empty()) {
        auto script = command_script_parse(o.commands);
        if (!script) {
            error = script.error().message;
            return false;
        }
        script_ = script.value();
    }
    std::vector<std::pair<std::string, std::string>> sources;  // path, label
    if (!o.models.empty()) {
        for (const auto& m : o.models) sources.push_back({m, model_label(m)});
    } else {
        for (int i = 0; i < 4; ++i) sources.push_back({o.assets + "/models/" + kVariants[i] + ".tdbn", kVariantLabels[i]});
    }
    if (!renderer_.init(o.shaders, error)) return false;
    for (const auto& [path, label] : sources) {
        auto m = gait_model_load(path);
        if (!m) {
            error = m.error().message;
            return false;
        }
        add_character(std::move(m).value(), label);
    }
    ground_ = static_cast<float>(characters_.front()->ground_height());
    for (int i = 0; i < static_cast<int>(sources.size()); ++i)
        if (o.models.empty() && o.variant == kVariants[i]) state_.variant = i;
    state_.side_by_side = o.side_by_side && characters_.size() > 1;
    if (state_.side_by_side) distance_ = 8.2;
    state_.speed = static_cast<float>(std::clamp(o.speed, 0.1, 4.0));
    state_.show_plots = !o.no_plots;
    state_.show_joints = o.joints;
    command_ = script_.empty() ? 0.0 : script_.front().value;
    state_.command_target = static_cast<float>(command_);
    const Skeleton& s = characters_.front()->model().skeleton;
    for (int k = 0; k < kPlotChannels; ++k) view_.channel_names[static_cast<std::size_t>(k)] = kPlotNames[k];
    log_channels_ = {labelled_channel(s, "root.RY"), labelled_channel(s, "lfoot.RX"), labelled_channel(s, "rfoot.RX")};
    if (o.frames > 0) log_.reserve(static_cast<std::size_t>(o.frames));
    view_.step_rate = characters_.front()->model().step_rate();
    fit_recogniser();
    std::snprintf(state_.export_dir.data(), state_.export_dir.size(), "%s", o.export_dir.c_str());
    if (!o.train.empty()) {
        Variant v;
        if (!variant_parse(o.train, v)) {
            error = "--train: unknown variant '" + o.train + "' (original, r, s, rs)";
            return false;
        }
        state_.train_variant = static_cast<int>(v);
        state_.start_training = state_.show_training = true;
    }
    std::snprintf(state_.model_path.data(), state_.model_path.size(), "%s", "trained.tdbn");
    std::snprintf(state_.data_path.data(), state_.data_path.size(), "%s", default_data_dir(o).c_str());
    return true;
}

float ViewerApp::offset_of(std::size_t i) const {
    if (!state_.side_by_side) return 0.0f;
    return (static_cast<float>(i) - 0.5f * static_cast<float>(characters_.size() - 1)) * kSpacing;
}

void ViewerApp::add_character(GaitModel model, const std::string& label) {
    auto c = std::make_unique<Character>(std::move(model), label, kHistorySteps);
    // A new character catches up with the others' step count, so histories line up.
    const int target = characters_.empty() ? 0 : characters_.front()->step_count();
    while (c->step_count() < target) c->step(command_);
    meshes_.push_back(renderer_.upload(c->mesh()));
    joint_meshes_.push_back(renderer_.upload_joints(c->rest()));
    view_.variant_names.push_back(label);
    labels_.push_back(-1);
    std::array<int, kPlotChannels> channels{};
    for (int k = 0; k < kPlotChannels; ++k) channels[static_cast<std::size_t>(k)] = labelled_channel(c->model().skeleton, kPlotNames[k]);
    plot_channels_.push_back(channels);
    characters_.push_back(std::move(c));
}

std::string ViewerApp::default_data_dir(const ViewerOptions& o) {
    if (!o.data.empty()) return o.data;
    for (const std::string& d : {std::string("data/cmu/35"), o.assets + "/../data/cmu/35", o.assets + "/../../shared/data/cmu/35",
                                 std::string("../shared/data/cmu/35")})
        if (std::filesystem::exists(d + "/35.asf")) return std::filesystem::path(d).lexically_normal().string();
    return "data/cmu/35";
}

// Fitted on the training data when it is found, else on the first model's own steady walk and run.
void ViewerApp::fit_recogniser() {
    const GaitModel& m = characters_.front()->model();
    const double rate = m.step_rate();
    std::vector<Motion> walks, runs;
    GaitConfig config;
    const std::string dir = default_data_dir(options_);
    if (auto set = training_set_load(dir, config); set && set.value().skeleton.channel_count() == m.skeleton.channel_count()) {
        for (std::size_t i = 0; i < set.value().motions.size(); ++i)
            (set.value().labels[i] > 0.5f ? runs : walks).push_back(motion_resample(set.value().skeleton, set.value().motions[i], rate));
        view_.recogniser_source = "fitted on " + dir;
    } else {
        const auto steady = [&](double command) {
            const Motion all = generate_motion(m, std::vector<double>(400, command));
            Motion tail;
            tail.fps = all.fps;
            tail.values = all.values.rightCols(300);
            return tail;
        };
        walks.push_back(steady(0.0));
        runs.push_back(steady(1.0));
        view_.recogniser_source = "fitted on the model's own steady walk and run (no data found)";
    }
    if (auto r = gait_recogniser_fit(m.skeleton, walks, runs)) recogniser_ = std::move(r).value();
    else view_.recogniser_source = r.error().message;
}

void ViewerApp::step_all() {
    const int step = characters_.front()->step_count();
    if (!script_.empty()) {
        command_ = command_at(script_, step);
        state_.command_target = static_cast<float>(command_);
    } else {
        // Buttons and keys set a target; the command moves towards it smoothly.
        const double d = std::clamp(static_cast<double>(state_.command_target) - command_, -options_.blend_rate, options_.blend_rate);
        command_ += d;
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (auto& c : characters_) c->step(command_);
    step_seconds_total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps_timed_ += static_cast<long>(characters_.size());
    if (recogniser_) {
        for (std::size_t i = 0; i < characters_.size(); ++i) {
            const Character& c = *characters_[i];
            const int t = c.step_count() - 1;
            const auto value = [&c](int channel, int at) { return c.history(at, channel); };
            labels_[i] = t >= recogniser_->window ? gait_recognise_at(*recogniser_, value, t) : -1;
        }
    }
}

void ViewerApp::update(double dt, const InputState& in, bool ui_has_mouse) {
    const auto t0 = std::chrono::steady_clock::now();
    if (frame_ > 0) wall_seconds_ += dt;
    if (in.walk) state_.command_target = 0.0f;
    if (in.run) state_.command_target = 1.0f;
    if (in.pause) state_.paused = !state_.paused;
    if (in.step) state_.step_once = true;
    if (in.screenshot) state_.screenshot = true;
    if (in.reset_camera) state_.reset_camera = true;
    handle_requests();
    // Camera: left drag orbits, right drag pans, the wheel zooms.
    if (!ui_has_mouse && (in.left || in.right)) {
        if (dragging_) {
            const double dx = in.mouse_x - last_x_, dy = in.mouse_y - last_y_;
            if (in.left) {
                yaw_ -= dx * 0.008;
                pitch_ = std::clamp(pitch_ + dy * 0.006, -0.2, 1.45);
            } else {
                const glm::vec3 right(std::cos(yaw_), 0.0f, -std::sin(yaw_));
                pan_ += right * static_cast<float>(-dx * 0.004 * distance_ / 4) + glm::vec3(0, 1, 0) * static_cast<float>(dy * 0.004 * distance_ / 4);
            }
        }
        dragging_ = true;
    } else {
        dragging_ = false;
    }
    last_x_ = in.mouse_x;
    last_y_ = in.mouse_y;
    if (!ui_has_mouse && in.scroll != 0) distance_ = std::clamp(distance_ * std::pow(0.9, in.scroll), 1.0, 30.0);
    if (state_.reset_camera) {
        yaw_ = 0.6;
        pitch_ = 0.25;
        distance_ = state_.side_by_side ? 8.2 : 4.5;
        pan_ = glm::vec3(0.0f);
        state_.reset_camera = false;
    }
    // Simulation: fixed steps at the model's rate; a scripted run takes one step per frame.
    const double step_dt = 1.0 / characters_.front()->model().step_rate();
    if (options_.frames > 0) {
        step_all();
        accumulator_ = 0;
    } else if (!state_.paused && state_.scrub == 0) {
        accumulator_ += dt * state_.speed;
        int guard = 0;
        while (accumulator_ >= step_dt && guard++ < 8) {
            step_all();
            accumulator_ -= step_dt;
        }
        accumulator_ = std::min(accumulator_, step_dt);
    } else if (state_.step_once) {
        step_all();
    }
    state_.step_once = false;
    const double alpha = options_.frames > 0 || state_.paused ? 1.0 : accumulator_ / step_dt;
    for (auto& c : characters_) {
        if (state_.scrub > 0) c->pose_history(state_.scrub);
        else c->pose(alpha);
    }
    if (state_.follow_root) {
        // Side by side: the middle of the characters (models with root motion travel; the others
        // stay at their lane).
        Vec3 root = characters_[static_cast<std::size_t>(state_.variant)]->positions()[0];
        if (state_.side_by_side) {
            root.setZero();
            for (const auto& c : characters_) root += c->positions()[0] / static_cast<double>(characters_.size());
        }
        // With the plot panel open on the right, aim right of the characters so they sit in the
        // free part of the window.
        const float aside = state_.show_plots ? (state_.side_by_side ? 0.75f * kSpacing : 0.5f) : 0.0f;
        const float x = (state_.side_by_side ? 0.0f : static_cast<float>(root.x())) + aside;
        target_ = glm::vec3(x, static_cast<float>(root.y()) - 0.05f, static_cast<float>(root.z()));
    }
    if (options_.frames > 0) {
        const auto& f = characters_.front()->frame();
        log_.push_back({static_cast<double>(frame_), static_cast<double>(characters_.front()->step_count()), command_,
                        f[static_cast<std::size_t>(log_channels_[0])], f[static_cast<std::size_t>(log_channels_[1])],
                        f[static_cast<std::size_t>(log_channels_[2])]});
    }
    fill_view();
    ++frame_;
    frame_seconds_total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    view_.fps = dt > 0 ? 0.9 * view_.fps + 0.1 / dt : view_.fps;
    view_.frame_ms = 0.9 * view_.frame_ms + 0.1 * dt * 1000.0;
}

void ViewerApp::fill_view() {
    view_.command = command_;
    view_.step = characters_.front()->step_count();
    view_.step_us = steps_timed_ ? step_seconds_total_ / static_cast<double>(steps_timed_) * 1e6 : 0;
    view_.series = 0;
    for (std::size_t i = 0; i < characters_.size() && view_.series < kMaxSeries; ++i) {
        if (!state_.side_by_side && static_cast<int>(i) != state_.variant) continue;
        const Character& c = *characters_[i];
        const int s = view_.series++;
        if (view_.labels[static_cast<std::size_t>(s)] != c.label()) view_.labels[static_cast<std::size_t>(s)] = c.label();
        view_.colours[static_cast<std::size_t>(s)] = kColours[i % kColourCount];
        view_.recognised[static_cast<std::size_t>(s)] = labels_[i];
        view_.ground_speed[static_cast<std::size_t>(s)] = static_cast<float>(c.ground_speed(static_cast<int>(c.model().step_rate())));
        const int latest = c.step_count() - 1 - state_.scrub;
        view_.valid_steps = std::min(kPlotSteps, latest + 1);
        for (int k = 0; k < kPlotChannels; ++k) {
            const int ch = plot_channels_[i][static_cast<std::size_t>(k)];
            for (int j = 0; j < kPlotSteps; ++j) {
                const int step = latest - (kPlotSteps - 1 - j);
                view_.values[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] =
                    step >= 0 && ch >= 0 ? static_cast<float>(c.history(step, ch)) : 0.0f;
            }
        }
        if (s == 0) {
            view_.marker_count = 0;
            for (int j = 0; j < kPlotSteps; ++j) {
                const int step = latest - (kPlotSteps - 1 - j);
                view_.commands[static_cast<std::size_t>(j)] = step >= 0 ? static_cast<float>(c.command_history(step)) : 0.0f;
            }
            for (int j = 1; j < kPlotSteps && view_.marker_count < 16; ++j) {
                const int step = latest - (kPlotSteps - 1 - j);
                if (step >= 1 && std::abs(c.command_history(step) - c.command_history(step - 1)) > 0.25)
                    view_.markers[static_cast<std::size_t>(view_.marker_count++)] = j;
            }
        }
    }
}

glm::mat4 ViewerApp::camera(int w, int h, glm::vec3& eye) const {
    const glm::vec3 centre = target_ + pan_;
    eye = centre + static_cast<float>(distance_) * glm::vec3(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
    const glm::mat4 view = glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
    const glm::mat4 proj = glm::perspective(glm::radians(40.0f), static_cast<float>(w) / std::max(h, 1), 0.05f, 100.0f);
    return proj * view;
}

void ViewerApp::render(int w, int h) {
    glm::vec3 eye;
    const glm::mat4 vp = camera(w, h, eye);
    renderer_.begin(w, h, vp, eye);
    std::array<Shadow, 8> shadows{};
    int n_shadows = 0;
    for (std::size_t i = 0; i < characters_.size(); ++i) {
        if (!state_.side_by_side && static_cast<int>(i) != state_.variant) continue;
        const float off = offset_of(i);
        const Vec3& root = characters_[i]->positions()[0];
        shadows[static_cast<std::size_t>(n_shadows++)] = {static_cast<float>(root.x()) + off, static_cast<float>(root.z()), 0.45f};
    }
    shadow_scratch_.assign(shadows.begin(), shadows.begin() + n_shadows);
    for (std::size_t i = 0; i < characters_.size(); ++i) {
        if (!state_.side_by_side && static_cast<int>(i) != state_.variant) continue;
        CharacterDraw d;
        d.mesh = &meshes_[i];
        d.skin = characters_[i]->skin().data();
        d.joint_count = characters_[i]->model().skeleton.joint_count();
        const auto& c = kColours[i % kColourCount];
        d.colour = glm::vec3(c[0], c[1], c[2]);
        d.offset = glm::vec3(offset_of(i), 0.0f, 0.0f);
        renderer_.draw_character(d);
        renderer_.draw_joints(d, joint_meshes_[i], markers());
        // Label position: above the head, projected to pixels (top-left origin).
        const Vec3& head = characters_[i]->positions().back();
        glm::vec2 at;
        if (!to_pixels(vp, {static_cast<float>(head.x()) + d.offset.x, static_cast<float>(characters_[i]->positions()[0].y()) + 0.95f,
                            static_cast<float>(head.z())}, w, h, at))
            continue;
        for (int s = 0; s < view_.series; ++s)
            if (view_.labels[static_cast<std::size_t>(s)] == characters_[i]->label()) view_.label_at[static_cast<std::size_t>(s)] = {at.x, at.y};
    }
    // The ground last: the depth test then skips its fragments behind the bodies.
    renderer_.draw_ground(ground_, shadow_scratch_);
}

JointMarkers ViewerApp::markers() const {
    if (forced_markers_ != JointMarkers::kOff) return forced_markers_;
    return state_.show_joints ? JointMarkers::kDots : JointMarkers::kOff;
}

glm::mat4 ViewerApp::view_projection(int w, int h) const {
    glm::vec3 eye;
    return camera(w, h, eye);
}

void ViewerApp::render_tile(int i, int x, int y, int w, int h) {
    const Character& c = *characters_[static_cast<std::size_t>(i)];
    const Vec3& root = c.positions()[0];
    const glm::vec3 centre(static_cast<float>(root.x()), static_cast<float>(root.y()) - 0.1f, static_cast<float>(root.z()));
    const float yaw = 1.5708f, pitch = 0.12f, distance = 4.6f;
    const glm::vec3 eye = centre + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    const glm::mat4 vp = glm::perspective(glm::radians(30.0f), static_cast<float>(w) / std::max(h, 1), 0.05f, 100.0f) *
                         glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
    renderer_.begin_tile(x, y, w, h, vp, eye);
    CharacterDraw d;
    d.mesh = &meshes_[static_cast<std::size_t>(i)];
    d.skin = c.skin().data();
    d.joint_count = c.model().skeleton.joint_count();
    const auto& colour = kColours[i % kColourCount];
    d.colour = glm::vec3(colour[0], colour[1], colour[2]);
    renderer_.draw_character(d);
    renderer_.draw_joints(d, joint_meshes_[static_cast<std::size_t>(i)], markers());
    shadow_scratch_.assign(1, Shadow{static_cast<float>(root.x()), static_cast<float>(root.z()), 0.45f});
    renderer_.draw_ground(ground_, shadow_scratch_);
}

// The panels' buttons: open and save models, train, export, record. Errors go to the panel and
// to stderr; none stops the viewer.
void ViewerApp::report(const std::string& message, bool is_error) {
    view_.message = message;
    if (is_error) std::fprintf(stderr, "tdbn-viewer: error: %s\n", message.c_str());
}

void ViewerApp::handle_requests() {
    if (state_.open_model) {
        state_.open_model = false;
        const std::string path = state_.model_path.data();
        if (auto m = gait_model_load(path)) {
            add_character(std::move(m).value(), model_label(path));
            state_.variant = static_cast<int>(characters_.size()) - 1;
            report("opened " + path, false);
        } else {
            report(m.error().message, true);
        }
    }
    if (state_.save_model) {
        state_.save_model = false;
        const std::string path = state_.model_path.data();
        const Character& c = *characters_[static_cast<std::size_t>(state_.variant)];
        if (auto st = gait_model_save(path, c.model(), true)) report("saved " + c.label() + " as " + path, false);
        else report(st.error().message, true);
    }
    if (state_.start_training) {
        state_.start_training = false;
        TrainingRequest r;
        r.data = state_.data_path.data();
        r.variant = static_cast<Variant>(std::clamp(state_.train_variant, 0, 3));
        r.seed = static_cast<std::uint64_t>(std::max(state_.train_seed, 0));
        r.layer1_epochs = std::clamp(state_.train_layer1_epochs, 1, 5000);
        r.layer2_epochs = std::clamp(state_.train_layer2_epochs, 1, 5000);
        std::string error;
        if (!training_.start(r, error)) report(error, true);
        view_.training_running = true;
    }
    if (view_.training_running) {
        training_.snapshot(training_view_);
        view_.training_fraction = training_view_.fraction;
        view_.training_stage = training_view_.error.empty() ? training_view_.stage : training_view_.error;
        view_.curve_rbm_recon = training_view_.rbm_recon;
        view_.curve_rbm_free_energy = training_view_.rbm_free_energy;
        view_.curve_top_recon = training_view_.top_recon;
        if (training_view_.finished) {
            view_.training_running = false;
            if (!training_view_.error.empty()) report(training_view_.error, true);
            if (auto m = training_.take_model()) {
                add_character(std::move(*m), "trained " + std::string(variant_name(static_cast<Variant>(state_.train_variant))) + " s" +
                                                 std::to_string(state_.train_seed));
                state_.variant = static_cast<int>(characters_.size()) - 1;
                report("training done: now playing " + characters_.back()->label(), false);
            }
        }
    }
    if (state_.export_motion) {
        state_.export_motion = false;
        export_motion();
    }
    if (state_.record_frames != (recording_ != nullptr)) {
        if (recording_) {
            std::string error;
            const bool ok = recording_->close(error);
            report(ok ? std::to_string(recorded_frames_) + " frames written to " + std::string(state_.export_dir.data()) + "/frames" : error, !ok);
            recording_.reset();
        } else {
            recording_ = std::make_unique<PngSequence>();
            recorded_frames_ = 0;
            recording_width_ = recording_height_ = 0;
        }
    }
    view_.recorded_frames = recorded_frames_;
    view_.recorded_steps = std::min(characters_.front()->step_count(), kHistorySteps);
}

void ViewerApp::capture_frame(int w, int h) {
    if (!recording_) return;
    std::string error;
    if (recording_width_ == 0) {
        if (!recording_->open(std::string(state_.export_dir.data()) + "/frames", "frame", w, h, 1, error)) {
            report(error, true);
            recording_.reset();
            state_.record_frames = false;
            return;
        }
        recording_width_ = w;
        recording_height_ = h;
    }
    if (w != recording_width_ || h != recording_height_) {
        state_.record_frames = false;  // the next update closes the sequence
        report("recording stopped: the window changed size", false);
        return;
    }
    auto& rgb = recording_->acquire();
    renderer_.read_pixels(w, h, rgb);
    recording_->submit(recorded_frames_++);
}

// Every shown character's recorded steps as BVH, AMC and/or CSV in the export folder.
void ViewerApp::export_motion() {
    const std::string dir = state_.export_dir.data();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::string written;
    for (std::size_t i = 0; i < characters_.size(); ++i) {
        if (!state_.side_by_side && static_cast<int>(i) != state_.variant) continue;
        const Character& c = *characters_[i];
        std::vector<double> commands;
        const Motion motion = c.recorded(commands);
        std::string stem = c.label();
        for (char& ch : stem)
            if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
        const std::string base = dir + "/" + stem;
        Status st = Ok{};
        if (state_.export_bvh) {
            const BvhData bvh = bvh_from_acclaim(c.model().skeleton, motion, 0.01);
            st = bvh_write(base + ".bvh", bvh.skeleton, bvh.motion, true);
        }
        if (st && state_.export_amc) st = amc_write(base + ".amc", c.model().skeleton, motion, true);
        if (st && state_.export_csv) st = file_write_atomic(base + ".csv", motion_csv_format(c.model().skeleton, motion, commands), true);
        if (!st) {
            report(st.error().message, true);
            return;
        }
        written += (written.empty() ? "" : ", ") + stem;
    }
    report("exported " + std::to_string(view_.recorded_steps) + " steps of " + written + " to " + dir, false);
}

bool ViewerApp::finished() const { return options_.frames > 0 && frame_ >= options_.frames; }

bool ViewerApp::screenshot_requested() {
    const bool r = state_.screenshot;
    state_.screenshot = false;
    return r;
}

bool ViewerApp::save_screenshot(const std::string& path, int w, int h, std::string& error) {
    std::vector<unsigned char> rgb;
    renderer_.read_pixels(w, h, rgb);
    return png_write_rgb(path, w, h, rgb.data(), error);
}

bool ViewerApp::write_outputs(int w, int h, std::string& error) {
    if (!options_.screenshot.empty() && !save_screenshot(options_.screenshot, w, h, error)) return false;
    if (!options_.frame_log.empty()) {
        std::ofstream out(options_.frame_log);
        if (!out) {
            error = options_.frame_log + ": cannot write the frame log";
            return false;
        }
        out << "frame,step,command,root.RY,lfoot.RX,rfoot.RX\n";
        for (const auto& r : log_) out << r[0] << ',' << r[1] << ',' << r[2] << ',' << r[3] << ',' << r[4] << ',' << r[5] << '\n';
    }
    if (options_.benchmark) {
        std::printf("{\n  \"benchmark\": \"viewer\",\n  \"frames\": %d,\n  \"characters\": %d,\n  \"size\": \"%dx%d\",\n"
                    "  \"mean_update_ms\": %.3f,\n  \"mean_fps\": %.1f,\n  \"model_step_us\": %.2f\n}\n",
                    frame_, state_.side_by_side ? static_cast<int>(characters_.size()) : 1, w, h,
                    frame_ ? frame_seconds_total_ / frame_ * 1000.0 : 0.0, wall_seconds_ > 0 ? (frame_ - 1) / wall_seconds_ : 0.0,
                    view_.step_us);
    }
    return true;
}

void ViewerApp::shutdown() {
    if (recording_) {
        std::string error;
        recording_->close(error);
        recording_.reset();
    }
    for (auto& m : meshes_) renderer_.release(m);
    for (auto& m : joint_meshes_) renderer_.release(m);
    renderer_.shutdown();
}

}  // namespace tdbn::viewer

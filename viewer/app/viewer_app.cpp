#include "app/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "app/user_paths.h"
#include "models/sesm.h"
#include "synthesis/command_script.h"

// [SECTION] set-up and characters
// [SECTION] a frame: input, the camera's framing, the simulation, the panels' view, rendering
// [SECTION] the panels' requests (app/panel_requests.h)
// [SECTION] outputs at exit

namespace tdbn::viewer {
namespace {

constexpr std::array<float, 3> kColours[] = {
    {0.18f, 0.45f, 0.75f}, {0.80f, 0.22f, 0.20f}, {0.20f, 0.62f, 0.25f}, {0.55f, 0.38f, 0.72f},
    {0.90f, 0.55f, 0.10f}, {0.10f, 0.60f, 0.65f}, {0.45f, 0.45f, 0.45f}, {0.75f, 0.30f, 0.55f}};
constexpr int kColourCount = 8;

}  // namespace

// [SECTION] set-up and characters ------------------------------------------------------------

bool ViewerApp::init(const ViewerOptions& o, std::string& error) {
    options_ = o;
    if (o.benchmark) stages_.enable();
    if (!o.data.empty())
        if (const std::string problem = data_folder_problem(o.data); !problem.empty()) {
            error = "--data " + problem;
            return false;
        }
    if (!renderer_.init(o.shaders, error) || !load_characters(o, error) || !load_scripts(o, error))
        return false;
    set_up_panels(o);
    return start_panels(o, error);
}

bool ViewerApp::load_characters(const ViewerOptions& o, std::string& error) {
    std::vector<std::pair<std::string, std::string>> sources;  // path, label
    if (!o.models.empty()) {
        for (const auto& m : o.models) sources.push_back({m, model_label(m)});
    } else {
        for (Variant v : kAllVariants)
            sources.push_back(
                {o.assets + "/models/" + variant_name(v) + ".tdbn", variant_label(v)});
    }
    for (const auto& [path, label] : sources) {
        if (const std::string problem = model_file_problem(path); !problem.empty()) {
            error = problem;
            return false;
        }
        auto m = gait_model_load(path);
        if (!m) {
            error = m.error().message;
            return false;
        }
        add_character(std::move(m).value(), label);
        if (!simulation_.character(simulation_.count() - 1).finite()) {
            error = path +
                    ": the model generates values that are not finite (its parameters are out of "
                    "range)";
            return false;
        }
    }
    return true;
}

bool ViewerApp::load_scripts(const ViewerOptions& o, std::string& error) {
    if (!o.commands.empty()) {
        auto script = command_script_parse(o.commands, simulation_.gaits(), simulation_.styles());
        if (!script) {
            error = "--commands: " + script.error().message;
            return false;
        }
        simulation_.set_script(script.value());
    }
    if (!o.headings.empty()) {
        auto script = heading_script_parse(o.headings);
        if (!script) {
            error = "--heading: " + script.error().message;
            return false;
        }
        simulation_.set_heading_script(script.value());
    }
    simulation_.set_blend_rate(o.blend_rate);
    return true;
}

void ViewerApp::set_up_panels(const ViewerOptions& o) {
    state_.command_target = simulation_.target();
    ground_ = static_cast<float>(simulation_.character(0).ground_height());
    if (o.models.empty())
        for (int i = 0; i < static_cast<int>(kAllVariants.size()); ++i)
            if (o.variant == variant_name(kAllVariants[i])) state_.variant = i;
    state_.side_by_side = o.side_by_side && simulation_.count() > 1;
    camera_.set_floor(ground_);
    state_.speed = static_cast<float>(std::clamp(o.speed, 0.1, 4.0));
    state_.show_plots = !o.no_plots;
    state_.show_joints = o.joints;
    view_.gaits = simulation_.gaits().names;
    view_.styles = simulation_.styles().names;
    const Skeleton& s = simulation_.character(0).model().skeleton;
    for (int k = 0; k < kPlotChannels; ++k)
        view_.channel_names[static_cast<std::size_t>(k)] = plot_channel_name(s, k);
    frame_log_.start(s, o.frames);
    view_.step_rate = simulation_.character(0).model().step_rate();
    std::snprintf(state_.export_dir.data(), state_.export_dir.size(), "%s", o.export_dir.c_str());
    const std::string data_dir = o.data.empty() ? default_data_dir(o.assets) : o.data;
    std::snprintf(state_.model_path.data(), state_.model_path.size(), "%s", "trained.tdbn");
    std::snprintf(state_.data_path.data(), state_.data_path.size(), "%s", data_dir.c_str());
}

bool ViewerApp::start_panels(const ViewerOptions& o, std::string& error) {
    if (!o.train.empty()) {
        Variant v;
        if (!variant_parse(o.train, v)) {
            error = "--train: unknown variant '" + o.train + "' (original, r, s, rs)";
            return false;
        }
        state_.train_variant = static_cast<int>(v);
        state_.start_training = state_.show_training = true;
    }
    std::snprintf(state_.clip.clip_path.data(), state_.clip.clip_path.size(), "%s", o.clip.c_str());
    std::snprintf(state_.clip.asf_path.data(), state_.clip.asf_path.size(), "%s",
                  o.clip_asf.c_str());
    if (o.clip.empty()) return true;
    const Character& c = simulation_.character(state_.variant);
    if (!clip_player_.open(o.clip, o.clip_asf, c.model(), c.label(), renderer_, error)) {
        error = "--clip: " + error;
        return false;
    }
    report(view_, kClipPanel, "playing " + o.clip + ", analysed by " + c.label(), false);
    return true;
}

glm::vec3 ViewerApp::offset_of(int i) const { return lanes_.offset(i, state_.side_by_side); }

glm::vec3 ViewerApp::drawn_root(int i) const {
    return to_glm(simulation_.character(i).root_position()) + offset_of(i);
}

void ViewerApp::add_character(GaitModel model, const std::string& label) {
    simulation_.add(std::move(model), label);
    const Character& c = simulation_.character(simulation_.count() - 1);
    slots_.emplace_back(c, kColours[(simulation_.count() - 1) % kColourCount], renderer_);
    view_.variant_names.push_back(label);
    view_.variant_colours.push_back(slots_.back().colour());
}

// [SECTION] a frame ----------------------------------------------------------------------------

// Keys set the command target and the clock; the mouse moves the camera (left drag orbits,
// right drag pans, the wheel zooms) unless the panels have it.
void ViewerApp::apply_input(const InputState& in, bool ui_has_mouse) {
    const GaitVocabulary& gaits = simulation_.gaits();
    // A gait key changes the gait and keeps the style; a style key (Shift + digit) the reverse.
    const auto choose = [&](int g) {
        if (g >= 0 && g < gaits.count())
            state_.command_target.weight = GaitCommand::single(g).weight;
    };
    if (in.gait_key == 'w') choose(gaits.find("walk") >= 0 ? gaits.find("walk") : 0);
    if (in.gait_key == 'r') choose(gaits.find("run") >= 0 ? gaits.find("run") : 1);
    if (in.gait_key >= '1' && in.gait_key <= '9') choose(in.gait_key - '1');
    if (const int k = in.style_key - '1'; in.style_key && k < simulation_.styles().count())
        state_.command_target.style = GaitCommand::single(0, k).style;
    if (in.pause % 2) state_.paused = !state_.paused;
    if (in.step) state_.step_once = true;
    if (in.screenshot) state_.screenshot = true;
    if (in.reset_camera) state_.reset_camera = true;
    if (in.reset_layout) state_.reset_layout = true;
    // A left click on the floor: the shown characters walk there.
    if (const auto p = camera_.apply_mouse(in, ui_has_mouse)) steering_.set_goal(*p);
    if (state_.reset_camera) {
        camera_.reset();
        state_.reset_camera = false;
    }
}

Bounds ViewerApp::shown_bounds() const {
    if (clip_player_.loaded()) return clip_player_.bounds(ground_);
    Bounds b{glm::vec3(1e9f), glm::vec3(-1e9f)};
    for (int i = 0; i < simulation_.count(); ++i) {
        if (!shown(i)) continue;
        const Character& c = simulation_.character(i);
        bounds_add_body(b, c.model().skeleton, c.positions(), offset_of(i));
    }
    b.lo.y = std::min(b.lo.y, ground_);
    return b;
}

// The camera frames the shown characters into the free region again whenever the set shown,
// the region or the image changes (or on a reset), and otherwise follows them (models with
// root motion travel; the others stay in their lane).
void ViewerApp::frame_characters(double dt, int w, int h) {
    const Bounds box = shown_bounds();
    const Rect& r = state_.view_region;
    Framing now;
    now.side_by_side = state_.side_by_side;
    now.variant = state_.side_by_side ? -1 : state_.variant;
    now.count = simulation_.count();
    now.width = w;
    now.height = h;
    now.region = {r.x0, r.y0, r.x1, r.y1};
    camera_.frame(box, now, state_.follow_root, dt);
    view_.content_aspect = camera_.camera().apparent_aspect(box);
}

void ViewerApp::update(double dt, const InputState& in, bool ui_has_mouse, int width, int height) {
    const auto t0 = std::chrono::steady_clock::now();
    frame_log_.begin_frame(dt);
    state_.variant = std::clamp(state_.variant, 0, simulation_.count() - 1);
    apply_input(in, ui_has_mouse);
    steer(in, dt);
    handle_requests();
    settle_timeline();
    advance(dt);
    if (const std::string notice = simulation_.non_finite_notice(); !notice.empty())
        report(view_, kStatsPanel, notice, true);
    lanes_.place(simulation_, state_.side_by_side, dt);
    state_.step_once = false;
    state_.command_target = simulation_.target();
    update_clip(dt, options_.frames > 0);
    state_.highlight =
        state_.side_by_side ? std::clamp(state_.highlight, -1, simulation_.count() - 1) : -1;
    frame_characters(dt, width, height);
    if (options_.frames > 0)
        frame_log_.record(simulation_.steps(), simulation_.command().weight[1],
                          simulation_.character(0).frame());
    fill_view();
    stages_.lap(FrameStage::kUpdate);
    frame_log_.end_frame(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    view_.fps = dt > 0 ? 0.9 * view_.fps + 0.1 / dt : view_.fps;
    view_.frame_ms = 0.9 * view_.frame_ms + 0.1 * dt * 1000.0;
}

void ViewerApp::advance(double dt) {
    simulation_.set_target(state_.command_target);
    simulation_.set_target_heading(state_.heading);
    Playback p;
    p.speed = state_.speed;
    p.paused = state_.paused;
    p.step_once = state_.step_once;
    p.scrub = state_.scrub;
    p.per_frame = options_.frames > 0;
    stages_.lap(FrameStage::kUpdate);
    const double stepping_before = simulation_.step_seconds();
    simulation_.advance(dt, p);
    stages_.lap(FrameStage::kPosing);
    stages_.move(FrameStage::kPosing, FrameStage::kModelSteps,
                 simulation_.step_seconds() - stepping_before);
    state_.heading = static_cast<float>(simulation_.target_heading());
}

// The timeline spans the recorded steps: scrubbed back, the clock stops (the view shows a
// recorded step); play (space, or unticking pause) jumps back to live, where stepping goes on.
void ViewerApp::settle_timeline() {
    const int recorded = std::min(simulation_.steps(), kHistorySteps);
    state_.scrub = std::clamp(state_.scrub, 0, std::max(recorded - 1, 0));
    if (state_.scrub > 0 && !state_.paused) {
        if (was_paused_)
            state_.scrub = 0;  // play pressed while scrubbed back
        else
            state_.paused = true;  // scrubbing back stops the clock
    }
    was_paused_ = state_.paused;
    view_.recorded_steps = recorded;
}

void ViewerApp::update_clip(double dt, bool per_frame) {
    const Character& c = simulation_.character(state_.variant);
    const auto notice = clip_player_.handle(state_.clip, c.model(), c.label(), renderer_);
    if (!notice.message.empty()) {
        report(view_, kClipPanel, notice.message, notice.error);
        if (!notice.error) camera_.reframe();
    }
    clip_player_.update(dt, state_.speed, state_.paused, per_frame, state_.clip, view_.clip);
}

// The keys and a clicked goal steer the shown characters (the group side by side, led by the
// first).
void ViewerApp::steer(const InputState& in, double dt) {
    const int shown_index = state_.side_by_side ? 0 : state_.variant;
    const Character& c = simulation_.character(shown_index);
    Walker w{glm::vec3(0.0f), c.start_facing(), c.heading()};
    if (steering_.goal()) {
        for (int i = 0; i < simulation_.count(); ++i)
            if (shown(i) && (state_.side_by_side || i == shown_index)) w.centre += drawn_root(i);
        w.centre /= state_.side_by_side ? static_cast<float>(simulation_.count()) : 1.0f;
    }
    state_.heading = steering_.steer(in, dt, state_.heading, w);
}

void ViewerApp::fill_view() {
    view_.command = simulation_.command();
    view_.step = simulation_.steps();
    view_.step_us = simulation_.step_microseconds();
    view_.series = 0;
    for (int i = 0; i < simulation_.count() && view_.series < kMaxSeries; ++i)
        if (shown(i))
            slots_[static_cast<std::size_t>(i)].fill_series(
                view_, view_.series++, state_.highlight >= 0 && state_.highlight != i, state_.scrub,
                simulation_.gaits());
    clip_player_.fill_plots(
        view_);  // with a clip open, the plots show it and the model's prediction
}

void ViewerApp::render(int w, int h) {
    glm::vec3 eye;
    const glm::mat4 vp = camera_.camera().view_projection(w, h, eye);
    renderer_.begin(w, h, vp, eye);
    if (clip_player_.loaded()) {
        clip_player_.render(renderer_, vp, w, h, ground_, state_.clip.show_ghost, view_);
        scene_.fill_panels(renderer_, state_, w, h);
        return;
    }
    gather_shadows();
    project_goal(vp, w, h);
    draw_characters(vp, w, h);
    scene_.draw_ground(renderer_, state_, ground_, w, h);
    scene_.fill_panels(renderer_, state_, w, h);
    renderer_.flush();
}

void ViewerApp::gather_shadows() {
    std::vector<Shadow>& shadows = scene_.shadows();
    shadows.clear();
    for (int i = 0; i < simulation_.count(); ++i)
        if (shown(i) && static_cast<int>(shadows.size()) < kMaxSeries) {
            const glm::vec3 root = drawn_root(i);
            shadows.push_back({root.x, root.z, 0.45f});
        }
    if (const auto& goal = steering_.goal())
        shadows.push_back({goal->x, goal->y, 0.15f});  // the clicked goal: a small dark spot
}

void ViewerApp::draw_characters(const glm::mat4& vp, int w, int h) {
    int s = 0;
    for (int i = 0; i < simulation_.count(); ++i) {
        if (!shown(i)) continue;
        const Character& c = simulation_.character(i);
        const CharacterSlot& slot = slots_[static_cast<std::size_t>(i)];
        CharacterDraw d = slot.draw(body_detail(i, vp, w, h), offset_of(i));
        // Side by side, a highlighted character keeps its colour and the others fade to grey.
        if (state_.highlight >= 0 && state_.highlight != i)
            d.colour = glm::mix(d.colour, glm::vec3(0.78f, 0.79f, 0.81f), 0.7f);
        renderer_.draw_character(d);
        renderer_.draw_joints(d, slot.joint_markers(), scene_.joint_markers(state_));
        // Label position: above the head, projected to pixels (top-left origin).
        const Vec3& head = c.positions().back();
        glm::vec2 at;
        const glm::vec3 above(static_cast<float>(head.x()) + d.offset.x,
                              static_cast<float>(c.root_position().y()) + 0.95f,
                              static_cast<float>(head.z()) + d.offset.z);
        if (s < kMaxSeries && project_to_pixels(vp, above, w, h, at))
            view_.label_at[static_cast<std::size_t>(s)] = {at.x, at.y};
        ++s;
    }
}

// The clicked goal's ring on the floor, in pixels, for the panels to draw over the scene.
void ViewerApp::project_goal(const glm::mat4& vp, int w, int h) {
    constexpr float kRadius = 0.3f;  // metres
    view_.goal_points = 0;
    const auto& goal = steering_.goal();
    if (!goal) return;
    const int n = static_cast<int>(view_.goal_ring.size());
    for (int k = 0; k < n; ++k) {
        const float a =
            2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(n);
        const glm::vec3 p(goal->x + kRadius * std::cos(a), ground_,
                          goal->y + kRadius * std::sin(a));
        glm::vec2 at;
        if (!project_to_pixels(vp, p, w, h, at)) {
            view_.goal_points = 0;
            return;
        }
        view_.goal_ring[static_cast<std::size_t>(view_.goal_points++)] = {at.x, at.y};
    }
}

BodyDetail ViewerApp::body_detail(int i, const glm::mat4& vp, int w, int h) const {
    // The pelvis and a point 0.95 m above it: about half the body's height on the screen.
    const glm::vec3 pelvis = drawn_root(i);
    glm::vec2 low, high;
    const bool small = project_to_pixels(vp, pelvis, w, h, low) &&
                       project_to_pixels(vp, pelvis + glm::vec3(0.0f, 0.95f, 0.0f), w, h, high) &&
                       glm::distance(low, high) < kCoarseBelowPixels / 2;
    return small ? BodyDetail::kCoarse : BodyDetail::kFull;
}

void ViewerApp::joint_pixels(int w, int h, std::vector<glm::vec2>& out) const {
    joint_pixels(state_.side_by_side ? 0 : state_.variant, w, h, out);
}

void ViewerApp::joint_pixels(int i, int w, int h, std::vector<glm::vec2>& out) const {
    glm::vec3 eye;
    const glm::mat4 vp = camera_.camera().view_projection(w, h, eye);
    out.clear();
    for (const Vec3& p : simulation_.character(i).positions()) {
        glm::vec2 at;
        project_to_pixels(vp, to_glm(p) + offset_of(i), w, h, at);
        out.push_back(at);
    }
}

glm::mat4 ViewerApp::view_projection(int w, int h) const { return camera_.view_projection(w, h); }

void ViewerApp::render_tile(int i, int x, int y, int w, int h) {
    const Character& c = simulation_.character(i);
    const Vec3& root = c.root_position();
    const glm::vec3 centre(static_cast<float>(root.x()), static_cast<float>(root.y()) - 0.1f,
                           static_cast<float>(root.z()));
    const float yaw = 1.5708f, pitch = 0.12f, distance = 4.6f;
    const glm::vec3 eye =
        centre + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                      std::cos(pitch) * std::cos(yaw));
    const glm::mat4 vp =
        glm::perspective(glm::radians(30.0f),
                         static_cast<float>(w) / static_cast<float>(std::max(h, 1)), 0.05f,
                         100.0f) *
        glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
    renderer_.begin_tile(x, y, w, h, vp, eye);
    const CharacterSlot& slot = slots_[static_cast<std::size_t>(i)];
    const CharacterDraw d = slot.draw(BodyDetail::kFull, glm::vec3(0.0f));
    renderer_.draw_character(d);
    renderer_.draw_joints(d, slot.joint_markers(), scene_.joint_markers(state_));
    scene_.shadows().assign(
        1, Shadow{static_cast<float>(root.x()), static_cast<float>(root.z()), 0.45f});
    renderer_.draw_ground(ground_, scene_.shadows());
}

// [SECTION] the panels' requests ---------------------------------------------------------------

void ViewerApp::handle_requests() {
    const std::function<void(GaitModel, const std::string&)> add =
        [this](GaitModel m, const std::string& label) { add_character(std::move(m), label); };
    requests_.handle({state_, view_, simulation_, add, clip_player_.loaded()});
}

void ViewerApp::after_frame(int w, int h) { requests_.after_frame(state_, view_, renderer_, w, h); }

// [SECTION] outputs at exit --------------------------------------------------------------------

bool ViewerApp::finished() const {
    return options_.frames > 0 && frame_log_.frames() >= options_.frames;
}

bool ViewerApp::save_screenshot(const std::string& path, int w, int h, std::string& error) {
    return viewer::save_screenshot(renderer_, path, w, h, error);
}

bool ViewerApp::write_outputs(int w, int h, std::string& error) {
    if (!options_.screenshot.empty() && !save_screenshot(options_.screenshot, w, h, error))
        return false;
    if (!options_.frame_log.empty() && !frame_log_.write_csv(options_.frame_log, error))
        return false;
    if (options_.benchmark)
        frame_log_.print_benchmark(state_.side_by_side ? simulation_.count() : 1, w, h,
                                   view_.step_us, stages_);
    return true;
}

void ViewerApp::shutdown() {
    requests_.shutdown();
    clip_player_.close(renderer_);
    for (CharacterSlot& slot : slots_) slot.release(renderer_);
    renderer_.shutdown();
}

}  // namespace tdbn::viewer

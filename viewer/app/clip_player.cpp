#include "app/clip_player.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/gait_prediction.h"
#include "app/camera.h"
#include "mocap/asf_reader.h"
#include "mocap/clip_file.h"
#include "mocap/forward_kinematics.h"

namespace tdbn::viewer {
namespace {

constexpr float kAside = 0.9f;  // metres between the capture and the ghost
constexpr float kGhostAlpha = 0.45f;
constexpr std::array<float, 3> kCaptureColour = {0.55f, 0.57f, 0.60f};
// The ghost's colour by the recognised gait (then the Gait panel's palette order).
constexpr std::array<float, 3> kGaitColours[] = {
    {0.18f, 0.45f, 0.75f}, {0.90f, 0.55f, 0.10f}, {0.20f, 0.62f, 0.25f}, {0.55f, 0.38f, 0.72f}};

// Why `path` cannot be read as a clip (or, with `what` "skeleton", as its ASF), or "" when it can
// be tried.
std::string file_problem(const std::string& path, const char* what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty()) return std::string("no ") + what + " file given";
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return path + ": no such file";
    if (fs::is_directory(status)) return path + " is a folder, not a " + what + " file";
    return "";
}

}  // namespace

void ClipPlayer::Body::build(const Skeleton& s, Renderer& renderer) {
    const int nj = s.joint_count();
    rest.resize(static_cast<std::size_t>(nj));
    positions.resize(static_cast<std::size_t>(nj));
    rotations.resize(static_cast<std::size_t>(nj));
    skin.assign(static_cast<std::size_t>(16 * nj), 0.0f);
    fk_pose(s, rest_frame(s), rest, rotations);
    std::vector<Vec3> ends(static_cast<std::size_t>(end_site_count(s)));
    fk_end_sites(s, rest, rotations, ends);
    mesh = renderer.upload(body_mesh_build(s, rest, ends));
}

void ClipPlayer::Body::pose(const Skeleton& s, std::span<const double> frame) {
    fk_pose(s, frame, positions, rotations);
    skin_matrices(positions, rotations, rest, skin.data());
}

bool ClipPlayer::open(const std::string& clip, const std::string& asf, const GaitModel& model,
                      const std::string& model_label, Renderer& renderer, std::string& error) {
    if (const std::string problem = file_problem(clip, "clip"); !problem.empty())
        return error = problem, false;
    if (const std::string problem = asf.empty() ? "" : file_problem(asf, "skeleton");
        !problem.empty())
        return error = problem, false;
    Skeleton skeleton = model.skeleton;
    if (!asf.empty()) {
        auto s = asf_read(asf);
        if (!s) return error = s.error().message, false;
        skeleton = std::move(s).value();
    }
    auto motion = clip_read(clip, skeleton);
    if (!motion) return error = motion.error().message, false;
    auto observed = clip_observe(model, skeleton, motion.value(), clip);
    if (!observed) return error = observed.error().message, false;
    close(renderer);
    file_ = clip;
    asf_ = asf;
    skeleton_ = std::move(skeleton);
    motion_ = std::move(motion).value();
    capture_.build(skeleton_, renderer);
    // The ghost walks beside the capture, across its path (or along x when it stays in place).
    const std::size_t root = static_cast<std::size_t>(rig_root_joint(skeleton_));
    fk_pose(skeleton_, motion_.frame(0), capture_.positions, capture_.rotations);
    const Vec3 start = capture_.positions[root];
    fk_pose(skeleton_, motion_.frame(motion_.frame_count() - 1), capture_.positions,
            capture_.rotations);
    const Vec3 path = capture_.positions[root] - start;
    const double travel = std::hypot(path.x(), path.z());
    aside_ = travel > 0.3 ? kAside * glm::vec3(static_cast<float>(-path.z() / travel), 0.0f,
                                               static_cast<float>(path.x() / travel))
                          : glm::vec3(kAside, 0.0f, 0.0f);
    loaded_ = true;
    time_ = 0;
    frame_ = step_ = 0;
    adopt(model, std::move(observed).value(), model_label, renderer);
    return true;
}

bool ClipPlayer::analyse(const GaitModel& model, const std::string& model_label,
                         Renderer& renderer) {
    if (!loaded_) return false;
    auto observed = clip_observe(model, skeleton_, motion_, file_);
    if (!observed) return false;
    adopt(model, std::move(observed).value(), model_label, renderer);
    return true;
}

void ClipPlayer::adopt(const GaitModel& model, ObservedClip observed,
                       const std::string& model_label, Renderer& renderer) {
    model_ = &model;
    refused_ = nullptr;
    observed_ = std::move(observed);
    analysis_ = gait_analyse(model, observed_, GaitAnalysisOptions{});
    predicted_ = predicted_frames(model, observed_, analysis_.gait);
    renderer.release(ghost_.mesh);
    ghost_.build(model.skeleton, renderer);
    view_label_ = model_label;
    view_stale_ = true;
    step_ = std::min(step_, analysis_.steps() - 1);
    frame_ = std::min(frame_, motion_.frame_count() - 1);
    pose();
}

ClipPlayer::Notice ClipPlayer::handle(ClipControls& c, const GaitModel& model,
                                      const std::string& model_label, Renderer& renderer) {
    if (c.close) {
        c.close = false;
        close(renderer);
        return {"clip closed", false};
    }
    if (c.open) {
        c.open = false;
        std::string error;
        if (!open(c.clip_path.data(), c.asf_path.data(), model, model_label, renderer, error))
            return {error, true};
        return {"playing " + file_ + ", analysed by " + model_label, false};
    }
    if (!loaded_ || model_ == &model || refused_ == &model) return {};
    if (!analyse(model, model_label, renderer)) {
        refused_ = &model;  // said once
        return {file_ + ": cannot be analysed by " + model_label +
                    " (it lacks a channel that model needs); still shown with the previous model",
                true};
    }
    return {file_ + " analysed by " + model_label, false};
}

void ClipPlayer::close(Renderer& renderer) {
    renderer.release(capture_.mesh);
    renderer.release(ghost_.mesh);
    loaded_ = false;
    model_ = nullptr;
    view_stale_ = true;
}

void ClipPlayer::pose() {
    capture_.pose(skeleton_, motion_.frame(frame_));
    ghost_.pose(model_->skeleton, predicted_.frame(step_));
}

void ClipPlayer::update(double dt, double speed, bool paused, bool per_step, ClipControls& controls,
                        ClipView& view) {
    if (view_stale_) fill_static(view);
    if (!loaded_) return;
    const double duration = motion_.duration_seconds(), rate = analysis_.step_rate;
    if (controls.seek_step >= 0) {
        time_ = std::clamp(controls.seek_step, 0, analysis_.steps() - 1) / rate;
        controls.seek_step = -1;
    } else if (!paused && controls.playing) {
        time_ += per_step ? 1.0 / rate : dt * speed;
        if (time_ >= duration) time_ = 0;  // play it again
    }
    frame_ = std::clamp(static_cast<int>(std::floor(time_ * motion_.fps + 1e-9)), 0,
                        motion_.frame_count() - 1);
    step_ = std::clamp(static_cast<int>(std::floor(time_ * rate + 1e-9)), 0, analysis_.steps() - 1);
    pose();
    view.time = time_;
    view.frame = frame_;
    view.step = step_;
    view.gait = analysis_.gait[static_cast<std::size_t>(step_)];
    for (int g = 0; g < static_cast<int>(analysis_.posterior.rows()) && g < kMaxGaits; ++g)
        view.posterior[static_cast<std::size_t>(g)] =
            static_cast<float>(analysis_.posterior(g, step_));
    const double error = analysis_.prediction_error[static_cast<std::size_t>(step_)];
    view.error = std::isfinite(error) ? static_cast<float>(error) : 0.0f;
}

// The fields that change only when a clip is opened or analysed again.
void ClipPlayer::fill_static(ClipView& view) {
    view_stale_ = false;
    view.loaded = loaded_;
    if (!loaded_) return;
    const GaitModel& m = *model_;
    view.name = file_.substr(file_.find_last_of('/') + 1);
    view.model_label = view_label_;
    view.gaits = m.gaits.names;
    view.warnings = observed_.warnings;
    view.frames = motion_.frame_count();
    view.fps = motion_.fps;
    view.duration = motion_.duration_seconds();
    view.steps = analysis_.steps();
    view.step_rate = analysis_.step_rate;
    view.first_step = analysis_.first_step;
    view.latency_steps = analysis_.latency_steps;
    view.mean_error = static_cast<float>(analysis_.mean_prediction_error());
    const int gaits = std::min(static_cast<int>(analysis_.posterior.rows()), kMaxGaits);
    for (int g = 0; g < kMaxGaits; ++g)
        view.gait_colours[static_cast<std::size_t>(g)] = kGaitColours[g % 4];
    const auto steps = static_cast<std::size_t>(analysis_.steps());
    view.timeline.assign(steps, {});
    view.recognised.assign(analysis_.gait.begin(), analysis_.gait.end());
    view.novelty.assign(steps, 0.0f);
    view.max_error = 0;
    for (std::size_t s = 0; s < steps; ++s) {
        if (analysis_.gait[s] < 0) continue;
        for (int g = 0; g < gaits; ++g)
            view.timeline[s][static_cast<std::size_t>(g)] =
                static_cast<float>(analysis_.posterior(g, static_cast<Eigen::Index>(s)));
        const double e = analysis_.prediction_error[s];
        view.novelty[s] = std::isfinite(e) ? static_cast<float>(e) : 0.0f;
        view.max_error = std::max(view.max_error, view.novelty[s]);
    }
    view.switches.clear();
    for (const GaitSwitch& w : analysis_.switches) view.switches.push_back(w.step);
}

void ClipPlayer::render(Renderer& renderer, const glm::mat4& vp, int width, int height,
                        float ground, bool ghost, UiView& view) {
    if (!loaded_) return;
    const std::size_t root = static_cast<std::size_t>(rig_root_joint(skeleton_)),
                      ghost_joint = static_cast<std::size_t>(rig_root_joint(model_->skeleton));
    const glm::vec3 ghost_root = to_glm(ghost_.positions[ghost_joint]) + aside_;
    const std::array<Shadow, 2> shadows = {
        Shadow{static_cast<float>(capture_.positions[root].x()),
               static_cast<float>(capture_.positions[root].z()), 0.45f},
        Shadow{ghost_root.x, ghost_root.z, 0.45f}};
    renderer.draw_character(body_draw(capture_.mesh, capture_.skin, kCaptureColour));
    shadow_scratch_.assign(shadows.begin(), shadows.begin() + (ghost ? 2 : 1));
    renderer.draw_ground(ground, shadow_scratch_);
    const int gait = std::max(analysis_.gait[static_cast<std::size_t>(step_)], 0) % 4;
    if (ghost) {
        CharacterDraw d = body_draw(ghost_.mesh, ghost_.skin, kGaitColours[gait]);
        d.offset = aside_;
        d.alpha = kGhostAlpha;
        renderer.draw_character(d);
    }
    // Labels above the heads (series 0 the capture, 1 the ghost).
    const auto label_at = [&](const std::vector<Vec3>& p, std::size_t at_root,
                              const glm::vec3& offset, int series) {
        glm::vec2 at;
        const glm::vec3 above(static_cast<float>(p.back().x()) + offset.x,
                              static_cast<float>(p[at_root].y()) + 0.95f,
                              static_cast<float>(p.back().z()) + offset.z);
        if (project_to_pixels(vp, above, width, height, at))
            view.label_at[static_cast<std::size_t>(series)] = {at.x, at.y};
    };
    label_at(capture_.positions, root, glm::vec3(0.0f), 0);
    label_at(ghost_.positions, ghost_joint, aside_, 1);
}

Bounds ClipPlayer::bounds(float ground) const {
    Bounds b{glm::vec3(1e9f), glm::vec3(-1e9f)};
    if (!loaded_)
        return Bounds{glm::vec3(-0.5f, ground, -0.5f), glm::vec3(0.5f, ground + 1.8f, 0.5f)};
    bounds_add_body(b, skeleton_, capture_.positions, glm::vec3(0.0f));
    bounds_add_body(b, model_->skeleton, ghost_.positions, aside_);
    b.lo.y = std::min(b.lo.y, ground);
    return b;
}

void ClipPlayer::fill_plots(UiView& view) const {
    if (!loaded_) return;
    view.series = 2;
    const char* labels[2] = {"capture", "model's prediction"};
    for (std::size_t s = 0; s < 2; ++s)
        if (view.labels[s] != labels[s]) view.labels[s] = labels[s];
    view.colours[0] = kCaptureColour;
    const int gait = std::max(analysis_.gait[static_cast<std::size_t>(step_)], 0);
    view.colours[1] = kGaitColours[gait % 4];
    view.recognised[0] = analysis_.gait[static_cast<std::size_t>(step_)] >= 0
                             ? model_->gaits.names[static_cast<std::size_t>(gait)].c_str()
                             : nullptr;
    view.recognised[1] =
        view.recognised[0];  // the prediction is made under the recognised gait's command
    view.recogniser_source[0] = "the model's own analysis of the clip";
    view.recogniser_source[1] = "the command of the model's prediction: the recognised gait";
    view.ground_speed[0] = view.ground_speed[1] = -1.0f;
    view.valid_steps = std::min(kPlotSteps, step_ + 1);
    const Skeleton& s = model_->skeleton;
    for (int p = 0; p < kPlotChannels; ++p) {
        const int ch = view.channel_names[static_cast<std::size_t>(p)]
                           ? s.find_channel(view.channel_names[static_cast<std::size_t>(p)])
                           : -1;
        for (int j = 0; j < kPlotSteps; ++j) {
            const int step = step_ - (kPlotSteps - 1 - j);
            const bool ok = step >= 0 && ch >= 0;
            view.values[0][static_cast<std::size_t>(p)][static_cast<std::size_t>(j)] =
                ok ? static_cast<float>(observed_.frames.values(ch, step)) : 0.0f;
            view.values[1][static_cast<std::size_t>(p)][static_cast<std::size_t>(j)] =
                ok ? static_cast<float>(predicted_.values(ch, step)) : 0.0f;
        }
    }
    view.marker_count = 0;
    for (const GaitSwitch& w : analysis_.switches) {
        const int j = w.step - (step_ - (kPlotSteps - 1));
        if (j >= 0 && j < kPlotSteps && view.marker_count < static_cast<int>(view.markers.size()))
            view.markers[static_cast<std::size_t>(view.marker_count++)] = j;
    }
}

}  // namespace tdbn::viewer

#include "app/clip_player.h"

#include <algorithm>
#include <cmath>

#include "app/camera.h"
#include "mocap/forward_kinematics.h"

namespace tdbn::viewer {
namespace {

constexpr float kAside = 0.9f;  // metres between the capture and the ghost
constexpr float kGhostAlpha = 0.45f;
constexpr std::array<float, 3> kCaptureColour = {0.55f, 0.57f, 0.60f};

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
    auto opened = analysed_clip_open(clip, asf, model);
    if (!opened) return error = opened.error().message, false;
    close(renderer);
    clip_ = std::move(opened).value();
    const Skeleton& s = clip_.skeleton;
    capture_.build(s, renderer);
    // The ghost walks beside the capture, across its path (or along x when it stays in place).
    const std::size_t root = static_cast<std::size_t>(rig_root_joint(s));
    fk_pose(s, clip_.motion.frame(0), capture_.positions, capture_.rotations);
    const Vec3 start = capture_.positions[root];
    fk_pose(s, clip_.motion.frame(clip_.motion.frame_count() - 1), capture_.positions,
            capture_.rotations);
    const Vec3 path = capture_.positions[root] - start;
    const double travel = std::hypot(path.x(), path.z());
    aside_ = travel > 0.3 ? kAside * glm::vec3(static_cast<float>(-path.z() / travel), 0.0f,
                                               static_cast<float>(path.x() / travel))
                          : glm::vec3(kAside, 0.0f, 0.0f);
    loaded_ = true;
    time_ = 0;
    frame_ = step_ = 0;
    adopt(model_label, renderer);
    return true;
}

bool ClipPlayer::analyse(const GaitModel& model, const std::string& model_label,
                         Renderer& renderer) {
    if (!loaded_ || !analysed_clip_reanalyse(clip_, model)) return false;
    adopt(model_label, renderer);
    return true;
}

void ClipPlayer::adopt(const std::string& model_label, Renderer& renderer) {
    refused_ = nullptr;
    renderer.release(ghost_.mesh);
    ghost_.build(clip_.model->skeleton, renderer);
    view_label_ = model_label;
    view_stale_ = true;
    step_ = std::min(step_, clip_.analysis.steps() - 1);
    frame_ = std::min(frame_, clip_.motion.frame_count() - 1);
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
        return {"playing " + clip_.file + ", analysed by " + model_label, false};
    }
    if (!loaded_ || clip_.model == &model || refused_ == &model) return {};
    if (!analyse(model, model_label, renderer)) {
        refused_ = &model;  // said once
        return {clip_.file + ": cannot be analysed by " + model_label +
                    " (it lacks a channel that model needs); still shown with the previous model",
                true};
    }
    return {clip_.file + " analysed by " + model_label, false};
}

void ClipPlayer::close(Renderer& renderer) {
    renderer.release(capture_.mesh);
    renderer.release(ghost_.mesh);
    loaded_ = false;
    view_stale_ = true;
}

void ClipPlayer::pose() {
    capture_.pose(clip_.skeleton, clip_.motion.frame(frame_));
    ghost_.pose(clip_.model->skeleton, clip_.predicted.frame(step_));
}

void ClipPlayer::update(double dt, double speed, bool paused, bool per_step, ClipControls& controls,
                        ClipView& view) {
    if (view_stale_) {
        clip_view_fill(loaded_ ? &clip_ : nullptr, view_label_, view);
        view_stale_ = false;
    }
    if (!loaded_) return;
    const double duration = clip_.motion.duration_seconds(), rate = clip_.analysis.step_rate;
    if (controls.seek_step >= 0) {
        time_ = std::clamp(controls.seek_step, 0, clip_.analysis.steps() - 1) / rate;
        controls.seek_step = -1;
    } else if (!paused && controls.playing) {
        time_ += per_step ? 1.0 / rate : dt * speed;
        if (time_ >= duration) time_ = 0;  // play it again
    }
    frame_ = std::clamp(static_cast<int>(std::floor(time_ * clip_.motion.fps + 1e-9)), 0,
                        clip_.motion.frame_count() - 1);
    step_ = std::clamp(static_cast<int>(std::floor(time_ * rate + 1e-9)), 0,
                       clip_.analysis.steps() - 1);
    pose();
    view.time = time_;
    view.frame = frame_;
    view.step = step_;
    view.gait = clip_.analysis.gait[static_cast<std::size_t>(step_)];
    for (int g = 0; g < static_cast<int>(clip_.analysis.posterior.rows()) && g < kMaxGaits; ++g)
        view.posterior[static_cast<std::size_t>(g)] =
            static_cast<float>(clip_.analysis.posterior(g, step_));
    const GaitAnalysis& a = clip_.analysis;
    view.style = a.style_posterior.rows() ? a.style[static_cast<std::size_t>(step_)] : -1;
    view.style_posterior =
        view.style >= 0 ? static_cast<float>(a.style_posterior(view.style, step_)) : 0.0f;
    const auto& turn = clip_.observed.turn_rate;
    view.turn_rate = static_cast<std::size_t>(step_) < turn.size()
                         ? static_cast<float>(turn[static_cast<std::size_t>(step_)])
                         : 0.0f;
    const double error = clip_.analysis.prediction_error[static_cast<std::size_t>(step_)];
    view.error = std::isfinite(error) ? static_cast<float>(error) : 0.0f;
}

void ClipPlayer::render(Renderer& renderer, const glm::mat4& vp, int width, int height,
                        float ground, bool ghost, UiView& view) {
    if (!loaded_) return;
    const std::size_t root = static_cast<std::size_t>(rig_root_joint(clip_.skeleton)),
                      ghost_joint = static_cast<std::size_t>(rig_root_joint(clip_.model->skeleton));
    const glm::vec3 ghost_root = to_glm(ghost_.positions[ghost_joint]) + aside_;
    const std::array<Shadow, 2> shadows = {
        Shadow{static_cast<float>(capture_.positions[root].x()),
               static_cast<float>(capture_.positions[root].z()), 0.45f},
        Shadow{ghost_root.x, ghost_root.z, 0.45f}};
    renderer.draw_character(body_draw(capture_.mesh, capture_.skin, kCaptureColour));
    shadow_scratch_.assign(shadows.begin(), shadows.begin() + (ghost ? 2 : 1));
    renderer.draw_ground(ground, shadow_scratch_);
    const int gait = std::max(clip_.analysis.gait[static_cast<std::size_t>(step_)], 0) % 4;
    if (ghost) {
        CharacterDraw d = body_draw(ghost_.mesh, ghost_.skin, clip_gait_colour(gait));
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
    bounds_add_body(b, clip_.skeleton, capture_.positions, glm::vec3(0.0f));
    bounds_add_body(b, clip_.model->skeleton, ghost_.positions, aside_);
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
    const int gait = std::max(clip_.analysis.gait[static_cast<std::size_t>(step_)], 0);
    view.colours[1] = clip_gait_colour(gait);
    view.recognised[0] = clip_.analysis.gait[static_cast<std::size_t>(step_)] >= 0
                             ? clip_.model->gaits.names[static_cast<std::size_t>(gait)].c_str()
                             : nullptr;
    view.recognised[1] =
        view.recognised[0];  // the prediction is made under the recognised gait's command
    view.recogniser_source[0] = "the model's own analysis of the clip";
    view.recogniser_source[1] = "the command of the model's prediction: the recognised gait";
    view.ground_speed[0] = view.ground_speed[1] = -1.0f;
    view.valid_steps = std::min(kPlotSteps, step_ + 1);
    const Skeleton& s = clip_.model->skeleton;
    for (int p = 0; p < kPlotChannels; ++p) {
        const int ch = view.channel_names[static_cast<std::size_t>(p)]
                           ? s.find_channel(view.channel_names[static_cast<std::size_t>(p)])
                           : -1;
        for (int j = 0; j < kPlotSteps; ++j) {
            const int step = step_ - (kPlotSteps - 1 - j);
            const bool ok = step >= 0 && ch >= 0;
            view.values[0][static_cast<std::size_t>(p)][static_cast<std::size_t>(j)] =
                ok ? static_cast<float>(clip_.observed.frames.values(ch, step)) : 0.0f;
            view.values[1][static_cast<std::size_t>(p)][static_cast<std::size_t>(j)] =
                ok ? static_cast<float>(clip_.predicted.values(ch, step)) : 0.0f;
        }
    }
    view.marker_count = 0;
    for (const GaitSwitch& w : clip_.analysis.switches) {
        const int j = w.step - (step_ - (kPlotSteps - 1));
        if (j >= 0 && j < kPlotSteps && view.marker_count < static_cast<int>(view.markers.size()))
            view.markers[static_cast<std::size_t>(view.marker_count++)] = j;
    }
}

}  // namespace tdbn::viewer

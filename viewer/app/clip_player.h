#pragma once
// The clip player: an analysed clip (app/analysed_clip.h) played on its own skeleton at its own
// rate, with the model's one-step prediction of every step drawn as a translucent ghost beside
// the captured body, so one sees where the model disagrees with the data; its clock, the two
// bodies on the GPU, the plots and the Clip panel's requests. A longer rollout than the default
// would trail the clip by k - 1 steps (the panel says which). Playing allocates nothing
// (tests/viewer/app/test_clip_player.cpp).

#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "app/analysed_clip.h"
#include "app/camera.h"
#include "render/renderer.h"
#include "ui/panels.h"

namespace tdbn::viewer {

class ClipPlayer {
  public:
    // Reads `clip` (on `asf`, or on the model's skeleton when `asf` is empty; BVH files are
    // converted to that skeleton's channels), analyses it with `model` (which must outlive the
    // player or the next analyse()) and uploads its bodies. False with `error` set, the player
    // unchanged.
    bool open(const std::string& clip, const std::string& asf, const GaitModel& model,
              const std::string& model_label, Renderer& renderer, std::string& error);
    void close(Renderer& renderer);
    bool loaded() const { return loaded_; }
    // The model whose analysis is shown; analyse() redoes it for another (false, and the old
    // analysis kept, when the clip lacks a channel that model needs).
    const GaitModel* model() const { return loaded_ ? clip_.model : nullptr; }
    bool analyse(const GaitModel& model, const std::string& model_label, Renderer& renderer);

    // The panel's requests (open or close a clip) and, when `model` is not the one whose
    // analysis is shown, the analysis again with it. Returns a notice or an error for the panel.
    struct Notice {
        std::string message;
        bool error = false;
    };
    Notice handle(ClipControls& controls, const GaitModel& model, const std::string& model_label,
                  Renderer& renderer);

    // Advances the clock by `dt` seconds at `speed` (or by one model step with `per_step`, for
    // scripted captures) unless paused, applies the panel's seek, poses both bodies, fills `view`.
    void update(double dt, double speed, bool paused, bool per_step, ClipControls& controls,
                ClipView& view);
    // The captured body, the ground, then the ghost over them (translucent), and the labels'
    // positions in `view` (series 0 the capture, 1 the ghost).
    void render(Renderer& renderer, const glm::mat4& view_projection, int width, int height,
                float ground, bool ghost, UiView& view);
    // A box around both bodies in any pose of their gait (joints, an envelope about each root,
    // the label above the head), down to the floor at `ground`, for the camera to frame.
    Bounds bounds(float ground) const;
    // The plots: series 0 the data, 1 the model's prediction, of the plotted channels, over the
    // last kPlotSteps steps up to the current one; the Gait panel's recognised gait.
    void fill_plots(UiView& view) const;

  private:
    // A body on its skeleton: its mesh on the GPU, its rest pose, and its pose's buffers.
    struct Body {
        GpuMesh mesh;
        std::vector<Vec3> rest, positions;
        std::vector<Mat3> rotations;
        std::vector<float> skin;
        // Sizes the buffers for `skeleton`, poses it at rest and uploads its mesh.
        void build(const Skeleton& skeleton, Renderer& renderer);
        // Poses it at `frame` (a frame of `skeleton`'s channels), skin matrices included.
        void pose(const Skeleton& skeleton, std::span<const double> frame);
    };

    // Shows the clip's (new) analysis: the ghost's body on its model's skeleton, labelled.
    void adopt(const std::string& model_label, Renderer& renderer);
    void pose();

    bool loaded_ = false;
    AnalysedClip clip_;
    const GaitModel* refused_ = nullptr;  // a model that cannot analyse the clip (already reported)
    Body capture_, ghost_;                // the clip on its skeleton; the prediction on the model's
    std::vector<Shadow> shadow_scratch_ = std::vector<Shadow>(2);
    std::string view_label_;
    bool view_stale_ = true;             // the view's per-clip fields need filling
    glm::vec3 aside_{0.9f, 0.0f, 0.0f};  // the ghost's offset: across the clip's path
    double time_ = 0;
    int frame_ = 0, step_ = 0;
};

}  // namespace tdbn::viewer

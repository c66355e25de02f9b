#pragma once
// The viewer's orbit camera: it looks at the middle of what it frames (a box around the shown
// characters) from a yaw, a pitch and a distance, and draws it into a region of the image (the
// part the panels leave free) by shifting the lens, so the rest of the image still shows the
// floor around it. The distance is the one at which the box fits the region, times the user's
// zoom. The pitch stays above the horizon and the aim above the floor, the zoom and the pan
// within a few sizes of the scene, so the view never goes under the ground or loses the scene.

#include <glm/glm.hpp>
#include <vector>

#include "core/rotation.h"
#include "mocap/skeleton.h"

namespace tdbn::viewer {

// Where the 3-D view shows in the image: fractions of its width and height from the top left.
struct ViewRegion {
    float x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    bool operator==(const ViewRegion&) const = default;
};

// An axis-aligned box in the world, metres.
struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
};

// Grows `box` to hold a body of `skeleton` posed at `positions` (world metres) and moved by
// `offset`: the joints from the rig's root down (a BVH's static root above the hips, left where
// it is while the body travels, is no part of it), with room above each for the head and the
// label, and about the root for the stride and the arm swing.
void bounds_add_body(Bounds& box, const Skeleton& skeleton, const std::vector<Vec3>& positions,
                     const glm::vec3& offset);

class OrbitCamera {
  public:
    static constexpr double kMinPitch = 0.05, kMaxPitch = 1.45;  // radians above the horizon
    static constexpr double kMinZoom = 0.35, kMaxZoom = 2.5;     // factors of the framing distance
    static constexpr double kGlideSeconds = 0.12;                // time constant of a re-framing

    // Back to the starting yaw, pitch and zoom, the pan cleared (the framing is kept).
    void reset();
    // Mouse drag by (dx, dy) pixels: turn about the aim.
    void orbit(double dx, double dy);
    // Mouse drag: move the aim in the view plane (scaled by the distance), within the scene.
    void pan(double dx, double dy);
    // Wheel steps: positive moves closer.
    void zoom(double steps);
    // The floor's height: the aim stays above it.
    void set_floor(float y) { floor_ = y; }
    // Frames `box` into `region` of a width x height image: aims at its middle, at the distance
    // where all of it shows in the region from the current yaw and pitch. Glides there, or jumps
    // when `snap`.
    void frame(const Bounds& box, const ViewRegion& region, int width, int height, bool snap);
    // Keeps aiming at the middle of `box` (the characters travel); the distance grows when the
    // box no longer fits the region and shrinks when it fills well under half of it (characters
    // travelling at different speeds spread out and gather), not with every swing of a limb.
    void follow(const Bounds& box, int width, int height);
    // Advances a glide by `dt` seconds.
    void update(double dt);
    // Width over height of `box` as the camera sees it (for choosing a region that fits it).
    float apparent_aspect(const Bounds& box) const;

    // View-projection for a width x height image (the region's lens shift included), and the
    // eye position.
    glm::mat4 view_projection(int width, int height, glm::vec3& eye) const;
    double yaw() const { return yaw_; }
    double pitch() const { return pitch_; }
    double distance() const { return distance_ * zoom_; }
    glm::vec3 aim() const { return aim_ + pan_; }
    const ViewRegion& region() const { return region_; }

  private:
    void clamp_pan();
    double fit_distance(const Bounds& box, const ViewRegion& region, int width, int height) const;

    double yaw_ = 0.6, pitch_ = 0.25, zoom_ = 1.0;
    double distance_ = 4.5, goal_distance_ = 4.5;  // framing distance, before the zoom
    glm::vec3 aim_{0.0f, 0.9f, 0.0f}, goal_aim_{0.0f, 0.9f, 0.0f}, pan_{0.0f};
    float floor_ = 0.0f, scene_radius_ = 1.0f, scene_top_ = 2.0f;
    ViewRegion region_;
};

// Pixel position (from the top left) of a world point in a width x height image, as `vp`
// projects it; false when it is behind the camera.
bool project_to_pixels(const glm::mat4& vp, const glm::vec3& point, int width, int height,
                       glm::vec2& out);

}  // namespace tdbn::viewer

#include "app/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "mocap/rig.h"
#include "render/renderer.h"

namespace tdbn::viewer {

void bounds_add_body(Bounds& box, const Skeleton& skeleton, const std::vector<Vec3>& positions,
                     const glm::vec3& offset) {
    const int root = rig_root_joint(skeleton);
    // Whether joint j is above the root (walks the few joints above it; allocates nothing).
    const auto above_root = [&](int j) {
        for (int a = skeleton.parent(root); a >= 0; a = skeleton.parent(a))
            if (a == j) return true;
        return false;
    };
    for (std::size_t j = 0; j < positions.size(); ++j) {
        if (above_root(static_cast<int>(j))) continue;
        const glm::vec3 q = to_glm(positions[j]) + offset;
        box.lo = glm::min(box.lo, q - glm::vec3(0.15f, 0.0f, 0.15f));
        box.hi = glm::max(box.hi, q + glm::vec3(0.15f, 0.45f, 0.15f));  // the head, the label
    }
    if (static_cast<std::size_t>(root) >= positions.size()) return;
    // The stride and the arm swing (a running foot reaches about 0.45 m from the root).
    const glm::vec3 r = to_glm(positions[static_cast<std::size_t>(root)]) + offset;
    box.lo = glm::min(box.lo, r - glm::vec3(0.4f, 0.0f, 0.5f));
    box.hi = glm::max(box.hi, r + glm::vec3(0.4f, 0.0f, 0.5f));
}
namespace {

constexpr float kFieldOfView = 40.0f;  // degrees, vertical, over the region's height
constexpr double kMargin = 0.06;       // of the region, on each side

// Towards the eye from the aim.
glm::vec3 backwards(double yaw, double pitch) {
    return glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                     std::cos(pitch) * std::cos(yaw));
}

float region_aspect(const ViewRegion& r, int w, int h) {
    return std::max(1.0f, (r.x1 - r.x0) * static_cast<float>(w)) /
           std::max(1.0f, (r.y1 - r.y0) * static_cast<float>(h));
}

}  // namespace

void OrbitCamera::reset() {
    yaw_ = 0.6;
    pitch_ = 0.25;
    zoom_ = 1.0;
    pan_ = glm::vec3(0.0f);
}

void OrbitCamera::orbit(double dx, double dy) {
    yaw_ -= dx * 0.008;
    pitch_ = std::clamp(pitch_ + dy * 0.006, kMinPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy) {
    const glm::vec3 right(std::cos(yaw_), 0.0f, -std::sin(yaw_));
    const float scale = static_cast<float>(0.001 * distance());
    pan_ += right * static_cast<float>(-dx) * scale +
            glm::vec3(0, 1, 0) * static_cast<float>(dy) * scale;
    clamp_pan();
}

// The aim stays within the scene's radius of the framed box's middle, and between the floor
// (a little above it) and the top of the box.
void OrbitCamera::clamp_pan() {
    const float r = std::max(1.0f, scene_radius_);
    const glm::vec2 flat(pan_.x, pan_.z);
    if (glm::length(flat) > r) {
        const glm::vec2 f = glm::normalize(flat) * r;
        pan_.x = f.x;
        pan_.z = f.y;
    }
    pan_.y =
        std::clamp(pan_.y, floor_ + 0.2f - goal_aim_.y, std::max(scene_top_ - goal_aim_.y, 0.0f));
}

void OrbitCamera::zoom(double steps) {
    zoom_ = std::clamp(zoom_ * std::pow(0.9, steps), kMinZoom, kMaxZoom);
}

// The distance d at which every corner of the box is inside the frustum: a corner at (x, y)
// across the view and z towards the eye from the aim needs |x| <= (d - z) tan(h/2) and
// |y| <= (d - z) tan(v/2), so d >= z + |x| / tan(h/2) and d >= z + |y| / tan(v/2).
// The distance at which every corner of `box` shows in `region` from the current yaw and pitch.
double OrbitCamera::fit_distance(const Bounds& box, const ViewRegion& region, int w, int h) const {
    const glm::vec3 centre = box.centre();
    const glm::vec3 back = backwards(yaw_, pitch_);
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), back));
    const glm::vec3 up = glm::cross(back, right);
    const double tan_v = std::tan(glm::radians(kFieldOfView) / 2) * (1 - 2 * kMargin);
    const double tan_h =
        std::tan(glm::radians(kFieldOfView) / 2) * region_aspect(region, w, h) * (1 - 2 * kMargin);
    double d = 1.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                          (corner & 4) ? box.hi.z : box.lo.z);
        const glm::vec3 rel = p - centre;
        const double z = glm::dot(rel, back);
        d = std::max({d, z + std::abs(glm::dot(rel, right)) / tan_h,
                      z + std::abs(glm::dot(rel, up)) / tan_v, z + 0.5});
    }
    return d;
}

void OrbitCamera::frame(const Bounds& box, const ViewRegion& region, int w, int h, bool snap) {
    region_ = region;
    const glm::vec3 centre = box.centre();
    goal_distance_ = fit_distance(box, region, w, h);
    goal_aim_ = centre;
    scene_radius_ = 0.5f * glm::length(box.hi - box.lo);
    scene_top_ = box.hi.y;
    if (snap) {
        distance_ = goal_distance_;
        aim_ = goal_aim_;
    }
    clamp_pan();
}

void OrbitCamera::follow(const Bounds& box, int w, int h) {
    const glm::vec3 c = box.centre();
    goal_aim_ = glm::vec3(c.x, goal_aim_.y, c.z);
    aim_ = glm::vec3(c.x, aim_.y, c.z);
    const double fit = fit_distance(box, region_, w, h);
    if (fit > goal_distance_ || fit < 0.6 * goal_distance_) goal_distance_ = fit;
    scene_radius_ = std::max(scene_radius_, 0.5f * glm::length(box.hi - box.lo));
}

void OrbitCamera::update(double dt) {
    const double k = 1.0 - std::exp(-std::max(dt, 0.0) / kGlideSeconds);
    distance_ += (goal_distance_ - distance_) * k;
    aim_ += (goal_aim_ - aim_) * static_cast<float>(k);
}

float OrbitCamera::apparent_aspect(const Bounds& box) const {
    const glm::vec3 size = box.hi - box.lo;
    const float across = std::abs(size.x * static_cast<float>(std::cos(yaw_))) +
                         std::abs(size.z * static_cast<float>(std::sin(yaw_)));
    return across / std::max(size.y, 0.1f);
}

// The region's projection (its own aspect) moved and scaled into the image: clip x and y are
// scaled by the region's share of the image and shifted to its centre.
glm::mat4 OrbitCamera::view_projection(int w, int h, glm::vec3& eye) const {
    const glm::vec3 centre = aim();
    eye = centre + static_cast<float>(distance()) * backwards(yaw_, pitch_);
    const glm::mat4 view = glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
    const float far = 4.0f * ground_reach(eye.y - floor_);  // the floor's edge is beyond it
    const glm::mat4 proj =
        glm::perspective(glm::radians(kFieldOfView), region_aspect(region_, w, h), 0.05f, far);
    glm::mat4 shift(1.0f);
    shift[0][0] = region_.x1 - region_.x0;
    shift[1][1] = region_.y1 - region_.y0;
    shift[3][0] = region_.x0 + region_.x1 - 1.0f;
    shift[3][1] = 1.0f - (region_.y0 + region_.y1);
    return shift * proj * view;
}

bool project_to_pixels(const glm::mat4& vp, const glm::vec3& p, int w, int h, glm::vec2& out) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    out = {(clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(w),
           (0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(h)};
    return clip.w > 0;
}

}  // namespace tdbn::viewer

#include "app/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tdbn::viewer {

void OrbitCamera::reset(bool group) {
    yaw_ = 0.6;
    pitch_ = 0.25;
    distance_ = group ? 8.2 : 4.5;
    pan_ = glm::vec3(0.0f);
}

void OrbitCamera::orbit(double dx, double dy) {
    yaw_ -= dx * 0.008;
    pitch_ = std::clamp(pitch_ + dy * 0.006, kMinPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy) {
    const glm::vec3 right(std::cos(yaw_), 0.0f, -std::sin(yaw_));
    const float scale = static_cast<float>(0.004 * distance_ / 4);
    pan_ += right * static_cast<float>(-dx) * scale + glm::vec3(0, 1, 0) * static_cast<float>(dy) * scale;
}

void OrbitCamera::zoom(double steps) { distance_ = std::clamp(distance_ * std::pow(0.9, steps), kMinDistance, kMaxDistance); }

glm::mat4 OrbitCamera::view_projection(int w, int h, glm::vec3& eye) const {
    const glm::vec3 centre = target_ + pan_;
    eye = centre + static_cast<float>(distance_) *
                       glm::vec3(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
    const glm::mat4 view = glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
    const glm::mat4 proj = glm::perspective(glm::radians(40.0f), static_cast<float>(w) / static_cast<float>(std::max(h, 1)), 0.05f, 100.0f);
    return proj * view;
}

bool project_to_pixels(const glm::mat4& vp, const glm::vec3& p, int w, int h, glm::vec2& out) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    out = {(clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(w), (0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(h)};
    return clip.w > 0;
}

}  // namespace tdbn::viewer

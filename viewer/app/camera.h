#pragma once
// The viewer's orbit camera: it looks at a target (which follows the shown characters) from a
// yaw, a pitch and a distance; the user orbits, pans and zooms it. The pitch stays above the
// floor and the distance within bounds, so the view never goes under the ground or out of
// sight of the scene.

#include <glm/glm.hpp>

namespace tdbn::viewer {

class OrbitCamera {
public:
    static constexpr double kMinPitch = 0.05, kMaxPitch = 1.45;  // radians above the horizon
    static constexpr double kMinDistance = 1.0, kMaxDistance = 30.0;

    // Back to the starting view for one character or (`group`) several side by side.
    void reset(bool group);
    // Mouse drag by (dx, dy) pixels: turn about the target.
    void orbit(double dx, double dy);
    // Mouse drag: move the target in the view plane (scaled by the distance).
    void pan(double dx, double dy);
    // Wheel steps: positive moves closer.
    void zoom(double steps);
    // The point the camera follows (before the user's pan).
    void follow(const glm::vec3& target) { target_ = target; }

    // View-projection for a width x height image, and the eye position.
    glm::mat4 view_projection(int width, int height, glm::vec3& eye) const;
    double yaw() const { return yaw_; }
    double pitch() const { return pitch_; }
    double distance() const { return distance_; }

private:
    double yaw_ = 0.6, pitch_ = 0.25, distance_ = 4.5;
    glm::vec3 target_{0.0f, 0.9f, 0.0f}, pan_{0.0f};
};

// Pixel position (from the top left) of a world point in a width x height image, as `vp`
// projects it; false when it is behind the camera.
bool project_to_pixels(const glm::mat4& vp, const glm::vec3& point, int width, int height, glm::vec2& out);

}  // namespace tdbn::viewer

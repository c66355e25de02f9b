#include "app/camera_controller.h"

#include <cmath>

namespace tdbn::viewer {
namespace {

// Two regions the same to within a few pixels (the layout settles over a frame or two).
bool near(const ViewRegion& a, const ViewRegion& b) {
    constexpr float kTolerance = 0.004f;
    return std::abs(a.x0 - b.x0) < kTolerance && std::abs(a.y0 - b.y0) < kTolerance &&
           std::abs(a.x1 - b.x1) < kTolerance && std::abs(a.y1 - b.y1) < kTolerance;
}

}  // namespace

void CameraController::set_floor(float y) {
    floor_ = y;
    camera_.set_floor(y);
}

void CameraController::reset() {
    camera_.reset();
    reframe_ = true;
}

std::optional<glm::vec2> CameraController::apply_mouse(const InputState& in, bool ui_has_mouse) {
    const std::optional<glm::vec2> clicked = click(in, ui_has_mouse);
    if (!ui_has_mouse && (in.left || in.right)) {
        if (dragging_) {
            const double dx = in.mouse_x - last_x_, dy = in.mouse_y - last_y_;
            if (in.left)
                camera_.orbit(dx, dy);
            else
                camera_.pan(dx, dy);
        }
        dragging_ = true;
    } else {
        dragging_ = false;
    }
    last_x_ = in.mouse_x;
    last_y_ = in.mouse_y;
    if (!ui_has_mouse && in.scroll != 0) camera_.zoom(in.scroll);
    return clicked;
}

// The press and release are those the platform saw between two polls, or, without them
// (headless input), the button's state changing from one frame to the next.
std::optional<glm::vec2> CameraController::click(const InputState& in, bool ui_has_mouse) {
    const bool pressed = in.left_pressed || (in.left && !left_was_down_);
    const bool released = in.left_released || (!in.left && left_was_down_);
    if (pressed && !ui_has_mouse) {
        pressed_x_ = in.left_pressed ? in.press_x : in.mouse_x;
        pressed_y_ = in.left_pressed ? in.press_y : in.mouse_y;
        left_moved_ = false, press_over_view_ = true;
    } else if (pressed) {
        press_over_view_ = false;
    }
    const double x = in.left_released ? in.release_x : in.mouse_x,
                 y = in.left_released ? in.release_y : in.mouse_y;
    if ((in.left || released) && std::hypot(x - pressed_x_, y - pressed_y_) > 4) left_moved_ = true;
    std::optional<glm::vec2> picked;
    if (released && press_over_view_ && !left_moved_ && !ui_has_mouse) picked = floor_point(x, y);
    if (released) press_over_view_ = false;
    left_was_down_ = in.left;
    return picked;
}

std::optional<glm::vec2> CameraController::floor_point(double x, double y) const {
    const int w = framed_.width, h = framed_.height;
    if (w <= 0 || h <= 0) return std::nullopt;
    const glm::mat4 inverse = glm::inverse(view_projection(w, h));
    const float nx = static_cast<float>(2.0 * x / w - 1.0),
                ny = static_cast<float>(1.0 - 2.0 * y / h);
    glm::vec4 near_point = inverse * glm::vec4(nx, ny, -1.0f, 1.0f),
              far_point = inverse * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 a = glm::vec3(near_point) / near_point.w,
                    b = glm::vec3(far_point) / far_point.w;
    if (!(std::abs(b.y - a.y) > 1e-6f)) return std::nullopt;
    const float t = (floor_ - a.y) / (b.y - a.y);
    if (!(t > 0.0f && t < 1.0f)) return std::nullopt;  // the floor is not under this pixel
    const glm::vec3 p = a + t * (b - a);
    return glm::vec2(p.x, p.z);
}

// Models with root motion travel (the camera follows them); the others stay in their lane.
void CameraController::frame(const Bounds& box, const Framing& now, bool follow, double dt) {
    const bool changed = now.side_by_side != framed_.side_by_side ||
                         now.variant != framed_.variant || now.count != framed_.count ||
                         now.width != framed_.width || now.height != framed_.height ||
                         !near(now.region, framed_.region);
    if (changed || reframe_) {
        camera_.frame(box, now.region, now.width, now.height, framed_.count == 0);
        framed_ = now;
        reframe_ = false;
    } else if (follow) {
        camera_.follow(box, now.width, now.height);
    }
    camera_.update(dt);
}

glm::mat4 CameraController::view_projection(int w, int h) const {
    glm::vec3 eye;
    return camera_.view_projection(w, h, eye);
}

}  // namespace tdbn::viewer

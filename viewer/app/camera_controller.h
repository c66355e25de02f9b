#pragma once
// The camera as the mouse and the app move it: the orbit camera (app/camera.h), the mouse over
// the 3-D view (left drag orbits, right drag pans, the wheel zooms, a left click picks a point of
// the floor), and the framing of the shown characters into the region the panels leave free.

#include <glm/glm.hpp>
#include <optional>

#include "app/camera.h"
#include "platform/window.h"

namespace tdbn::viewer {

// What the camera frames: which characters, into which region of which image.
struct Framing {
    bool side_by_side = false;
    int variant = -1;  // the one shown in single mode, -1 side by side
    int count = 0, width = 0, height = 0;
    ViewRegion region;
};

class CameraController {
  public:
    // The floor's height (metres): the aim stays above it, and clicks pick points on it.
    void set_floor(float y);
    // Moves the camera by the mouse unless the panels have it. Returns the point of the floor
    // (x, z) a left click picked: a press and release within a few pixels, over the view.
    std::optional<glm::vec2> apply_mouse(const InputState& input, bool ui_has_mouse);
    // Back to the starting yaw, pitch and zoom; the next frame() frames afresh.
    void reset();
    // The next frame() frames afresh.
    void reframe() { reframe_ = true; }
    // Frames `box` into `now`'s region when what is shown, the region or the image changed since
    // the last framing (or afresh was asked), else keeps following it when `follow`; then glides
    // by `dt` seconds.
    void frame(const Bounds& box, const Framing& now, bool follow, double dt);
    const OrbitCamera& camera() const { return camera_; }
    // World positions (metres) to clip space in a width x height image.
    glm::mat4 view_projection(int width, int height) const;

  private:
    std::optional<glm::vec2> click(const InputState& input, bool ui_has_mouse);
    // The point of the floor under pixel (x, y) of the last framed image, if the ray meets it.
    std::optional<glm::vec2> floor_point(double x, double y) const;

    OrbitCamera camera_;
    Framing framed_;
    bool reframe_ = true;
    float floor_ = 0;
    double last_x_ = 0, last_y_ = 0;  // the mouse last frame
    bool dragging_ = false;
    double pressed_x_ = 0, pressed_y_ = 0;  // where the left button went down over the view
    bool left_was_down_ = false, left_moved_ = false, press_over_view_ = false;
};

}  // namespace tdbn::viewer

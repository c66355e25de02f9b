#pragma once
// The desktop platform: a GLFW window with an OpenGL 3.3 core context, input from GLFW's event
// callbacks, and the Dear ImGui GLFW backend. The only module that includes GLFW.

#include <string>

struct GLFWwindow;

namespace tdbn::viewer {

// Input gathered since the last poll.
struct InputState {
    double mouse_x = 0, mouse_y = 0;
    bool left = false, right = false, middle = false;
    double scroll = 0;
    // Keys pressed since the last poll, from key events (a tap between two polls is seen).
    char gait_key = 0;   // the last gait key pressed: 'w' (walk), 'r' (run), '1'..'9'; 0 none
    char style_key = 0;  // the last style key pressed: Shift + '1'..'9'; 0 none
    int pause = 0;       // presses of space (each toggles)
    bool step = false, screenshot = false, reset_camera = false, quit = false;
    bool reset_layout = false;  // L
    // Left button presses and releases since the last poll, where each happened (a click
    // pressed and released between two polls is seen).
    bool left_pressed = false, left_released = false;
    double press_x = 0, press_y = 0, release_x = 0, release_y = 0;
    // Steering: presses of A or Left (+1 each) less presses of D or Right, and which way one is
    // held now (+1 left, -1 right, 0). With Ctrl, Alt or Super held these keys do nothing (they
    // are the panels' shortcuts, such as Ctrl+A).
    int turn_presses = 0, turn_held = 0;
};

class Window {
  public:
    bool open(int width, int height, const std::string& title, bool visible, std::string& error);
    void close();
    bool should_close() const;
    // Processes pending events and takes the input gathered since the last poll.
    void poll(InputState& input);
    void swap();
    void framebuffer_size(int& width, int& height) const;
    double time() const;
    // GL function lookup for gl_load.
    static void* proc_address(const char* name);
    // Dear ImGui's GLFW backend (after ImGui::CreateContext). Key events reach ImGui through a
    // queue (platform/key_events.h), so its widgets see a tap shorter than a frame too.
    void imgui_init();
    void imgui_new_frame();
    void imgui_shutdown();
    // The GLFW window, for tests that send it X events.
    GLFWwindow* handle() const { return window_; }

  private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace tdbn::viewer

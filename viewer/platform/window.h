#pragma once
// The desktop platform: a GLFW window with an OpenGL 3.3 core context, input polling, and the
// Dear ImGui GLFW backend. The only module that includes GLFW.

#include <string>

struct GLFWwindow;

namespace tdbn::viewer {

// Input gathered since the last poll.
struct InputState {
    double mouse_x = 0, mouse_y = 0;
    bool left = false, right = false, middle = false;
    double scroll = 0;
    // Keys pressed since the last poll (edge-triggered, from key events: a tap between two
    // polls is seen).
    bool walk = false, run = false, pause = false, step = false, screenshot = false, reset_camera = false, quit = false;
    int gait = -1;  // 0..8 for the keys 1..9, the last pressed; -1 none
};

class Window {
public:
    bool open(int width, int height, const std::string& title, bool visible, std::string& error);
    void close();
    bool should_close() const;
    void poll(InputState& input);
    void swap();
    void framebuffer_size(int& width, int& height) const;
    double time() const;
    // GL function lookup for gl_load.
    static void* proc_address(const char* name);
    // Dear ImGui's GLFW backend (after ImGui::CreateContext).
    void imgui_init();
    void imgui_new_frame();
    void imgui_shutdown();

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace tdbn::viewer

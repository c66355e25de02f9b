#include "platform/window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

namespace tdbn::viewer {
namespace {

double g_scroll = 0;
bool g_keys[7] = {};
int g_gait_key = -1;

void on_scroll(GLFWwindow*, double, double dy) { g_scroll += dy; }
void on_key(GLFWwindow*, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
    switch (key) {
        case GLFW_KEY_W: g_keys[0] = true; break;
        case GLFW_KEY_R: g_keys[1] = true; break;
        case GLFW_KEY_SPACE: g_keys[2] = true; break;
        case GLFW_KEY_PERIOD: g_keys[3] = true; break;
        case GLFW_KEY_F12: g_keys[4] = true; break;
        case GLFW_KEY_HOME: g_keys[5] = true; break;
        case GLFW_KEY_ESCAPE: g_keys[6] = true; break;
        default:
            if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) g_gait_key = key - GLFW_KEY_1;
            break;
    }
}

}  // namespace

bool Window::open(int width, int height, const std::string& title, bool visible, std::string& error) {
    glfwSetErrorCallback([](int, const char* d) { (void)d; });
    if (!glfwInit()) {
        error = "cannot initialise GLFW (is there a display? use --headless)";
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // MSAA costs a factor of several on software renderers
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        error = "cannot create an OpenGL 3.3 core window";
        glfwTerminate();
        return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);
    glfwSetScrollCallback(window_, on_scroll);
    glfwSetKeyCallback(window_, on_key);
    return true;
}

void Window::close() {
    if (window_) glfwDestroyWindow(window_);
    window_ = nullptr;
    glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }

void Window::poll(InputState& in) {
    glfwPollEvents();
    glfwGetCursorPos(window_, &in.mouse_x, &in.mouse_y);
    in.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    in.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    in.middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    in.scroll = g_scroll;
    g_scroll = 0;
    in.walk = g_keys[0];
    in.run = g_keys[1];
    in.pause = g_keys[2];
    in.step = g_keys[3];
    in.screenshot = g_keys[4];
    in.reset_camera = g_keys[5];
    in.quit = g_keys[6];
    in.gait = g_gait_key;
    for (bool& k : g_keys) k = false;
    g_gait_key = -1;
}

void Window::swap() { glfwSwapBuffers(window_); }
void Window::framebuffer_size(int& w, int& h) const { glfwGetFramebufferSize(window_, &w, &h); }
double Window::time() const { return glfwGetTime(); }
void* Window::proc_address(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
void Window::imgui_init() { ImGui_ImplGlfw_InitForOpenGL(window_, true); }
void Window::imgui_new_frame() { ImGui_ImplGlfw_NewFrame(); }
void Window::imgui_shutdown() { ImGui_ImplGlfw_Shutdown(); }

}  // namespace tdbn::viewer

#include "platform/window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "platform/key_events.h"

namespace tdbn::viewer {
namespace {

// What the callbacks gathered since the last poll (GLFW calls them from glfwPollEvents).
double g_scroll = 0;
InputState g_keys;
KeyEventQueue g_imgui_keys;  // on their way to Dear ImGui, a change per key per frame
bool g_imgui = false;

void on_scroll(GLFWwindow*, double, double dy) { g_scroll += dy; }

// The pointer as the events so far left it. glfwGetCursorPos asks the X server for where the
// pointer is now, so a press and release read in one batch of events (a quick drag) would both get
// the drag's end, and the drag would read as a click.
double g_event_x = 0, g_event_y = 0;
bool g_event_seen = false;

void on_cursor(GLFWwindow*, double x, double y) {
    g_event_x = x, g_event_y = y, g_event_seen = true;
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    double x = g_event_x, y = g_event_y;
    if (!g_event_seen) glfwGetCursorPos(window, &x, &y);
    if (action == GLFW_PRESS) {
        g_keys.left_pressed = true, g_keys.press_x = x, g_keys.press_y = y;
    } else if (action == GLFW_RELEASE) {
        g_keys.left_released = true, g_keys.release_x = x, g_keys.release_y = y;
    }
}

constexpr int kShortcutMods = GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;

// The viewer's keys act on their press, unless a panel has the keyboard (typing in a field).
void on_key(GLFWwindow*, int key, int scancode, int action, int mods) {
    if (g_imgui) g_imgui_keys.push({key, scancode, action, mods});
    if (action != GLFW_PRESS) return;
    if (g_imgui && ImGui::GetIO().WantCaptureKeyboard) return;
    if (mods & kShortcutMods) return;  // Ctrl+A and the like belong to the panels
    switch (key) {
        case GLFW_KEY_W:
            g_keys.gait_key = 'w';
            break;
        case GLFW_KEY_R:
            g_keys.gait_key = 'r';
            break;
        case GLFW_KEY_SPACE:
            ++g_keys.pause;
            break;
        case GLFW_KEY_PERIOD:
            g_keys.step = true;
            break;
        case GLFW_KEY_F12:
            g_keys.screenshot = true;
            break;
        case GLFW_KEY_HOME:
            g_keys.reset_camera = true;
            break;
        case GLFW_KEY_L:
            g_keys.reset_layout = true;
            break;
        case GLFW_KEY_ESCAPE:
            g_keys.quit = true;
            break;
        case GLFW_KEY_A:
        case GLFW_KEY_LEFT:
            ++g_keys.turn_presses;
            break;
        case GLFW_KEY_D:
        case GLFW_KEY_RIGHT:
            --g_keys.turn_presses;
            break;
        default:
            if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
                const char digit = static_cast<char>('1' + key - GLFW_KEY_1);
                (mods & GLFW_MOD_SHIFT ? g_keys.style_key : g_keys.gait_key) = digit;
            }
            break;
    }
}

}  // namespace

bool Window::open(int width, int height, const std::string& title, bool visible,
                  std::string& error) {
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
    glfwSetWindowSizeLimits(window_, 480, 360, GLFW_DONT_CARE,
                            GLFW_DONT_CARE);  // below this the panels leave no view
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);
    glfwSetScrollCallback(window_, on_scroll);
    glfwSetCursorPosCallback(window_, on_cursor);
    glfwSetMouseButtonCallback(window_, on_mouse_button);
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
    in.gait_key = g_keys.gait_key;
    in.style_key = g_keys.style_key;
    in.pause = g_keys.pause;
    in.step = g_keys.step;
    in.screenshot = g_keys.screenshot;
    in.reset_camera = g_keys.reset_camera;
    in.quit = g_keys.quit;
    in.turn_presses = g_keys.turn_presses;
    in.reset_layout = g_keys.reset_layout;
    in.left_pressed = g_keys.left_pressed, in.left_released = g_keys.left_released;
    in.press_x = g_keys.press_x, in.press_y = g_keys.press_y;
    in.release_x = g_keys.release_x, in.release_y = g_keys.release_y;
    const auto down = [this](int key) { return glfwGetKey(window_, key) == GLFW_PRESS; };
    const bool typing = g_imgui && ImGui::GetIO().WantCaptureKeyboard;
    const bool shortcut = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL) ||
                          down(GLFW_KEY_LEFT_ALT) || down(GLFW_KEY_RIGHT_ALT) ||
                          down(GLFW_KEY_LEFT_SUPER) || down(GLFW_KEY_RIGHT_SUPER);
    in.turn_held = typing || shortcut ? 0
                                      : (down(GLFW_KEY_A) || down(GLFW_KEY_LEFT) ? 1 : 0) -
                                            (down(GLFW_KEY_D) || down(GLFW_KEY_RIGHT) ? 1 : 0);
    g_keys = InputState{};
}

void Window::swap() { glfwSwapBuffers(window_); }
void Window::framebuffer_size(int& w, int& h) const { glfwGetFramebufferSize(window_, &w, &h); }
double Window::time() const { return glfwGetTime(); }
void* Window::proc_address(const char* name) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

// The backend installs its callbacks (chaining to the scroll one above); its key callback is
// then replaced by on_key, which queues key events that imgui_new_frame hands to the backend.
void Window::imgui_init() {
    glfwSetKeyCallback(window_, nullptr);  // so that the backend does not chain back to on_key
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    glfwSetKeyCallback(window_, on_key);
    g_imgui = true;
}

void Window::imgui_new_frame() {
    g_imgui_keys.release_frame([this](const KeyEvent& e) {
        ImGui_ImplGlfw_KeyCallback(window_, e.key, e.scancode, e.action, e.mods);
    });
    ImGui_ImplGlfw_NewFrame();
}

void Window::imgui_shutdown() {
    g_imgui = false;
    g_imgui_keys = KeyEventQueue{};
    ImGui_ImplGlfw_Shutdown();
    glfwSetKeyCallback(window_, on_key);
}

}  // namespace tdbn::viewer

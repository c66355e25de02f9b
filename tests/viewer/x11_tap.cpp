#include "viewer/x11_tap.h"

#include <X11/Xlib.h>

// From glfw3native.h, which would also want the Xrandr headers.
extern "C" ::Window glfwGetX11Window(GLFWwindow* window);

bool x11_send_tap(GLFWwindow* window, const char* keysym, bool shift) {
    Display* display = XOpenDisplay(nullptr);  // a connection of its own, like another client's
    if (!display) return false;
    static Time time = 1000;
    const ::Window target = glfwGetX11Window(window);
    XKeyEvent e{};
    e.display = display;
    e.window = target;
    e.root = DefaultRootWindow(display);
    e.subwindow = None;
    e.x = e.y = e.x_root = e.y_root = 10;
    e.keycode = XKeysymToKeycode(display, XStringToKeysym(keysym));
    e.same_screen = True;
    e.state = shift ? ShiftMask : 0;
    e.type = KeyPress;
    e.time = time++;
    bool ok = XSendEvent(display, target, True, KeyPressMask, reinterpret_cast<XEvent*>(&e)) != 0;
    e.type = KeyRelease;
    e.time = time++;
    ok =
        ok && XSendEvent(display, target, True, KeyReleaseMask, reinterpret_cast<XEvent*>(&e)) != 0;
    XSync(display, False);
    XCloseDisplay(display);
    return ok && e.keycode != 0;
}

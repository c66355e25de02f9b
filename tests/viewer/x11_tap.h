#pragma once
// Key events sent to a GLFW window through the X server, as a keyboard would send them (for
// tests under Xvfb). Apart from the viewer's headers: Xlib's macros (Status, None, ...) clash
// with them.

struct GLFWwindow;

// Sends a press and then a release of the key named `keysym` (X's names: "w", "r", "space") to
// the window, with Shift held when `shift`, and waits until the X server has queued both for it.
// False without a display.
bool x11_send_tap(GLFWwindow* window, const char* keysym, bool shift = false);

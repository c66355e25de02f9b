#pragma once
// The headless platform: an OpenGL 3.3+ core context that draws into memory (OSMesa on Mesa's
// llvmpipe), with no display and no GLFW. The context is created in one place
// (Offscreen::open) so that EGL surfaceless can replace OSMesa there when Mesa drops it.

#include <string>
#include <vector>

namespace tdbn::viewer {

class Offscreen {
  public:
    Offscreen() = default;
    Offscreen(const Offscreen&) = delete;
    Offscreen& operator=(const Offscreen&) = delete;
    ~Offscreen() { close(); }

    // Creates a core-profile context rendering into a width x height RGBA buffer and makes it
    // current on this thread; false with `error` set when OSMesa cannot.
    bool open(int width, int height, std::string& error);
    void close();
    // GL function lookup for gl_load.
    static void* proc_address(const char* name);
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    void* context_ = nullptr;
    std::vector<unsigned char> buffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace tdbn::viewer

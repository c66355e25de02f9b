#include "platform/offscreen.h"

#include <GL/osmesa.h>

namespace tdbn::viewer {

bool Offscreen::open(int width, int height, std::string& error) {
    close();
    // The default profile stops at GL 3.0; a core profile gets 3.3 and more on llvmpipe.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) {
        error = "cannot create an OSMesa OpenGL 3.3 core context (libosmesa6 installed?)";
        return false;
    }
    buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(context);
        error = "cannot make the OSMesa context current at " + std::to_string(width) + "x" +
                std::to_string(height);
        return false;
    }
    context_ = context;
    width_ = width;
    height_ = height;
    return true;
}

void Offscreen::close() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    context_ = nullptr;
    buffer_.clear();
}

void* Offscreen::proc_address(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace tdbn::viewer

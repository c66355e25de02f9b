#include "capture/png_file.h"

#include <png.h>

#include <csetjmp>
#include <new>

#include "core/atomic_file.h"

namespace tdbn::viewer {
namespace {

// libpng reports through these instead of printing: an error jumps back to encode().
void on_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void on_warning(png_structp, png_const_charp) {}

void append(png_structp png, png_bytep data, png_size_t size) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    try {
        out->append(reinterpret_cast<const char*>(data), size);
    } catch (const std::bad_alloc&) {
        png_error(png, "out of memory");
    }
}
void flush(png_structp) {}

// Everything libpng touches between setjmp and longjmp is plain C or `out`, whose content is
// discarded on failure, so no destructor is skipped.
bool encode(int width, int height, const unsigned char* rgb, std::string& out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, on_error, on_warning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_set_write_fn(png, &out, append, flush);
    // The fastest deflate level, rows unfiltered: on these frames (flat floor squares, panels)
    // no filter is both faster to encode and smaller than the Sub filter (2.2 against 2.6 ms,
    // 53 against 56 kB for a 640x480 frame with the panels).
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
        png_write_row(png, rgb + static_cast<std::size_t>(y) * width * 3);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

bool png_write_rgb(const std::string& path, int width, int height, const unsigned char* rgb,
                   std::string& error) {
    std::string bytes;
    if (!encode(width, height, rgb, bytes)) {
        error = path + ": cannot encode the image";
        return false;
    }
    if (auto st = file_write_atomic(path, bytes, true); !st) {
        error = st.error().message;
        return false;
    }
    return true;
}

}  // namespace tdbn::viewer

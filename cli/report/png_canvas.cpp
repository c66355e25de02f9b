#include "report/png_canvas.h"

#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"

namespace tdbn::report {

Canvas::Canvas(int width, int height, Rgb bg)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height * 3) {
    for (std::size_t i = 0; i < pixels_.size(); i += 3) {
        pixels_[i] = bg.r;
        pixels_[i + 1] = bg.g;
        pixels_[i + 2] = bg.b;
    }
}

void Canvas::put(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int thickness) {
    const double len = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
    const int steps = std::max(1, static_cast<int>(std::ceil(len)));
    const int lo = -(thickness - 1) / 2, hi = thickness / 2;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
        const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
        for (int dy = lo; dy <= hi; ++dy)
            for (int dx = lo; dx <= hi; ++dx) put(x + dx, y + dy, c);
    }
}

void Canvas::fill_rect(int x, int y, int w, int h, Rgb c) {
    for (int j = y; j < y + h; ++j)
        for (int i = x; i < x + w; ++i) put(i, j, c);
}

namespace {
// stb_easy_font quads (4 vertices of x, y, z, colour = 16 bytes each) for `s` at the origin.
std::vector<float> glyph_quads(const std::string& s, int& quads) {
    std::vector<char> text(s.begin(), s.end());
    text.push_back('\0');
    std::vector<float> buf(std::max<std::size_t>(s.size(), 1) * 270);
    unsigned char white[4] = {255, 255, 255, 255};
    quads = stb_easy_font_print(0, 0, text.data(), white, buf.data(),
                                static_cast<int>(buf.size() * sizeof(float)));
    return buf;
}
}  // namespace

namespace {
// Calls rect(x0, y0, x1, y1) for every glyph quad of `s` (stb_easy_font units, 1 per pixel).
template <class Rect>
void for_each_glyph_rect(const std::string& s, const Rect& rect) {
    int quads = 0;
    const std::vector<float> buf = glyph_quads(s, quads);
    for (int q = 0; q < quads; ++q) {
        const float* v = &buf[static_cast<std::size_t>(q) * 16];
        rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[8]),
             static_cast<int>(v[9]));
    }
}
}  // namespace

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale) {
    for_each_glyph_rect(s, [&](int x0, int y0, int x1, int y1) {
        fill_rect(x + x0 * scale, y + y0 * scale, (x1 - x0) * scale, (y1 - y0) * scale, c);
    });
}

void Canvas::text_vertical(int x, int y, const std::string& s, Rgb c, int scale) {
    // (gx, gy) -> (x + gy, y - gx)
    for_each_glyph_rect(s, [&](int x0, int y0, int x1, int y1) {
        fill_rect(x + y0 * scale, y - x1 * scale, (y1 - y0) * scale, (x1 - x0) * scale, c);
    });
}

int Canvas::text_width(const std::string& s, int scale) {
    std::vector<char> text(s.begin(), s.end());
    text.push_back('\0');
    return stb_easy_font_width(text.data()) * scale;
}

std::string Canvas::encode_png() const {
    std::string out;
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
        },
        &out, width_, height_, 3, pixels_.data(), width_ * 3);
    return out;
}

Status Canvas::write_png(const std::string& path) const {
    const std::string png = encode_png();
    if (png.empty()) return Error{path + ": PNG encoding failed"};
    return file_write_atomic(path, png, true);
}

}  // namespace tdbn::report

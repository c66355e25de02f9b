#pragma once
// A small RGB raster for report figures: lines, rectangles, text (stb_easy_font glyphs) and PNG
// encoding (stb_image_write from Debian's libstb).

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace tdbn::report {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
  public:
    Canvas(int width, int height, Rgb background = {255, 255, 255});

    int width() const { return width_; }
    int height() const { return height_; }
    // Line from (x0, y0) to (x1, y1) in pixels, `thickness` pixels wide.
    void line(double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
    void fill_rect(int x, int y, int w, int h, Rgb colour);
    // Text with its top-left corner at (x, y); `scale` multiplies the 7-pixel glyph height.
    void text(int x, int y, const std::string& s, Rgb colour, int scale = 2);
    // Same, rotated a quarter turn counter-clockwise (for y-axis labels), starting at the bottom.
    void text_vertical(int x, int y, const std::string& s, Rgb colour, int scale = 2);
    static int text_width(const std::string& s, int scale = 2);
    // PNG bytes of the canvas.
    std::string encode_png() const;
    // Writes the PNG atomically.
    Status write_png(const std::string& path) const;

  private:
    void put(int x, int y, Rgb c);
    int width_, height_;
    std::vector<std::uint8_t> pixels_;
};

}  // namespace tdbn::report

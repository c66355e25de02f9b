#pragma once
// PNG files from RGB pixels (libpng, fast zlib settings: rendered frames are mostly flat
// colour, and encoding is what limits frame capture). Written under a temporary name and
// renamed, so a PNG that exists is complete.

#include <string>

namespace tdbn::viewer {

// `rgb` holds width * height * 3 bytes, top row first. False with `error` naming the file.
bool png_write_rgb(const std::string& path, int width, int height, const unsigned char* rgb, std::string& error);

}  // namespace tdbn::viewer

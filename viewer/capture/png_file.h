#pragma once
// PNG files from RGB pixels (libpng, fast zlib settings: rendered frames are mostly flat
// colour, and encoding is what limits frame capture). Encoded in memory and written with
// core/atomic_file.h (temporary, fsync, rename), so a PNG that exists is complete, and libpng
// prints nothing: a failure is one message in `error`.

#include <string>

namespace tdbn::viewer {

// `rgb` holds width * height * 3 bytes, top row first. False with `error` naming the file.
bool png_write_rgb(const std::string& path, int width, int height, const unsigned char* rgb,
                   std::string& error);

}  // namespace tdbn::viewer

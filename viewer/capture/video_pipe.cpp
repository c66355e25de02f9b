#include "capture/video_pipe.h"

#include <cstdio>
#include <cstdlib>

namespace tdbn::viewer {
namespace {

// Single-quoted for the shell.
std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace

bool ffmpeg_available() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

VideoPipe::~VideoPipe() {
    if (!pipe_) return;
    pclose(pipe_);  // not closed: a run that failed leaves no video
    std::remove(temporary_.c_str());
}

bool VideoPipe::open(const std::string& path, int width, int height, double fps,
                     std::string& error) {
    path_ = path;
    temporary_ = path + ".tmp.mp4";
    width_ = width;
    height_ = height;
    char size[64];
    std::snprintf(size, sizeof size, "%dx%d -r %.6g", width, height, fps);
    // yuv420p needs even sizes: pad by one pixel where needed.
    const std::string command =
        "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::string(size) +
        " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p -movflags +faststart " +
        shell_quoted(temporary_);
    pipe_ = popen(command.c_str(), "w");
    if (!pipe_) {
        error = path + ": cannot start ffmpeg";
        return false;
    }
    return true;
}

bool VideoPipe::write(const unsigned char* rgb, std::string& error) {
    const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 3;
    if (!pipe_ || std::fwrite(rgb, 1, bytes, pipe_) != bytes) {
        error = path_ + ": ffmpeg stopped taking frames";
        return false;
    }
    return true;
}

bool VideoPipe::close(std::string& error) {
    if (!pipe_) return true;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0 || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        std::remove(temporary_.c_str());
        error = path_ + ": ffmpeg failed (exit status " + std::to_string(status) + ")";
        return false;
    }
    return true;
}

}  // namespace tdbn::viewer

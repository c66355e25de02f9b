#pragma once
// An MP4 of the rendered frames, encoded by ffmpeg when it is installed: raw RGB frames are
// piped to `ffmpeg -f rawvideo`. The video is written under a temporary name and renamed when
// ffmpeg has finished without error; a pipe destroyed without close() leaves no video.

#include <cstdio>
#include <string>

namespace tdbn::viewer {

// True when an `ffmpeg` executable is on PATH.
bool ffmpeg_available();

class VideoPipe {
  public:
    VideoPipe() = default;
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;
    ~VideoPipe();

    bool open(const std::string& path, int width, int height, double fps, std::string& error);
    // One frame: width * height * 3 bytes, top row first.
    bool write(const unsigned char* rgb, std::string& error);
    // Finishes the video; false (and no file left) when ffmpeg failed.
    bool close(std::string& error);
    bool is_open() const { return pipe_ != nullptr; }

  private:
    std::FILE* pipe_ = nullptr;
    std::string path_, temporary_;
    int width_ = 0, height_ = 0;
};

}  // namespace tdbn::viewer

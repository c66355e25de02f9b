#pragma once
// The viewer's record of its displayed frames: a row per frame while a frame count is set (the
// frame, the step, the command's weight of gait 1, the first character's heading and ankle
// flexions) for --frame-log, and the updates' timing for --benchmark's JSON.

#include <array>
#include <string>
#include <vector>

#include "app/frame_stages.h"
#include "mocap/skeleton.h"

namespace tdbn::viewer {

class FrameLog {
  public:
    // Logs `skeleton`'s channels (the first character's), with room for `frames` rows.
    void start(const Skeleton& skeleton, int frames);
    // A frame of `dt` seconds begins; the wall time counts from the second frame.
    void begin_frame(double dt) {
        if (frames_ > 0) wall_seconds_ += dt;
    }
    // This frame's row: the step taken, the command's weight of gait 1, the character's frame.
    void record(int step, double command, const std::vector<double>& frame);
    // This frame ends; its update took `update_seconds`.
    void end_frame(double update_seconds) {
        ++frames_;
        update_seconds_ += update_seconds;
    }
    // Frames ended so far.
    int frames() const { return frames_; }
    // The rows as CSV at `path`, written whole or not at all; false with `error` set.
    bool write_csv(const std::string& path, std::string& error) const;
    // The benchmark JSON on stdout: frames, characters shown, image size, mean update time and
    // frame rate, the model's step time (microseconds), and `stages`.
    void print_benchmark(int characters, int width, int height, double step_us,
                         const FrameStages& stages) const;

  private:
    std::vector<std::array<double, 6>> rows_;  // frame, step, command, root.RY, lfoot.RX, rfoot.RX
    std::array<int, 3> channels_{};            // the heading's and the ankles' (-1: none)
    int frames_ = 0;
    double update_seconds_ = 0, wall_seconds_ = 0;
};

}  // namespace tdbn::viewer

#include "app/frame_log.h"

#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "mocap/rig.h"

namespace tdbn::viewer {

void FrameLog::start(const Skeleton& s, int frames) {
    channels_ = {rig_heading_channel(s), rig_flexion_channel(s, s.rig().joint(Role::kLeftAnkle)),
                 rig_flexion_channel(s, s.rig().joint(Role::kRightAnkle))};
    if (frames > 0) rows_.reserve(static_cast<std::size_t>(frames));
}

void FrameLog::record(int step, double command, const std::vector<double>& f) {
    const auto channel = [&](int k) {
        return channels_[static_cast<std::size_t>(k)] >= 0
                   ? f[static_cast<std::size_t>(channels_[static_cast<std::size_t>(k)])]
                   : 0.0;
    };
    rows_.push_back({static_cast<double>(frames_), static_cast<double>(step), command, channel(0),
                     channel(1), channel(2)});
}

bool FrameLog::write_csv(const std::string& path, std::string& error) const {
    std::ostringstream out;
    out << "frame,step,command,root.RY,lfoot.RX,rfoot.RX\n";
    for (const auto& r : rows_)
        out << r[0] << ',' << r[1] << ',' << r[2] << ',' << r[3] << ',' << r[4] << ',' << r[5]
            << '\n';
    // Checked against --force at start (viewer/main.cpp).
    if (auto st = file_write_atomic(path, out.str(), true); !st) {
        error = st.error().message;
        return false;
    }
    return true;
}

void FrameLog::print_benchmark(int characters, int w, int h, double step_us,
                               const FrameStages& stages) const {
    std::printf(
        "{\n  \"benchmark\": \"viewer\",\n  \"frames\": %d,\n  \"characters\": %d,\n  "
        "\"size\": \"%dx%d\",\n"
        "  \"mean_update_ms\": %.3f,\n  \"mean_fps\": %.1f,\n  \"model_step_us\": %.2f",
        frames_, characters, w, h, frames_ ? update_seconds_ / frames_ * 1000.0 : 0.0,
        wall_seconds_ > 0 ? (frames_ - 1) / wall_seconds_ : 0.0, step_us);
    stages.print_json(stdout, "  ");
    std::printf("\n}\n");
}

}  // namespace tdbn::viewer

#include "app/recorder.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "mocap/amc_io.h"
#include "mocap/bvh_io.h"
#include "mocap/motion_convert.h"
#include "synthesis/motion_csv.h"

namespace tdbn::viewer {
namespace {

// A label as a file name: letters, digits, '-' and '_' kept, anything else '_'.
std::string file_stem(const std::string& label) {
    std::string stem = label;
    for (char& ch : stem)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
    return stem;
}

}  // namespace

Result<std::string> export_recorded(const std::vector<const Character*>& characters, const std::string& dir, const ExportFormats& f) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::string written;
    int steps = 0;
    for (const Character* c : characters) {
        std::vector<GaitCommand> commands;
        const Motion motion = c->recorded(commands);
        steps = motion.frame_count();
        const std::string stem = file_stem(c->label()), base = dir + "/" + stem;
        const Skeleton& skeleton = c->model().skeleton;
        Status st = Ok{};
        if (f.bvh) {
            const BvhData bvh = bvh_from_acclaim(skeleton, motion, 0.01);
            st = bvh_write(base + ".bvh", bvh.skeleton, bvh.motion, true);
        }
        if (st && f.amc) st = amc_write(base + ".amc", skeleton, motion, true);
        if (st && f.csv) st = file_write_atomic(base + ".csv", motion_csv_format(skeleton, motion, c->model().gaits, commands), true);
        if (!st) return st.error();
        written += (written.empty() ? "" : ", ") + stem;
    }
    return "exported " + std::to_string(steps) + " steps of " + written + " to " + dir;
}

Result<std::string> FrameRecorder::set_recording(bool on, const std::string& dir) {
    if (on == recording()) return std::string();
    if (on) {
        sequence_ = std::make_unique<PngSequence>();
        dir_ = dir;
        frames_ = width_ = height_ = 0;
        return std::string();
    }
    std::string error;
    const bool ok = sequence_->close(error);
    sequence_.reset();
    if (!ok) return Error{error};
    return std::to_string(frames_) + " frames written to " + dir_ + "/frames";
}

std::string FrameRecorder::open(int width, int height) {
    std::string error;
    if (!sequence_->open(dir_ + "/frames", "frame", width, height, 1, error)) {
        sequence_.reset();
        return error;
    }
    width_ = width;
    height_ = height;
    return "";
}

}  // namespace tdbn::viewer

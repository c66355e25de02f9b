#include "app/recorder.h"

#include <algorithm>
#include <cstdio>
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

Result<std::string> numbered_path(const std::string& dir, const std::string& prefix,
                                  const std::string& suffix) {
    namespace fs = std::filesystem;
    if (dir.empty()) return Error{"no export folder given"};
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        return Error{dir + " is a file, not a folder"};
    fs::create_directories(dir, ec);
    if (ec) return Error{dir + ": cannot create the folder (" + ec.message() + ")"};
    for (int n = 1; n <= 9999; ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "%03d", n);
        const std::string path = dir + "/" + prefix + name + suffix;
        if (!fs::exists(path, ec)) return path;
    }
    return Error{dir + ": no free number left for " + prefix + "NNN" + suffix};
}

Result<std::string> export_recorded(const std::vector<const Character*>& characters,
                                    const std::string& export_dir, const ExportFormats& f) {
    if (!f.bvh && !f.amc && !f.csv) return Error{"nothing to export: tick BVH, AMC or CSV"};
    auto folder = numbered_path(export_dir, "export-", "");
    if (!folder) return folder.error();
    const std::string dir = folder.value();
    std::error_code ec;
    if (!std::filesystem::create_directory(dir, ec))
        return Error{dir + ": cannot create the folder" + (ec ? " (" + ec.message() + ")" : "")};
    std::string written;
    std::vector<std::string> stems;
    int steps = 0;
    FileTransaction files;  // every file, or none when one cannot be written
    for (const Character* c : characters) {
        std::vector<GaitCommand> commands;
        const Motion motion = c->recorded(commands);
        steps = motion.frame_count();
        // Two characters with the same label get distinct files.
        std::string stem = file_stem(c->label());
        for (int k = 2; std::find(stems.begin(), stems.end(), stem) != stems.end(); ++k)
            stem = file_stem(c->label()) + "_" + std::to_string(k);
        stems.push_back(stem);
        const std::string base = dir + "/" + stem;
        const Skeleton& skeleton = c->model().skeleton;
        Status st = Ok{};
        if (f.bvh) {
            auto text = motion_bvh_text(skeleton, motion);
            st = text ? files.add(base + ".bvh", text.value())
                      : Status(Error{base + ".bvh: " + text.error().message});
        }
        if (st && f.amc) {
            auto text = motion_amc_text(skeleton, motion);
            st = text ? files.add(base + ".amc", text.value())
                      : Status(Error{base + ".amc: " + text.error().message});
        }
        if (st && f.csv)
            st = files.add(base + ".csv",
                           motion_csv_format(skeleton, motion, c->model().gaits, commands));
        if (!st) {
            std::filesystem::remove(dir, ec);
            return Error{st.error().message + " (nothing exported)"};
        }
        written += (written.empty() ? "" : ", ") + stem;
    }
    if (auto st = files.commit(); !st) {
        std::filesystem::remove(dir, ec);
        return Error{st.error().message + " (nothing exported)"};
    }
    return "exported " + std::to_string(steps) + " steps of " + written + " to " + dir;
}

Result<std::string> FrameRecorder::set_recording(bool on, const std::string& dir) {
    if (on == recording()) return std::string();
    if (on) {
        auto folder = numbered_path(dir, "frames-", "");
        if (!folder) return folder.error();
        sequence_ = std::make_unique<PngSequence>();
        dir_ = folder.value();
        frames_ = width_ = height_ = 0;
        return std::string();
    }
    std::string error;
    const bool ok = sequence_->close(error);
    sequence_.reset();
    if (!ok) return Error{error};
    return std::to_string(frames_) + " frames written to " + dir_;
}

std::string FrameRecorder::open(int width, int height) {
    std::string error;
    if (!sequence_->open(dir_, "frame", width, height, 1, error)) {
        sequence_.reset();
        return error;
    }
    width_ = width;
    height_ = height;
    return "";
}

}  // namespace tdbn::viewer

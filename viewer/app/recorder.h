#pragma once
// What the viewer writes into its export folder: the recorded motion of the shown characters
// (BVH, AMC, CSV), PNG frames while recording is on, and screenshots. Nothing is overwritten:
// each export and each recording gets a new numbered folder (export-001, frames-001, ...), each
// screenshot a new numbered file. Every file is written under a temporary name and renamed;
// errors come back as messages, the viewer carries on.

#include <memory>
#include <string>
#include <vector>

#include "app/character.h"
#include "capture/png_sequence.h"

namespace tdbn::viewer {

struct ExportFormats {
    bool bvh = true, amc = false, csv = true;
};

// The first `dir`/<prefix>NNN<suffix> (NNN = 001, 002, ...) that does not exist, `dir` created
// when missing. An error when `dir` is a file or cannot be created.
Result<std::string> numbered_path(const std::string& dir, const std::string& prefix,
                                  const std::string& suffix);

// Writes each character's recorded steps into a new folder `dir`/export-NNN as
// <label>.bvh/.amc/.csv. Returns the notice for the panel, or an error.
Result<std::string> export_recorded(const std::vector<const Character*>& characters,
                                    const std::string& dir, const ExportFormats& formats);

// PNG frames of the window while recording is on (a sequence per recording, in a new folder
// dir/frames-NNN).
class FrameRecorder {
  public:
    // Starts or stops; stopping waits for the frames in flight. Returns a notice, or an error.
    Result<std::string> set_recording(bool on, const std::string& dir);
    bool recording() const { return sequence_ != nullptr; }
    // After a frame is drawn: reads the framebuffer into the sequence (no allocation once open).
    // Returns an error or a notice to show when something stopped the recording, else "".
    template <class ReadPixels>
    std::string capture(int width, int height, const ReadPixels& read_pixels);
    int frames() const { return frames_; }

  private:
    std::string open(int width, int height);
    std::unique_ptr<PngSequence> sequence_;
    std::string dir_;
    int width_ = 0, height_ = 0, frames_ = 0;
};

template <class ReadPixels>
std::string FrameRecorder::capture(int width, int height, const ReadPixels& read_pixels) {
    if (!sequence_) return "";
    if (width_ == 0)
        if (std::string error = open(width, height); !error.empty()) return error;
    if (width != width_ || height != height_) return "recording stopped: the window changed size";
    auto& rgb = sequence_->acquire();
    read_pixels(width, height, rgb);
    sequence_->submit(frames_++);
    return "";
}

}  // namespace tdbn::viewer

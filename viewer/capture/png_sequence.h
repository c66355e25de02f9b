#pragma once
// Writes numbered PNG frames (DIR/PREFIX_00042.png) on worker threads, so that the render loop
// only reads pixels into a buffer handed out here. Buffers are allocated once at open; each
// file is written under a temporary name and renamed, so a file that exists is complete.

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tdbn::viewer {

class PngSequence {
  public:
    PngSequence() = default;
    PngSequence(const PngSequence&) = delete;
    PngSequence& operator=(const PngSequence&) = delete;
    ~PngSequence();

    // Creates `dir` if needed; `threads` encoders (at least 1), `buffers` frames in flight. With
    // `overwrite` false, a folder that already holds PREFIX_NNNNN.png frames is an error.
    bool open(const std::string& dir, const std::string& prefix, int width, int height, int threads,
              std::string& error, bool overwrite = true);
    // An RGB buffer (width * height * 3 bytes, top row first) to fill for the next frame; waits
    // while every buffer is queued. Give it back with submit.
    std::vector<unsigned char>& acquire();
    // Queues the buffer from the last acquire as frame `index`.
    void submit(int index);
    // Waits for every queued frame; false with the first error (a file that could not be written).
    // After an error the frames still queued are dropped, not written.
    bool close(std::string& error);
    // True once a frame could not be written (the caller may stop rendering).
    bool failed();
    int written() const { return written_; }
    std::string path(int index) const;

  private:
    void work();

    struct Slot {
        std::vector<unsigned char> rgb;
        int index = -1;  // -1 free, -2 being filled, else queued or being written
    };
    std::string dir_, prefix_;
    int width_ = 0, height_ = 0;
    std::vector<Slot> slots_;
    std::vector<int> queue_;  // slot numbers in submission order (a ring of slots_.size())
    std::size_t head_ = 0, tail_ = 0;
    int filling_ = -1;
    bool stopping_ = false;
    int written_ = 0;
    std::string error_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::thread> workers_;
};

}  // namespace tdbn::viewer

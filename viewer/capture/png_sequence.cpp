#include "capture/png_sequence.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "capture/png_file.h"

namespace tdbn::viewer {

PngSequence::~PngSequence() {
    std::string ignored;
    close(ignored);
}

namespace {

// True when `dir` holds a file called PREFIX_<digits>.png.
bool holds_frames(const std::string& dir, const std::string& prefix) {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > prefix.size() + 5 &&
            name.compare(0, prefix.size() + 1, prefix + "_") == 0 && name.ends_with(".png") &&
            std::all_of(name.begin() + static_cast<long>(prefix.size()) + 1, name.end() - 4,
                        [](char c) { return c >= '0' && c <= '9'; }))
            return true;
    }
    return false;
}

}  // namespace

bool PngSequence::open(const std::string& dir, const std::string& prefix, int width, int height,
                       int threads, std::string& error, bool overwrite) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        error =
            dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : std::string());
        return false;
    }
    if (!overwrite && holds_frames(dir, prefix)) {
        error = dir + ": already holds " + prefix + "_*.png frames (use --force to overwrite)";
        return false;
    }
    dir_ = dir;
    prefix_ = prefix;
    width_ = width;
    height_ = height;
    threads = std::max(threads, 1);
    slots_.resize(static_cast<std::size_t>(threads) * 2 + 1);
    for (auto& s : slots_) s.rgb.assign(static_cast<std::size_t>(width) * height * 3, 0);
    queue_.assign(slots_.size(), -1);
    head_ = tail_ = 0;
    stopping_ = false;
    for (int t = 0; t < threads; ++t) workers_.emplace_back([this] { work(); });
    return true;
}

std::string PngSequence::path(int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "_%05d.png", index);
    return dir_ + "/" + prefix_ + name;
}

std::vector<unsigned char>& PngSequence::acquire() {
    std::unique_lock lock(mutex_);
    for (;;) {
        for (std::size_t i = 0; i < slots_.size(); ++i)
            if (slots_[i].index == -1) {
                slots_[i].index = -2;
                filling_ = static_cast<int>(i);
                return slots_[i].rgb;
            }
        changed_.wait(lock);
    }
}

void PngSequence::submit(int index) {
    {
        std::lock_guard lock(mutex_);
        slots_[static_cast<std::size_t>(filling_)].index = index;
        queue_[tail_ % queue_.size()] = filling_;
        ++tail_;
        filling_ = -1;
    }
    changed_.notify_all();
}

void PngSequence::work() {
    for (;;) {
        int slot = -1;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return head_ < tail_ || stopping_; });
            if (head_ == tail_) return;
            slot = queue_[head_ % queue_.size()];
            ++head_;
        }
        Slot& s = slots_[static_cast<std::size_t>(slot)];
        std::string error;
        bool skip = false;
        {
            std::lock_guard lock(mutex_);
            skip = !error_.empty();
        }
        const bool ok = skip || png_write_rgb(path(s.index), width_, height_, s.rgb.data(), error);
        {
            std::lock_guard lock(mutex_);
            if (!ok) {
                if (error_.empty()) error_ = error;
            } else if (!skip) {
                ++written_;
            }
            s.index = -1;
        }
        changed_.notify_all();
    }
}

bool PngSequence::failed() {
    std::lock_guard lock(mutex_);
    return !error_.empty();
}

bool PngSequence::close(std::string& error) {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    for (auto& w : workers_) w.join();
    workers_.clear();
    if (!error_.empty()) {
        error = error_;
        return false;
    }
    return true;
}

}  // namespace tdbn::viewer

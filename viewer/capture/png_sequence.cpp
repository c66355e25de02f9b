#include "capture/png_sequence.h"

#include <cstdio>
#include <filesystem>

#include "capture/png_file.h"

namespace tdbn::viewer {

PngSequence::~PngSequence() {
    std::string ignored;
    close(ignored);
}

bool PngSequence::open(const std::string& dir, const std::string& prefix, int width, int height, int threads, std::string& error) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        error = dir + ": cannot create the output folder";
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
        const bool ok = png_write_rgb(path(s.index), width_, height_, s.rgb.data(), error);
        {
            std::lock_guard lock(mutex_);
            if (!ok) {
                if (error_.empty()) error_ = error;
            } else {
                ++written_;
            }
            s.index = -1;
        }
        changed_.notify_all();
    }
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

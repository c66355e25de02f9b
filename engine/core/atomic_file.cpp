#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace tdbn {
namespace {

namespace fs = std::filesystem;

std::string why() { return std::strerror(errno); }

fs::path folder_of(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// Removes "<name>.tmp-<pid>" files beside `path` whose process no longer exists. A live process
// (or one of another user: kill answers EPERM) keeps its temporary.
void remove_stale_temporaries(const std::string& path) {
    const std::string prefix = fs::path(path).filename().string() + ".tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(folder_of(path), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.size() > 9 ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        const pid_t pid = static_cast<pid_t>(std::stol(digits));
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(pid, 0) != 0 && errno == ESRCH) {
            std::error_code ignored;
            fs::remove(it->path(), ignored);
        }
    }
}

Status write_all(int fd, std::string_view bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Error{n < 0 ? why() : "nothing written"};
        done += static_cast<std::size_t>(n);
    }
    return Ok{};
}

// Syncs a folder, so that a rename inside it survives a crash. Best effort: some file systems
// cannot sync folders.
void sync_folder(const fs::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

std::string temporary_path(const std::string& path) {
    return path + ".tmp-" + std::to_string(::getpid());
}

namespace {

// What a file of mode `m` is, for messages: "a folder", "a FIFO", ...
std::string kind_of(mode_t m) {
    if (S_ISDIR(m)) return "a folder";
    if (S_ISREG(m)) return "a regular file";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISSOCK(m)) return "a socket";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    return "not a regular file";
}

// Ok when `path` is absent, or a regular file (itself or through symbolic links) and
// `overwrite` is true.
Status target_allowed(const std::string& path, bool overwrite) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return Ok{};
        return Error{path + ": cannot be examined: " + why()};
    }
    if (S_ISLNK(st.st_mode) && ::stat(path.c_str(), &st) != 0)
        return Error{path + ": is a symbolic link to nothing (refused as an output)"};
    if (S_ISDIR(st.st_mode)) return Error{path + ": is a folder, not a file"};
    if (!S_ISREG(st.st_mode))
        return Error{path + ": is " + kind_of(st.st_mode) +
                     ", not a regular file (refused as an output, with or without --force)"};
    if (!overwrite) return Error{path + ": already exists (use --force to overwrite)"};
    return Ok{};
}

// Ok when `dir` is a writable folder; errors name `path`, the output in it.
Status folder_writable(const fs::path& dir, const std::string& path) {
    struct stat d {};
    if (::stat(dir.c_str(), &d) != 0)
        return Error{path + ": the folder " + dir.string() +
                     (errno == ENOENT ? " does not exist" : " cannot be examined: " + why())};
    if (!S_ISDIR(d.st_mode)) return Error{path + ": " + dir.string() + " is not a folder"};
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        return Error{path + ": the folder " + dir.string() + " is not writable: " + why()};
    return Ok{};
}

// True when `name` is "<prefix>_<digits>.png".
bool is_frame_name(const std::string& name, const std::string& prefix) {
    return name.size() > prefix.size() + 5 &&
           name.compare(0, prefix.size() + 1, prefix + "_") == 0 && name.ends_with(".png") &&
           std::all_of(name.begin() + static_cast<long>(prefix.size()) + 1, name.end() - 4,
                       [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

Status output_allowed(const std::string& path, bool overwrite) {
    if (path.empty()) return Error{"an output path is empty"};
    if (auto st = folder_writable(folder_of(path), path); !st) return st;
    return target_allowed(path, overwrite);
}

Status outputs_allowed(const std::vector<std::string>& paths, bool overwrite) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (paths[i].empty()) continue;
        if (auto st = output_allowed(paths[i], overwrite); !st) return st;
        for (std::size_t k = 0; k < i; ++k) {
            std::error_code ec;
            if (paths[k] == paths[i] || fs::equivalent(paths[k], paths[i], ec))
                return Error{paths[i] + ": given twice as an output"};
        }
    }
    return Ok{};
}

Status output_folder_allowed(const std::string& dir) {
    if (dir.empty()) return Error{"an output folder is empty"};
    fs::path p = fs::path(dir);
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode))
            return Error{dir + ": is " + kind_of(st.st_mode) + ", not a folder"};
        if (::access(p.c_str(), W_OK | X_OK) != 0)
            return Error{dir + ": the folder is not writable: " + why()};
        return Ok{};
    }
    // The nearest folder above that exists must let `dir` be created.
    for (p = p.parent_path(); !p.empty(); p = p.parent_path()) {
        if (::stat(p.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                return Error{dir + ": " + p.string() + " is " + kind_of(st.st_mode) +
                             ", not a folder"};
            if (::access(p.c_str(), W_OK | X_OK) != 0)
                return Error{dir + ": cannot be created in " + p.string() + ": " + why()};
            return Ok{};
        }
        if (p == p.root_path()) break;
    }
    if (::access(".", W_OK | X_OK) != 0) return Error{dir + ": cannot be created here: " + why()};
    return Ok{};
}

FrameFolder::~FrameFolder() { discard(); }

void FrameFolder::discard() {
    if (staging_.empty()) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
    staging_.clear();
}

bool FrameFolder::owned(const std::string& name) const {
    return is_frame_name(name, prefix_) ||
           std::find(also_.begin(), also_.end(), name) != also_.end();
}

Status FrameFolder::open(const std::string& dir, const std::string& prefix,
                         const std::vector<std::string>& also, bool overwrite) {
    discard();
    if (auto st = output_folder_allowed(dir); !st) return st;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        return Error{dir + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : std::string())};
    dir_ = dir;
    prefix_ = prefix;
    also_ = also;
    const std::string stage_prefix = "." + prefix + ".tmp-";
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (owned(name)) {
            const std::string path = (fs::path(dir) / name).string();
            if (auto st = target_allowed(path, overwrite); !st)
                return Error{st.error().message.find("already exists") != std::string::npos
                                 ? dir + ": already holds " + name +
                                       " from an earlier run (use --force to overwrite)"
                                 : st.error().message};
        } else if (name.compare(0, stage_prefix.size(), stage_prefix) == 0) {
            // The staging folder of a process that no longer runs.
            const std::string digits = name.substr(stage_prefix.size());
            if (digits.empty() || digits.size() > 9 ||
                !std::all_of(digits.begin(), digits.end(),
                             [](char c) { return c >= '0' && c <= '9'; }))
                continue;
            if (::kill(static_cast<pid_t>(std::stol(digits)), 0) != 0 && errno == ESRCH) {
                std::error_code ignored;
                fs::remove_all(it->path(), ignored);
            }
        }
    }
    staging_ = (fs::path(dir) / (stage_prefix + std::to_string(::getpid()))).string();
    fs::remove_all(staging_, ec);
    if (!fs::create_directory(staging_, ec) || ec) {
        const std::string cause = ec ? ec.message() : "it exists";
        staging_.clear();
        return Error{dir + ": cannot create a staging folder in it: " + cause};
    }
    return Ok{};
}

Status FrameFolder::commit() {
    if (staging_.empty()) return Error{"no frame folder is open"};
    std::error_code ec;
    std::vector<std::string> staged;
    for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
        staged.push_back(it->path().filename().string());
    if (ec) return Error{staging_ + ": cannot be read: " + ec.message()};
    for (const std::string& name : staged) {
        const std::string to = (fs::path(dir_) / name).string();
        if (std::rename((fs::path(staging_) / name).c_str(), to.c_str()) != 0)
            return Error{to + ": cannot move the new file into place: " + why()};
    }
    // The earlier run's frames and files that this run did not write.
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code kind;
        if (owned(name) && it->is_regular_file(kind) &&
            std::find(staged.begin(), staged.end(), name) == staged.end()) {
            std::error_code ignored;
            fs::remove(it->path(), ignored);
        }
    }
    discard();
    sync_folder(dir_);
    return Ok{};
}

FileTransaction::~FileTransaction() { discard(); }

void FileTransaction::discard() {
    for (const auto& f : files_) ::unlink(f.first.c_str());
    files_.clear();
}

Status FileTransaction::add(const std::string& path, std::string_view bytes) {
    if (auto st = output_allowed(path, overwrite_); !st) return st;
    for (const auto& f : files_)
        if (f.second == path) return Error{path + ": given twice as an output"};
    remove_stale_temporaries(path);
    const std::string tmp = temporary_path(path);
    ::unlink(tmp.c_str());  // ours: no other live process has this pid
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return Error{path + ": cannot open for writing: " + why()};
    Status written = write_all(fd, bytes);
    if (written && ::fsync(fd) != 0) written = Error{why()};
    if (::close(fd) != 0 && written) written = Error{why()};
    if (!written) {
        ::unlink(tmp.c_str());
        return Error{path + ": write failed: " + written.error().message};
    }
    files_.emplace_back(tmp, path);
    return Ok{};
}

Status FileTransaction::commit() {
    std::vector<fs::path> folders;
    for (std::size_t i = 0; i < files_.size(); ++i) {
        const auto& [tmp, path] = files_[i];
        Status allowed = target_allowed(path, true);
        if (!allowed || std::rename(tmp.c_str(), path.c_str()) != 0) {
            const std::string cause =
                allowed ? path + ": cannot rename the temporary file into place: " + why()
                        : allowed.error().message;
            for (std::size_t k = i; k < files_.size(); ++k) ::unlink(files_[k].first.c_str());
            files_.clear();
            return Error{cause};
        }
        const fs::path dir = folder_of(path);
        if (std::find(folders.begin(), folders.end(), dir) == folders.end()) folders.push_back(dir);
    }
    files_.clear();
    for (const fs::path& dir : folders) sync_folder(dir);
    return Ok{};
}

Status file_write_atomic(const std::string& path, std::string_view bytes, bool overwrite) {
    FileTransaction files(overwrite);
    if (auto st = files.add(path, bytes); !st) return st;
    return files.commit();
}

}  // namespace tdbn

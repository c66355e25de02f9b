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

Status output_allowed(const std::string& path, bool overwrite) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return Ok{};
    if (S_ISDIR(st.st_mode)) return Error{path + ": is a folder, not a file"};
    if (!overwrite) return Error{path + ": already exists (use --force to overwrite)"};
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
        if (std::rename(tmp.c_str(), path.c_str()) != 0) {
            const std::string cause = why();
            for (std::size_t k = i; k < files_.size(); ++k) ::unlink(files_[k].first.c_str());
            files_.clear();
            return Error{path + ": cannot rename the temporary file into place: " + cause};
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

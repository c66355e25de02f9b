#pragma once
// Writing output files so that a failure never leaves a half-written file behind, and a command
// with several outputs writes all of them or none: each file's content goes to
// "<path>.tmp-<pid>", is flushed to the disk (fsync), and only when every file of the set is
// complete are they renamed into place. Temporaries that a killed process left behind (the pid
// in their name is no longer running) are removed when the same path is written again.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/result.h"

namespace tdbn {

// A set of output files that appear together. Not copyable; the destructor removes the
// temporaries of a set that was not committed.
class FileTransaction {
  public:
    // With `overwrite` false, a path that already exists is an error.
    explicit FileTransaction(bool overwrite = true) : overwrite_(overwrite) {}
    FileTransaction(const FileTransaction&) = delete;
    FileTransaction& operator=(const FileTransaction&) = delete;
    ~FileTransaction();

    // Writes `bytes` to the temporary of `path` and syncs it. Errors name `path` and the cause.
    Status add(const std::string& path, std::string_view bytes);
    // Renames every temporary over its path (in the order added), then syncs the folders. A
    // failed rename removes the temporaries not yet renamed; the files renamed before it stay.
    Status commit();

  private:
    void discard();

    bool overwrite_;
    std::vector<std::pair<std::string, std::string>> files_;  // temporary, final path
};

// Writes `bytes` to `path` atomically (a FileTransaction of one file).
Status file_write_atomic(const std::string& path, std::string_view bytes, bool overwrite = true);

// An Error "path: already exists (use --force to overwrite)" when `path` exists and `overwrite`
// is false, or "path: is a folder" when it is a folder: for checks before long work.
Status output_allowed(const std::string& path, bool overwrite);

// The temporary name used for `path` by this process.
std::string temporary_path(const std::string& path);

}  // namespace tdbn

#pragma once
// Writing output files so that a failure never leaves a half-written file behind, and a command
// with several outputs writes all of them or none: each file's content goes to
// "<path>.tmp-<pid>", is flushed to the disk (fsync), and only when every file of the set is
// complete are they renamed into place. Temporaries that a killed process left behind (the pid
// in their name is no longer running) are removed when the same path is written again.
//
// The output rules, the same for every command of tdbn and tdbn-viewer:
// - An output is a regular file. Whatever else is at the path (a folder, a FIFO, a socket, a
//   device, a symbolic link to any of these) is refused, with or without --force, naming it.
// - Without --force an existing output is refused; --force replaces a regular file only.
// - Every output path and its folder (which must exist and be writable) are checked before the
//   work starts (output_allowed, outputs_allowed), so a mistake costs no training or rendering.
// - The outputs of one command appear together or not at all (FileTransaction); a folder of
//   numbered frames is replaced as a whole, leaving no frame of an earlier run (FrameFolder).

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

// Ok when `path` may be written under the output rules: its folder exists, is a folder and is
// writable; `path` is absent, or a regular file and `overwrite` is true. Errors name the path and
// what is there ("is a FIFO, not a regular file", "already exists (use --force to overwrite)").
Status output_allowed(const std::string& path, bool overwrite);

// output_allowed for each non-empty path, and no path given twice: for checks before long work.
Status outputs_allowed(const std::vector<std::string>& paths, bool overwrite);

// Ok when `dir` may be created or written into: it is a folder, or it does not exist and the
// nearest folder above it that exists is writable. Errors name `dir`.
Status output_folder_allowed(const std::string& dir);

// A folder of numbered frames PREFIX_NNNNN.png (with `also`, other files such as a video) that a
// run replaces as a whole: the files are written into a staging folder inside it, and commit
// removes the frames and `also` files of earlier runs before moving the new ones in. A run that
// fails before commit leaves the folder as it was. Not copyable; the destructor removes the
// staging folder of a run not committed.
class FrameFolder {
  public:
    FrameFolder() = default;
    FrameFolder(const FrameFolder&) = delete;
    FrameFolder& operator=(const FrameFolder&) = delete;
    ~FrameFolder();

    // Checks and creates `dir` and the staging folder. Without `overwrite`, a folder that holds
    // PREFIX_NNNNN.png frames or one of `also` is an error naming it.
    Status open(const std::string& dir, const std::string& prefix,
                const std::vector<std::string>& also, bool overwrite);
    // Where the run writes its files (a folder inside `dir`).
    const std::string& staging() const { return staging_; }
    // Replaces the earlier run's frames and `also` files by the staged files.
    Status commit();

  private:
    void discard();
    bool owned(const std::string& name) const;

    std::string dir_, prefix_, staging_;
    std::vector<std::string> also_;
};

// The temporary name used for `path` by this process.
std::string temporary_path(const std::string& path);

}  // namespace tdbn

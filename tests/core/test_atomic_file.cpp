// The output rules (core/atomic_file.h): regular files only, --force replaces a regular file and
// nothing else, folders checked before the work, frame folders replaced as a whole; files written
// whole or not at all, together or not at all, and the temporaries of killed processes.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/text_scanner.h"
#include "support/scratch_dir.h"

using namespace tdbn;
using tdbn::test::contains;
using tdbn::test::ScratchDir;
using tdbn::test::write_text;
namespace fs = std::filesystem;

namespace {

using Scratch = tdbn::test::RulesScratch;

// A pid that no process has: a child that has exited and been reaped.
pid_t dead_pid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return pid;
}

}  // namespace

TEST_CASE("an output that is not a regular file is refused with and without overwrite") {
    Scratch dir;
    const std::string fifo = dir.path + "/pipe", link = dir.path + "/link";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    fs::create_symlink(fifo, link);
    std::vector<std::string> targets{fifo, link, dir.path + "/sub"};
    fs::create_directory(dir.path + "/sub");
    // A device node only in our own folder, and only when we may make one.
    const std::string dev = dir.path + "/null";
    if (::geteuid() == 0 && ::mknod(dev.c_str(), S_IFCHR | 0600, makedev(1, 3)) == 0)
        targets.push_back(dev);
    else
        MESSAGE("mknod is not permitted here: the device-node case is skipped");
    for (const std::string& t : targets)
        for (bool overwrite : {false, true}) {
            auto st = output_allowed(t, overwrite);
            REQUIRE(!st.ok());
            CHECK(contains(st.error().message, t + ": is a"));
            CHECK(!file_write_atomic(t, "x", overwrite).ok());
            FileTransaction files(overwrite);
            CHECK(!files.add(t, "x").ok());
        }
    struct stat st {};
    REQUIRE(::lstat(fifo.c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    REQUIRE(::lstat(link.c_str(), &st) == 0);
    CHECK(S_ISLNK(st.st_mode));
    if (fs::exists(dev)) {
        REQUIRE(::lstat(dev.c_str(), &st) == 0);
        CHECK(S_ISCHR(st.st_mode));
    }
    // A regular file: only with overwrite; through a symbolic link too.
    const std::string file = dir.path + "/file";
    write_text(file, "old");
    fs::create_symlink(file, dir.path + "/to_file");
    CHECK(!output_allowed(file, false).ok());
    CHECK(output_allowed(file, true).ok());
    CHECK(output_allowed(dir.path + "/to_file", true).ok());
    CHECK(output_allowed(dir.path + "/absent", false).ok());
}

TEST_CASE("an output's folder is checked: missing, or not a folder") {
    Scratch dir;
    auto missing = output_allowed(dir.path + "/none/x.csv", true);
    REQUIRE(!missing.ok());
    CHECK(contains(missing.error().message, "the folder " + dir.path + "/none does not exist"));
    write_text(dir.path + "/file", "x");
    auto not_folder = output_allowed(dir.path + "/file/x.csv", true);
    REQUIRE(!not_folder.ok());
    CHECK(contains(not_folder.error().message, "is not a folder"));
    CHECK(output_folder_allowed(dir.path + "/a/b/c").ok());
    CHECK(!output_folder_allowed(dir.path + "/file").ok());
    CHECK(!output_folder_allowed(dir.path + "/file/below").ok());
    auto twice = outputs_allowed({dir.path + "/a.csv", "", dir.path + "/a.csv"}, true);
    REQUIRE(!twice.ok());
    CHECK(contains(twice.error().message, "given twice"));
    CHECK(outputs_allowed({dir.path + "/a.csv", "", dir.path + "/b.csv"}, false).ok());
}

TEST_CASE("a frame folder is replaced as a whole, or left as it was") {
    Scratch dir;
    const std::string frames = dir.path + "/frames";
    const auto stage = [&](FrameFolder& f, int n) {
        for (int i = 0; i < n; ++i)
            write_text(f.staging() + "/frame_0000" + std::to_string(i) + ".png", std::to_string(n));
    };
    const auto count = [&] {
        int n = 0;
        for (const auto& e : fs::directory_iterator(frames)) n += e.path().extension() == ".png";
        return n;
    };
    {
        FrameFolder f;
        REQUIRE(f.open(frames, "frame", {"frames.mp4"}, false).ok());
        stage(f, 6);
        write_text(f.staging() + "/frames.mp4", "video");
        REQUIRE(f.commit().ok());
    }
    CHECK(count() == 6);
    write_text(frames + "/notes.txt", "mine");
    {
        FrameFolder f;
        auto refused = f.open(frames, "frame", {"frames.mp4"}, false);
        REQUIRE(!refused.ok());
        CHECK(contains(refused.error().message, "use --force"));
    }
    {
        // A run that fails before commit leaves the six frames.
        FrameFolder f;
        REQUIRE(f.open(frames, "frame", {"frames.mp4"}, true).ok());
        stage(f, 2);
    }
    CHECK(count() == 6);
    {
        FrameFolder f;
        REQUIRE(f.open(frames, "frame", {"frames.mp4"}, true).ok());
        stage(f, 2);
        REQUIRE(f.commit().ok());
    }
    CHECK(count() == 2);
    CHECK(!fs::exists(frames + "/frames.mp4"));  // the earlier run's video is gone too
    CHECK(fs::exists(frames + "/notes.txt"));    // what is not a frame stays
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(frames)) ++entries;
    CHECK(entries == 3);  // two frames and the notes: no staging folder left
}

TEST_CASE("a FileTransaction writes every output or none") {
    ScratchDir dir("transaction");
    {
        FileTransaction files;
        REQUIRE(files.add(dir.path + "/a.txt", "A").ok());
        auto bad = files.add(dir.path + "/missing/b.txt", "B");
        REQUIRE(!bad.ok());
        CHECK(contains(bad.error().message, dir.path + "/missing/b.txt: the folder " + dir.path +
                                                "/missing does not exist"));
        CHECK(!fs::exists(dir.path + "/a.txt"));  // nothing appears before commit
    }
    CHECK(dir.names().empty());  // the uncommitted temporary of a.txt is gone too
    {
        FileTransaction files;
        REQUIRE(files.add(dir.path + "/a.txt", "A").ok());
        REQUIRE(files.add(dir.path + "/b.txt", "B").ok());
        REQUIRE(files.commit().ok());
    }
    CHECK(dir.names() == std::vector<std::string>{"a.txt", "b.txt"});
    CHECK(file_read_all(dir.path + "/b.txt").value() == "B");
    FileTransaction keep(/*overwrite=*/false);
    auto exists = keep.add(dir.path + "/a.txt", "again");
    REQUIRE(!exists.ok());
    CHECK(exists.error().message == dir.path + "/a.txt: already exists (use --force to overwrite)");
    fs::create_directory(dir.path + "/folder");
    auto folder = file_write_atomic(dir.path + "/folder", "x");
    REQUIRE(!folder.ok());
    CHECK(folder.error().message == dir.path + "/folder: is a folder, not a file");
    FileTransaction twice;
    REQUIRE(twice.add(dir.path + "/c.txt", "1").ok());
    CHECK(!twice.add(dir.path + "/c.txt", "2").ok());
}

TEST_CASE(
    "temporaries of killed processes are removed when the path is written again; live ones stay") {
    ScratchDir dir("stale");
    const std::string out = dir.path + "/m.tdbn";
    const std::string stale = out + ".tmp-" + std::to_string(dead_pid());
    const std::string live = out + ".tmp-" + std::to_string(::getppid());
    const std::string other = dir.path + "/other.tdbn.tmp-" + std::to_string(dead_pid());
    for (const auto& p : {stale, live, other}) REQUIRE(file_write_atomic(p, "half a model").ok());
    REQUIRE(file_write_atomic(out, "model").ok());
    CHECK(!fs::exists(stale));
    CHECK(fs::exists(live));
    CHECK(fs::exists(other));  // another output's temporaries are left to it
    CHECK(!fs::exists(temporary_path(out)));
    CHECK(file_read_all(out).value() == "model");
}

TEST_CASE("file_write_atomic replaces whole files and refuses to overwrite without permission") {
    const std::string dir =
        std::filesystem::temp_directory_path() / ("tdbn_atomic_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/out.txt";
    REQUIRE(file_write_atomic(path, "first").ok());
    CHECK(!file_write_atomic(path, "second", /*overwrite=*/false).ok());
    CHECK(file_read_all(path).value() == "first");
    REQUIRE(file_write_atomic(path, "second").ok());
    CHECK(file_read_all(path).value() == "second");
    // A folder that does not exist: an error, and nothing is left behind.
    CHECK(!file_write_atomic(dir + "/missing/out.txt", "x").ok());
    std::size_t n = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir)) ++n;
    CHECK(n == 1);
    std::filesystem::remove_all(dir);
}

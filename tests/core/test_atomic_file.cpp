// The output rules (core/atomic_file.h): regular files only, --force replaces a regular file and
// nothing else, folders checked before the work, frame folders replaced as a whole; and the
// streamed line reader (core/text_scanner.h) stopping at the first bad line.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/text_scanner.h"

using namespace tdbn;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    std::string path;
    Scratch() : path((fs::temp_directory_path() / ("tdbn_rules_" + std::to_string(::getpid())))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Scratch() { fs::remove_all(path); }
};

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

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
    write(file, "old");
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
    write(dir.path + "/file", "x");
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
            write(f.staging() + "/frame_0000" + std::to_string(i) + ".png", std::to_string(n));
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
        write(f.staging() + "/frames.mp4", "video");
        REQUIRE(f.commit().ok());
    }
    CHECK(count() == 6);
    write(frames + "/notes.txt", "mine");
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

TEST_CASE("FileLines streams a file and stops at its first bad line") {
    Scratch dir;
    const std::string path = dir.path + "/t.txt";
    write(path, "one\r\ntwo\n\nfour\n");
    FileLines lines;
    REQUIRE(lines.open(path).ok());
    std::string_view line;
    std::vector<std::string> got;
    while (lines.next_line(line)) got.emplace_back(line);
    CHECK(got == std::vector<std::string>{"one", "two", "", "four"});
    // unread gives the last line again, with its number.
    write(path, "a\nb\n");
    REQUIRE(lines.open(path).ok());
    REQUIRE(lines.next_line(line));
    lines.unread();
    REQUIRE(lines.next_line(line));
    CHECK(line == "a");
    CHECK(lines.line_number() == 1);
    const auto failure = [&](const std::string& text) -> ParseFailure {
        write(path, text);
        REQUIRE(lines.open(path).ok());
        try {
            while (lines.next_line(line)) {
            }
        } catch (const ParseFailure& f) {
            return f;
        }
        return ParseFailure{0, ""};
    };
    std::string nul = "a\nb\n";
    nul += std::string(1, '\0') + "c\n";
    const ParseFailure binary = failure(nul);
    CHECK(binary.line == 3);
    CHECK(contains(binary.what, "NUL byte"));
    const ParseFailure cut = failure("a\nb");
    CHECK(cut.line == 2);
    CHECK(contains(cut.what, "no line end"));
    const ParseFailure long_line = failure(std::string(3 << 20, 'x'));
    CHECK(contains(long_line.what, "longer than 1 MB"));
    CHECK(!lines.open(dir.path).ok());
}

TEST_CASE("utf8_valid tells UTF-8 from stray bytes") {
    CHECK(utf8_valid("walk"));
    CHECK(utf8_valid("k\xc3\xa4nguru \xe2\x82\xac \xf0\x9f\x98\x80"));
    CHECK(!utf8_valid("w\xff.amc"));
    CHECK(!utf8_valid("\xc3"));              // cut short
    CHECK(!utf8_valid("\xc0\xaf"));          // overlong
    CHECK(!utf8_valid("\xed\xa0\x80"));      // a surrogate
    CHECK(!utf8_valid("\xf4\x90\x80\x80"));  // beyond U+10FFFF
}

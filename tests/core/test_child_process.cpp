// Faults around files and processes: inputs that are not regular files, outputs that appear
// together or not at all, temporaries of killed processes, children that die with their parent,
// and option values out of their limits.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/bounded_number.h"
#include "core/child_process.h"
#include "core/text_scanner.h"

using namespace tdbn;
namespace fs = std::filesystem;

namespace {

// A fresh folder under the temporary directory, removed at the end of the test.
struct ScratchDir {
    std::string path;
    explicit ScratchDir(const std::string& name)
        : path((fs::temp_directory_path() / ("tdbn_" + name + "_" + std::to_string(::getpid())))
                   .string()) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() { fs::remove_all(path); }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A pid that no process has: a child that has exited and been reaped.
pid_t dead_pid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return pid;
}

// True while `pid` is a live process (not gone, not a zombie).
bool running(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string skip, state;
    if (!(stat >> skip)) return false;
    std::getline(stat, skip, ')');
    stat >> state;
    return !state.empty() && state != "Z" && state != "X";
}

}  // namespace

TEST_CASE("file_read_all refuses a folder and a FIFO at once, naming the path") {
    ScratchDir dir("read");
    auto folder = file_read_all(dir.path);
    REQUIRE(!folder.ok());
    CHECK(folder.error().message == dir.path + ": is a folder, not a file");
    const std::string fifo = dir.path + "/pipe";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    ::alarm(10);  // opening a FIFO without O_NONBLOCK would wait for a writer forever
    auto piped = file_read_all(fifo);
    ::alarm(0);
    REQUIRE(!piped.ok());
    CHECK(piped.error().message == fifo + ": is not a regular file (a FIFO, socket or device)");
    auto device = file_read_all("/dev/zero");
    REQUIRE(!device.ok());
    CHECK(contains(device.error().message, "is not a regular file"));
    auto missing = file_read_all(dir.path + "/none.txt");
    REQUIRE(!missing.ok());
    CHECK(missing.error().message ==
          dir.path + "/none.txt: cannot open file for reading: No such file or directory");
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

TEST_CASE("child_run returns the child's exit code, and reports a signal or an exception") {
    auto ok = child_run([] { return 0; }, 60);
    REQUIRE(ok.ok());
    CHECK(ok.value() == 0);
    auto three = child_run([] { return 3; }, 60);
    REQUIRE(three.ok());
    CHECK(three.value() == 3);
    auto thrown = child_run([]() -> int { throw std::runtime_error("boom"); }, 60);
    REQUIRE(thrown.ok());
    CHECK(thrown.value() == 1);
    auto killed = child_run(
        [] {
            ::raise(SIGKILL);
            return 0;
        },
        60);
    REQUIRE(!killed.ok());
    CHECK(contains(killed.error().message, "killed by signal 9"));
}

TEST_CASE("child_run stops a child that passes its time limit, with a message") {
    for (const double limit : {0.2, 0.5}) {
        const auto start = std::chrono::steady_clock::now();
        auto hung = child_run(
            [] {
                for (;;) ::pause();  // waits for ever, as a hung viewer would
                return 0;
            },
            limit);
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        REQUIRE(!hung.ok());
        CHECK(contains(hung.error().message, "did not finish within its time limit"));
        CHECK(took >= limit);
        CHECK(took < limit + 2);
    }
}

TEST_CASE("a child started with child_run dies when its parent is killed") {
    ScratchDir dir("orphan");
    const std::string pid_file = dir.path + "/child.pid", late_file = dir.path + "/late";
    const pid_t parent = ::fork();
    REQUIRE(parent >= 0);
    if (parent == 0) {
        // The parent: starts the child and waits for it; the test kills it meanwhile.
        auto code = child_run(
            [&] {
                file_write_atomic(pid_file, std::to_string(::getpid())).ok();
                std::this_thread::sleep_for(std::chrono::seconds(3));
                file_write_atomic(late_file, "the child outlived its parent")
                    .ok();  // must never happen
                return 0;
            },
            60);
        ::_exit(code.ok() ? code.value() : 99);
    }
    pid_t child = 0;
    for (int i = 0; i < 500 && child == 0; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (auto text = file_read_all(pid_file); text.ok() && !text.value().empty())
            child = std::stoi(text.value());
    }
    REQUIRE(child > 0);
    ::kill(parent, SIGKILL);
    ::waitpid(parent, nullptr, 0);
    bool gone = false;
    for (int i = 0; i < 150 && !gone; ++i) {
        gone = !running(child);
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    CHECK(gone);
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));  // past the child's 3 s
    CHECK(!fs::exists(late_file));
    if (!gone) ::kill(child, SIGKILL);
}

TEST_CASE("option values: not a number, out of the limits, or fine, each with a short message") {
    CHECK(bounded_number_problem("abc", 1, 100000, true) == "'abc' is not a whole number");
    CHECK(bounded_number_problem("1e3", 1, 100000, true) == "'1e3' is not a whole number");
    CHECK(bounded_number_problem("10000000", 1, 100000, true) ==
          "10000000 is more than the limit of 100000");
    CHECK(bounded_number_problem("0", 1, 100000, true) == "0 is less than the minimum of 1");
    CHECK(bounded_number_problem("300", 1, 100000, true).empty());
    CHECK(bounded_number_problem("1e12", 0.01, 10000) == "1e+12 is more than the limit of 10000");
    CHECK(bounded_number_problem("1e308", 0.01, 10000) == "1e+308 is more than the limit of 10000");
    CHECK(bounded_number_problem("1e999", 0.01, 10000) ==
          "'1e999' is out of range (limits 0.01 .. 10000)");
    CHECK(bounded_number_problem("1e-310", 1e-6, 1000) ==
          "1e-310 is less than the minimum of 1e-06");
    CHECK(bounded_number_problem("nan", 1e-6, 1000) == "'nan' is not a finite number");
    CHECK(bounded_number_problem("0.01", 1e-6, 1000).empty());
    CHECK(bounded_number_problem("", 1e-6, 1000) == "'' is not a number");
}

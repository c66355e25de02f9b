// Children and their faults (core/child_process.h): the exit code, a signal or an exception, a
// time limit, and a child that dies with its parent.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/text_scanner.h"
#include "support/scratch_dir.h"

using namespace tdbn;
using tdbn::test::contains;
using tdbn::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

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

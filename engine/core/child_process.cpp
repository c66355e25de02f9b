#include "core/child_process.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

namespace tdbn {

Result<int> child_run(const std::function<int()>& body, double time_limit_s) {
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) return Error{std::string("cannot start a child process: ") + std::strerror(errno)};
    if (pid == 0) {
        // The parent may die between fork and prctl: then the signal is never sent, so look.
        if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(1);
        // Its own process group, so that a time limit stops what it started too.
        ::setpgid(0, 0);
        int code = 1;
        try {
            code = body();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "error: %s\n", e.what());
        }
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(code);
    }
    int status = 0;
    const auto start = std::chrono::steady_clock::now();
    for (auto pause = std::chrono::milliseconds(1);;
         pause = std::min(pause * 2, std::chrono::milliseconds(100))) {
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (done < 0 && errno != EINTR) {
            const std::string cause = std::strerror(errno);
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
            return Error{"waiting for a child process failed: " + cause};
        }
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            time_limit_s) {
            ::kill(-pid, SIGKILL);
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
            }
            return Error{"the child process did not finish within its time limit of " +
                         std::to_string(static_cast<long long>(time_limit_s)) +
                         " s and was stopped"};
        }
        std::this_thread::sleep_for(pause);
    }
    if (WIFSIGNALED(status))
        return Error{"the child process was killed by signal " + std::to_string(WTERMSIG(status)) +
                     " (" + strsignal(WTERMSIG(status)) + ")"};
    return WEXITSTATUS(status);
}

}  // namespace tdbn

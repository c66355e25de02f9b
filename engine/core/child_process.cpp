#include "core/child_process.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace tdbn {

Result<int> child_run(const std::function<int()>& body) {
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) return Error{std::string("cannot start a child process: ") + std::strerror(errno)};
    if (pid == 0) {
        // The parent may die between fork and prctl: then the signal is never sent, so look.
        if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(1);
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
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            return Error{std::string("waiting for a child process failed: ") +
                         std::strerror(errno)};
    }
    if (WIFSIGNALED(status))
        return Error{"the child process was killed by signal " + std::to_string(WTERMSIG(status)) +
                     " (" + strsignal(WTERMSIG(status)) + ")"};
    return WEXITSTATUS(status);
}

}  // namespace tdbn

#pragma once
// Running work in a child process that cannot outlive its parent: a `kill -9` of the parent
// takes the child with it, so nothing keeps writing files after the command is gone.

#include <functional>

#include "core/result.h"

namespace tdbn {

// Forks, runs `body` in the child and waits for it. The child gets SIGKILL when the thread that
// called child_run ends (PR_SET_PDEATHSIG), and exits at once when the parent was already gone
// before that was set up. The child ends with body's return value as its exit code (an exception
// escaping body is printed and gives 1). Returns that exit code, or an Error when the fork failed
// or the child was killed by a signal. stdout and stderr are flushed before the fork. A child
// still running after `time_limit_s` seconds is killed (SIGKILL), with the processes it started
// (it runs in its own process group), and gives an Error saying so.
Result<int> child_run(const std::function<int()>& body, double time_limit_s);

}  // namespace tdbn

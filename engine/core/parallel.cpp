#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace tdbn {

void parallel_for(int count, int threads, const std::function<void(int)>& body) {
    if (count <= 0) return;
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&] {
        for (int i; !failed && (i = next.fetch_add(1)) < count;) {
            try {
                body(i);
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    {
        std::vector<std::jthread> helpers;
        try {
            for (int w = 1; w < std::min(threads, count); ++w) helpers.emplace_back(work);
        } catch (const std::system_error&) {
            // The threads there are take every item.
        }
        work();
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace tdbn

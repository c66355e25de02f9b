#pragma once
// A loop over independent items spread over threads.

#include <functional>

namespace tdbn {

// Calls body(i) once for every i in [0, count), on up to `threads` threads (the calling one
// among them). Which thread runs which index is left open, so `body` must write only what
// belongs to index i; results placed by index are then the same for any thread count. Returns
// when every call has returned; the first exception a call throws is rethrown then (the items
// not yet started are skipped). Fewer threads are used when the system refuses more.
void parallel_for(int count, int threads, const std::function<void(int)>& body);

}  // namespace tdbn

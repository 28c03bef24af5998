#pragma once
#include <cstddef>
#include <functional>

namespace milstol::api {

// Runs `work(i)` for i in [0, n) on up to `threads` threads (the caller's
// among them); the first exception a call throws is rethrown once all end.
void parallel_for(size_t n, unsigned threads, const std::function<void(size_t)>& work);

}  // namespace milstol::api

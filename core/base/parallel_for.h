#pragma once

#include <functional>

namespace slidelab {

// fn(0) ... fn(count - 1) on up to `threads` threads (0: every core), the calling thread among them;
// each call is independent. One thread runs them in order on the calling thread.
void ParallelFor(int count, unsigned threads, const std::function<void(int)>& fn);

}  // namespace slidelab

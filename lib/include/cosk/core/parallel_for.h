// Fork-join loops that ThreadSanitizer understands.
//
// Debian's libtbb is not built with -fsanitize=thread, so TSan cannot see the synchronisation the
// TBB scheduler does when it hands a loop body to a worker and when the caller waits for it: every
// read of data the caller wrote before the loop would be reported as a race, and every TSan build
// of cosk would drown in them. These wrappers tell TSan about the two edges the scheduler really
// creates (caller before every chunk, every chunk before the caller's return), so a TSan report
// from a loop body is a real race between chunks. Outside a TSan build they are tbb::parallel_for.
#pragma once

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#if defined(__SANITIZE_THREAD__)
#define COSK_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define COSK_TSAN 1
#endif
#endif

#ifdef COSK_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace cosk {

// Everything that happened before happens_before(token) in one thread happens before what follows
// happens_after(token) in another (a release/acquire pair on `token`'s address). No-ops without TSan.
inline void happens_before([[maybe_unused]] const void* token) {
#ifdef COSK_TSAN
  __tsan_release(const_cast<void*>(token));
#endif
}
inline void happens_after([[maybe_unused]] const void* token) {
#ifdef COSK_TSAN
  __tsan_acquire(const_cast<void*>(token));
#endif
}

namespace detail {

// Calls `body` on each chunk with the fork and join edges annotated.
template <class Chunk, class Body>
auto annotated(const int& fork, const int& join, const Body& body) {
  return [&fork, &join, &body](Chunk chunk) {
    happens_after(&fork);
    body(chunk);
    happens_before(&join);
  };
}

}  // namespace detail

// tbb::parallel_for(first, last, body): body(i) for every i in [first, last).
template <class Index, class Body>
void parallel_for(Index first, Index last, const Body& body) {
  const int fork = 0, join = 0;
  happens_before(&fork);
  oneapi::tbb::parallel_for(first, last, detail::annotated<Index>(fork, join, body));
  happens_after(&join);
}

// tbb::parallel_for(range, body): body(subrange) over a partition of `range`.
template <class Range, class Body>
void parallel_for(const Range& range, const Body& body) {
  const int fork = 0, join = 0;
  happens_before(&fork);
  oneapi::tbb::parallel_for(range, detail::annotated<const Range&>(fork, join, body));
  happens_after(&join);
}

}  // namespace cosk

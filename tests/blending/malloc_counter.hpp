#pragma once
// Counts heap allocations (malloc, calloc, realloc, aligned variants: operator new and C
// libraries such as NLopt all end up here) while a MallocCounter is alive on this thread.
// It replaces the C allocator for the whole test executable by forwarding to glibc's
// __libc_* entry points, so include it in exactly one source file per test executable.
#include <cstddef>

// Under ASan/TSan the sanitizer runtime owns malloc (its interceptors allocate from its own
// heap), so forwarding to glibc's __libc_* would hand sanitizer blocks to glibc's free and
// crash. There the replacements are left out, nothing is counted, and the tests that assert
// allocation counts skip themselves (kMallocCounterActive is false).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define WALKMATE_MALLOC_COUNTER_ACTIVE 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define WALKMATE_MALLOC_COUNTER_ACTIVE 0
#endif
#endif
#ifndef WALKMATE_MALLOC_COUNTER_ACTIVE
#define WALKMATE_MALLOC_COUNTER_ACTIVE 1
#endif

#if WALKMATE_MALLOC_COUNTER_ACTIVE
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}
#endif

namespace walkmate::test {
inline constexpr bool kMallocCounterActive = WALKMATE_MALLOC_COUNTER_ACTIVE != 0;
inline thread_local long* malloc_counter_target = nullptr;

/// Counts this thread's allocations between construction and destruction.
class MallocCounter {
 public:
  MallocCounter() { malloc_counter_target = &count_; }
  ~MallocCounter() { malloc_counter_target = nullptr; }
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;
  long count() const { return count_; }

 private:
  long count_ = 0;
};

inline void note_allocation() {
  if (malloc_counter_target != nullptr) ++*malloc_counter_target;
}
}  // namespace walkmate::test

#if WALKMATE_MALLOC_COUNTER_ACTIVE
extern "C" {
void* malloc(std::size_t size) {
  walkmate::test::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  walkmate::test::note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  walkmate::test::note_allocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  walkmate::test::note_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  walkmate::test::note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  walkmate::test::note_allocation();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}
#endif  // WALKMATE_MALLOC_COUNTER_ACTIVE

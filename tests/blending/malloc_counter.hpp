#pragma once
// Counts heap allocations (malloc, calloc, realloc, aligned variants: operator new and C
// libraries such as NLopt all end up here) while a MallocCounter is alive on this thread.
// It replaces the C allocator for the whole test executable by forwarding to glibc's
// __libc_* entry points, so include it in exactly one source file per test executable.
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace walkmate::test {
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

#pragma once
// WALKMATE_TEST_UNDER_SANITIZER is 1 in an ASan/TSan/MSan build. The sanitizers own the
// allocator there: a test binary must not replace operator new/delete (ASan reports the mix of
// its allocator and ours as alloc-dealloc-mismatch; TSan's runtime defines them itself), so the
// allocation-counting tests skip themselves under a sanitizer and run in the Release build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define WALKMATE_TEST_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define WALKMATE_TEST_UNDER_SANITIZER 1
#endif
#endif
#ifndef WALKMATE_TEST_UNDER_SANITIZER
#define WALKMATE_TEST_UNDER_SANITIZER 0
#endif

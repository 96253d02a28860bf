// The live heap of this program, counted by replacing the global operator new
// and delete: include in exactly one source file of a benchmark executable.
// Allocations made with malloc inside C libraries (GLPK, only used by
// --solver exact) are not counted; the pipeline allocates through new.
#pragma once
#include <malloc.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace alphadecomp::bench {

inline std::atomic<std::int64_t> g_live_heap{0};
inline std::atomic<std::int64_t> g_peak_heap{0};

// Restarts the peak at the current live heap and returns that.
inline std::int64_t reset_heap_peak() {
  const std::int64_t now = g_live_heap.load();
  g_peak_heap.store(now);
  return now;
}

namespace heap_detail {

inline void note_alloc(void* p) {
  if (!p) return;
  const auto size = static_cast<std::int64_t>(malloc_usable_size(p));
  const std::int64_t now = g_live_heap.fetch_add(size, std::memory_order_relaxed) + size;
  std::int64_t peak = g_peak_heap.load(std::memory_order_relaxed);
  while (now > peak && !g_peak_heap.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

inline void note_free(void* p) {
  if (p) g_live_heap.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
}

inline void* counted_new(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  note_alloc(p);
  return p;
}

inline void* counted_new_aligned(std::size_t n, std::align_val_t al) {
  const auto a = static_cast<std::size_t>(al);
  void* p = std::aligned_alloc(a, (n + a - 1) / a * a);
  if (!p) throw std::bad_alloc();
  note_alloc(p);
  return p;
}

inline void counted_delete(void* p) noexcept {
  note_free(p);
  std::free(p);
}

}  // namespace heap_detail
}  // namespace alphadecomp::bench

void* operator new(std::size_t n) { return alphadecomp::bench::heap_detail::counted_new(n); }
void* operator new[](std::size_t n) { return alphadecomp::bench::heap_detail::counted_new(n); }
void* operator new(std::size_t n, std::align_val_t a) { return alphadecomp::bench::heap_detail::counted_new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return alphadecomp::bench::heap_detail::counted_new_aligned(n, a); }
void operator delete(void* p) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete[](void* p) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { alphadecomp::bench::heap_detail::counted_delete(p); }

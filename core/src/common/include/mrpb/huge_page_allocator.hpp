// An allocator for the large, long-lived arrays a suite's parent builds once and every worker it
// forks reads (a scene's distance field and laser tables): arrays of 128 kB or more get mappings
// of their own, whole 2 MB pages advised for transparent huge pages. Where the kernel offers them,
// a fork copies one entry per 2 MB of such an array instead of 512, and a worker's first read of
// it costs one fault per 2 MB (on the VM of docs/performance.md, a first read of an inherited
// 4 kB page costs about 4 us). The rounding up costs memory: the MRPB suite's parent peaks at
// 106 MB resident, against 93 MB with a 1 MB threshold (which had cost 18 MB over none); leaving
// the partial last 2 MB on 4 kB pages measured slower (0.267 against 0.264 ms of host per control
// period, three alternated pairs). Smaller arrays come from the heap as usual.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace mrpb {

namespace huge_pages {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Arrays of this many bytes or more get a mapping of their own.
inline constexpr std::size_t kMappedFrom = std::size_t{128} << 10;

// Rounded up to whole huge pages.
inline std::size_t mappedBytes(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// A mapping of mappedBytes(bytes) that starts on a huge-page boundary, advised for huge pages;
// null when the kernel refuses the mapping (out of memory).
inline void* map(std::size_t bytes) {
  const std::size_t len = mappedBytes(bytes);
  void* raw =
      mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto base = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
  // The slack before and after the aligned range goes back at once.
  if (aligned > base) munmap(raw, aligned - base);
  const std::uintptr_t end = aligned + len, raw_end = base + len + kHugePage;
  if (raw_end > end) munmap(reinterpret_cast<void*>(end), raw_end - end);
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, len, MADV_HUGEPAGE);  // where THP is off this fails and 4 kB pages serve
  return p;
}

}  // namespace huge_pages

template <class T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  // Whether n elements get a mapping of their own: decided by the size alone, so that
  // deallocate knows how to give them back.
  static bool mapped(std::size_t n) { return n * sizeof(T) >= huge_pages::kMappedFrom; }

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    if (!mapped(n)) return static_cast<T*>(::operator new(n * sizeof(T)));
    void* p = huge_pages::map(n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (mapped(n)) {
      munmap(p, huge_pages::mappedBytes(n * sizeof(T)));
    } else {
      ::operator delete(p);
    }
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace mrpb

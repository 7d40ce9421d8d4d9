#pragma once
// A std::vector whose large buffers sit on 2 MiB pages (Linux transparent huge pages). The force
// pass reads its j particles from some twenty arrays at once; beyond a few MB of them (N >= 1e5)
// 4 KiB pages miss the TLB on nearly every such read. Kernels that grant huge pages only on request
// (transparent_hugepage = madvise, as on this project's machines) need the madvise before the first
// touch, which only the allocator can give. Buffers below one huge page come from operator new.
#include <cstddef>
#include <new>
#include <vector>

namespace thicken {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;

// The mapping of a large buffer: `bytes` rounded up to whole huge pages, starting on a huge page.
void* map_huge_pages(std::size_t bytes);
void unmap_huge_pages(void* p, std::size_t bytes);

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(map_huge_pages(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {  // n as allocated: the same branch as allocate
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage)
      ::operator delete(p);
    else
      unmap_huge_pages(p, bytes);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace thicken

#include "engine/huge_page_vector.hpp"

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace thicken {

namespace {
std::size_t whole_pages(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
}  // namespace

#if defined(__linux__)
void* map_huge_pages(std::size_t bytes) {
  const std::size_t size = whole_pages(bytes);
  // One huge page more than needed, then the unaligned ends given back: the kernel can back only
  // aligned 2 MiB ranges with huge pages.
  void* raw = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t end = start + size + kHugePage;  // of the mapping; aligned + size <= end
  if (aligned > start) munmap(raw, aligned - start);
  if (end > aligned + size) munmap(reinterpret_cast<void*>(aligned + size), end - (aligned + size));
  // A hint: where huge pages are off (transparent_hugepage = never) it fails, and 4 KiB pages serve.
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
}

void unmap_huge_pages(void* p, std::size_t bytes) { munmap(p, whole_pages(bytes)); }
#else
void* map_huge_pages(std::size_t bytes) { return ::operator new(bytes); }
void unmap_huge_pages(void* p, std::size_t) { ::operator delete(p); }
#endif

}  // namespace thicken

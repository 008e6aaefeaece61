// An allocator for large pixel buffers: on Linux, blocks of a megabyte or more are mapped with
// MAP_POPULATE, so the kernel provides all pages at once instead of one page fault per 4 KiB at
// first touch (which costs far more than the rendering of that memory on virtual machines).
#pragma once

#include <cstddef>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strale::image {

template <class T>
struct PopulatedAllocator {
  using value_type = T;
  static constexpr std::size_t kLarge = std::size_t(1) << 20;

  PopulatedAllocator() = default;
  template <class U>
  PopulatedAllocator(const PopulatedAllocator<U>&) {}

  T* allocate(std::size_t n) {
    std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= kLarge) {
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) {
    std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= kLarge) {
      munmap(p, bytes);
      return;
    }
#endif
    ::operator delete(p);
  }
  template <class U>
  bool operator==(const PopulatedAllocator<U>&) const {
    return true;
  }
};

}  // namespace strale::image

// Runs work on a thread with a large stack. Scenes may nest objects thousands deep, and the walks
// over them (building, intersection, inside tests, destruction) recurse once per level; the
// default 8 MiB stack ends in a crash long before the language's nesting bound does.
#pragma once

#include <cstddef>
#include <functional>

namespace strale::util {

// 1 GiB: reserved address space; the kernel commits only the pages a walk touches.
inline constexpr std::size_t kBigStack = std::size_t(1) << 30;

// Runs `work` on a new thread with a stack of `bytes` (halved down to 8 MiB if the system
// refuses so much) and waits for it; an exception `work` throws is rethrown here.
void run_with_stack(const std::function<void()>& work, std::size_t bytes = kBigStack);

// A joinable thread with a large stack, for worker pools: the body runs at once and join()
// waits for it (the destructor joins if nobody did). An exception the body throws is kept and
// rethrown by join().
class BigStackThread {
 public:
  explicit BigStackThread(std::function<void()> body, std::size_t bytes = kBigStack);
  BigStackThread(BigStackThread&& other) noexcept;
  BigStackThread& operator=(BigStackThread&&) = delete;
  BigStackThread(const BigStackThread&) = delete;
  ~BigStackThread();
  void join();

  struct State;  // the body, its error and the thread (big_stack.cpp)

 private:
  State* state_;
};

}  // namespace strale::util

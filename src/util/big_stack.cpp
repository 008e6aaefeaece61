#include "util/big_stack.h"

#include <pthread.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace strale::util {

struct BigStackThread::State {
  std::function<void()> body;
  std::exception_ptr error;
  pthread_t thread{};
  bool running = false;  // a thread was started and not yet joined
};

namespace {

void* trampoline(void* arg) {
  auto* s = static_cast<BigStackThread::State*>(arg);
  try {
    s->body();
  } catch (...) {
    s->error = std::current_exception();
  }
  return nullptr;
}

// Starts `s` on a thread with the largest stack from `bytes` down to 8 MiB the system allows
// (a strict overcommit policy may refuse 1 GiB of address space).
bool start(BigStackThread::State* s, std::size_t bytes) {
  constexpr std::size_t kFloor = std::size_t(8) << 20;
  for (std::size_t size = bytes; size >= kFloor; size /= 2) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) return false;
    bool ok = pthread_attr_setstacksize(&attr, size) == 0 &&
              pthread_create(&s->thread, &attr, trampoline, s) == 0;
    pthread_attr_destroy(&attr);
    if (ok) return true;
  }
  return false;
}

}  // namespace

BigStackThread::BigStackThread(std::function<void()> body, std::size_t bytes)
    : state_(new State{std::move(body), nullptr, {}, false}) {
  if (!start(state_, bytes)) {
    delete state_;
    throw std::runtime_error("cannot start a thread (the system refused its stack)");
  }
  state_->running = true;
}

BigStackThread::BigStackThread(BigStackThread&& other) noexcept
    : state_(std::exchange(other.state_, nullptr)) {}

BigStackThread::~BigStackThread() {
  if (state_ && state_->running) pthread_join(state_->thread, nullptr);
  delete state_;
}

void BigStackThread::join() {
  if (!state_ || !state_->running) return;
  pthread_join(state_->thread, nullptr);
  state_->running = false;
  if (state_->error) std::rethrow_exception(std::exchange(state_->error, nullptr));
}

void run_with_stack(const std::function<void()>& work, std::size_t bytes) {
  BigStackThread t(work, bytes);
  t.join();
}

}  // namespace strale::util

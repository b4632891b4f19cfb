#include "hbird/base/interrupt_watch.h"

#include <pthread.h>

#include <cerrno>
#include <ctime>

namespace hbird {

InterruptWatch::InterruptWatch(std::function<void(int, bool)> on_signal)
    : on_signal_(std::move(on_signal)) {
  sigemptyset(&watched_);
  sigaddset(&watched_, SIGINT);
  sigaddset(&watched_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &watched_, &previous_mask_);
  watcher_ = std::thread([this] {
    // A short timeout so the destructor is never kept waiting long.
    const timespec poll{0, 100'000'000};
    while (!done_) {
      const int got = sigtimedwait(&watched_, nullptr, &poll);
      if (got <= 0) continue;  // timeout or EINTR
      const bool second = signal_ != 0;
      if (!second) signal_ = got;
      if (on_signal_) on_signal_(got, second);
      if (second) {
        // The default action of the signal, now: unblocked here, raised.
        ::signal(got, SIG_DFL);
        sigset_t one;
        sigemptyset(&one);
        sigaddset(&one, got);
        pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
        raise(got);
      }
    }
  });
}

InterruptWatch::~InterruptWatch() {
  done_ = true;
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

const char* SignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace hbird

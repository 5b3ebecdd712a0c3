#include "app/cli/interrupt.h"

#include <csignal>

namespace fm::cli {

namespace {

CancelToken token;

extern "C" void onInterrupt(int) {
  token.cancel();  // a lock-free atomic store: all a signal handler may do
}

}  // namespace

const CancelToken& interruptToken() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;  // the second SIGINT ends the process
    return sigaction(SIGINT, &action, nullptr) == 0;
  }();
  (void)installed;
  return token;
}

}  // namespace fm::cli

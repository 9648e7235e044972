// Preloaded (LD_PRELOAD) into the processes of a launch test: SIGUSR2 sent to a process's
// main thread alone (tgkill) hangs that thread for good while its DDS threads go on
// answering, the failure heartbeats exist to find. Any other signal still runs its own
// handler, so SIGTERM and SIGKILL stop the process as usual.
#include <signal.h>
#include <unistd.h>

namespace {

void hangForGood(int) {
  for (;;) pause();
}

__attribute__((constructor)) void installHang() {
  struct sigaction action {};
  action.sa_handler = hangForGood;
  sigemptyset(&action.sa_mask);
  sigaction(SIGUSR2, &action, nullptr);
}

}  // namespace

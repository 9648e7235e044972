// The exit statuses of every skyroute program, in one place: the launcher tells a lost
// peer from a full disk by them, and scripts rely on 2 meaning "bad input, nothing written".
#pragma once

namespace skyroute {

enum ExitStatus : int {
  kExitOk = 0,
  kExitFailed = 1,         // the run failed (a peer ended badly, a figure was not written)
  kExitBadInput = 2,       // bad scenario, command line or run file; nothing written
  kExitLostPeer = 3,       // a peer did not answer within --timeout
  kExitStorageFailed = 4,  // the recorder could not store a sample (disk full, ...)
  kExitInterrupted = 130,  // stopped by SIGINT / SIGTERM before the run ended
};

}  // namespace skyroute

// Process-wide allocator tuning for the lockstep batches.
#pragma once

namespace skyroute {

// Keeps freed memory in the process instead of giving it back to the kernel after every
// large free. A tick at batch 1024 allocates and frees buffers of about 100 KB; with
// glibc's default trim threshold each free returned the pages and each next allocation
// faulted them in again zeroed, which made a tick 12 times slower (docs/benchmarks.md).
void keepFreedMemoryForReuse();

}  // namespace skyroute

#include "common/allocator.h"

#include <malloc.h>

namespace skyroute {

void keepFreedMemoryForReuse() {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 16 << 20);
}

}  // namespace skyroute

#include "fewgrasp/core/allocator.h"

#include <cstdlib>

#include <unistd.h>

namespace fewgrasp {

void reexecWithMallocTopPad(char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (std::getenv("MALLOC_TOP_PAD_") || std::getenv("GLIBC_TUNABLES")) return;
  if (setenv("MALLOC_TOP_PAD_", "268435456", 0) != 0) return;
  execv("/proc/self/exe", argv);
  // Only reached when execv failed: go on with the default allocator settings.
#else
  (void)argv;
#endif
}

}  // namespace fewgrasp

#include "processmemory.h"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace kinema::runtime {

void retainFreedMemory()
{
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
    // The largest threshold mallopt accepts on 64-bit (HEAP_MAX_SIZE / 2);
    // a fixed value also stops the threshold adapting, so the behaviour does
    // not depend on what the process freed first.
    constexpr int kMapThreshold = 32 << 20;
    constexpr int kTrimThreshold = 512 << 20;
    mallopt(M_MMAP_THRESHOLD, kMapThreshold);
    mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
#endif
}

}  // namespace kinema::runtime

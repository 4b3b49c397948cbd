#pragma once

#include <dlfcn.h>
#include <link.h>

#include <cstring>

namespace kinema::test {

// Mesa's GL driver (swrast_dri.so) is unloaded when the X connection closes,
// before LeakSanitizer's exit-time check; its process-lifetime allocations
// then belong to no module and tests/support/lsan.supp cannot name them.
// Pinning the already loaded driver keeps it mapped. Call it once GL has run
// (cleanupTestCase of every test that opens an OpenGL widget).
inline void keepGlDriverMapped()
{
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void*) -> int {
            if (info->dlpi_name && std::strstr(info->dlpi_name, "_dri.so"))
                dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}

}  // namespace kinema::test

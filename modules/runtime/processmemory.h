#pragma once

#include <runtime/runtimeexport.h>

namespace kinema::runtime {

// Process policy for the programs (kinema, kinema-cli, kinema-bench), called
// once at the top of main(): keep memory that large transient matrices free
// in the heap for the next ones, instead of handing it back to the kernel.
//
// glibc maps every block above its threshold (128 KiB at first, adapting up
// to 32 MiB) afresh and unmaps it on free, and trims the heap top beyond
// twice that, so each solve of a control space touches its tens of
// megabytes of matrices as new pages, one fault per 4 KiB page. On the
// virtual machines we build and measure on a fault costs about 25 us
// (measured: first touch of 8 MiB 50-63 ms, touching it again 0.2 ms), which
// made up half the time of a 1,000-target solve; on bare metal a fault is
// nearer 0.2 us and this changes little. The price is that freed blocks up
// to 32 MiB and up to 512 MiB of free heap stay with the process for reuse.
KINEMA_RUNTIME_EXPORT void retainFreedMemory();

}  // namespace kinema::runtime

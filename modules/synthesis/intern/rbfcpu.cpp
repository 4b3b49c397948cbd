#include "synthesis/rbfinterpolator.h"

namespace kinema {

// The module itself is built for the baseline; only the kernels of
// kinema_synthesis_v3 need more, and they are used only when this says so.
// So "unsupported" never stops the pose tree features: it means the slower
// kernels, and synthesisCpuMessage() says so for a log line.
bool synthesisCpuSupported()
{
#if defined(KINEMA_SYNTHESIS_X86_64_V3) && defined(__x86_64__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
           __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
#else
    return true;
#endif
}

std::string synthesisCpuMessage()
{
    if (synthesisCpuSupported())
        return {};
    return "this processor lacks AVX2/FMA (x86-64-v3): the pose tree engine runs its baseline kernels, "
           "about twice as slow on large control spaces";
}

}  // namespace kinema

#pragma once

// The generator is public in analysis/random.h; this alias remains for
// projection.cpp alone, and goes once that includes analysis/random.h.

#include <analysis/random.h>

namespace kinema::intern {
using kinema::Random;
}  // namespace kinema::intern

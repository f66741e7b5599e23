// Exact integers in machine words (internal to lp/): the fast exact paths
// use them when the values provably fit.
#pragma once

#include <cstdint>

#include "interlock/kernel/rational.h"

namespace interlock {

using Wide = __int128;

// Number of bits of |v| (0 for 0).
int bit_length(std::int64_t v);

}  // namespace interlock

#include "machine_integers.h"

namespace interlock {

int bit_length(std::int64_t v) {
  const std::uint64_t m = v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  return m == 0 ? 0 : 64 - __builtin_clzll(m);
}

}  // namespace interlock

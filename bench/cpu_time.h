// CPU time of the calling thread: on a shared machine wall time also counts
// the waits for a core, CPU time much less so. The engine is single-threaded.
#pragma once

#include <time.h>

#include "interlock/blocking/partition.h"

namespace interlock::bench {

inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct TimedPartition {
  PartitionResult result;
  double cpu_seconds = 0;
};

inline TimedPartition timed_partition(const ContactSet& assembly, const PartitionOptions& options) {
  const double start = thread_cpu_seconds();
  PartitionResult result = partition(assembly, options);
  return {std::move(result), thread_cpu_seconds() - start};
}

}  // namespace interlock::bench

#include "interlock/model/tolerance_report.h"

namespace interlock {

const char* to_string(ToleranceChange change) {
  switch (change) {
    case ToleranceChange::made_parallel:
      return "made_parallel";
    case ToleranceChange::made_coplanar:
      return "made_coplanar";
    case ToleranceChange::gap_closed:
      return "gap_closed";
    case ToleranceChange::overlap_removed:
      return "overlap_removed";
    case ToleranceChange::moved_onto_face:
      return "moved_onto_face";
  }
  return "unknown";
}

}  // namespace interlock

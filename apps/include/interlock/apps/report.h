// Human-readable and JSON renderings of the engine's answers.
#pragma once

#include <string>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"

namespace interlock {

// "(x1, x2, ...)", each coordinate exactly.
std::string join_exact(const Vector& v);

// The twist as a screw people can read: translation direction, or rotation
// axis, a point on it and the pitch (exact rationals).
std::string describe_twist(const MotionSpace& space, const Vector& twist);

std::string partition_text(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result);
std::string partition_json(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result);

// The assembly as an interlock-contacts/1 document (exact numbers as strings).
std::string contacts_json(const ContactSet& assembly, const std::string& description = "");

std::string verify_text(const VerifyResult& result);
std::string verify_json(const VerifyResult& result);

std::string cells_text(const std::vector<std::string>& names, const CoveredCellsResult& result);
std::string cells_json(const std::vector<std::string>& names, const CoveredCellsResult& result, double seconds);

}  // namespace interlock

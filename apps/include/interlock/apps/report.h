// Human-readable and JSON renderings of the engine's answers.
#pragma once

#include <optional>
#include <string>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"
#include "interlock/io/input_error.h"
#include "interlock/io/input_files.h"

namespace interlock {

// "1 plane", "2 planes": the count and the noun in its number (plural:
// singular + "s" unless given).
std::string counted(std::size_t count, const std::string& singular, const std::string& plural = "");

// "(x1, x2, ...)", each coordinate exactly.
std::string join_exact(const Vector& v);
// "translation" or "rigid motion", as in "under infinitesimal rigid motion".
const char* motion_words(MotionKind kind);

// The twist as a screw people can read: translation direction, or rotation
// axis, a point on it and the pitch (exact rationals).
std::string describe_twist(const MotionSpace& space, const Vector& twist);

// Whether the twist turns nothing (its rotation components are zero).
bool is_translation(const MotionSpace& space, const Vector& twist);

// `bound`: the bound of segment union contacts the contacts hold
// (ContactsFileSettings::bound). Under rigid motion an outer bound's
// separation that turns, or an inner bound's interlocked, is only the
// bound's answer: reported as undecided, with what was found.
std::string partition_text(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result,
                           std::optional<ContactBound> bound = std::nullopt);
std::string partition_json(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result,
                           std::optional<ContactBound> bound = std::nullopt);

// Whether partition_text reports `result` as undecided (see above).
bool answer_undecided(std::optional<ContactBound> bound, const MotionSpace& space, const PartitionResult& result);

std::string verify_text(const VerifyResult& result);
std::string verify_json(const VerifyResult& result);

std::string cells_text(const std::vector<std::string>& names, const CoveredCellsResult& result);
std::string cells_json(const std::vector<std::string>& names, const CoveredCellsResult& result, double seconds);

// An input error as data, for --json: {"error": {"file", "place", "problem"}},
// with "point" (exact rationals as strings) when the problem is at a point.
std::string input_error_json(const InputError& error);

}  // namespace interlock

// interlock-certificate/1 documents (docs/formats.md) from the library's
// certificates: a file format, like io/writers.h, kept here because it
// needs the engine's Certificate and io must not (the checker, check/,
// reads with io and shares no code with the engine).
#pragma once

#include <string>
#include <vector>

#include "interlock/blocking/certificate.h"
#include "interlock/model/contact_set.h"

namespace interlock {

// The twists of the parts that move, by part name (parts that stay are left
// out): a JSON object.
std::string motion_field_json(const std::vector<Vector>& field, const ContactSet& assembly);

// The certificate with `assembly`, the contacts it is about, embedded.
std::string certificate_json(const Certificate& certificate, const ContactSet& assembly);

}  // namespace interlock

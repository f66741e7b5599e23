// interlock-certificate/1 documents (docs/formats.md) from the library's
// certificates.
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

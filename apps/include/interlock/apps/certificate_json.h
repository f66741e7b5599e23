// interlock-certificate/1 documents (docs/formats.md) from the library's
// certificates.
#pragma once

#include <string>

#include "interlock/blocking/assembly.h"
#include "interlock/blocking/certificate.h"

namespace interlock {

// The certificate with `assembly`, the contacts it is about, embedded.
std::string certificate_json(const Certificate& certificate, const Assembly& assembly);

}  // namespace interlock

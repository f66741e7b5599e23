// The checker of interlock-certificate/1 documents (docs/formats.md).
//
// It shares no code with the method it checks: it reads the document with
// the project's exact JSON reader and computes in the kernel's Rational,
// and nothing else. It recomputes every constraint row from the embedded
// contacts document, follows the tree checking that every split and
// choice covers all cases, and checks every combination exactly. No LP.
#pragma once

#include <cstddef>
#include <string>

namespace interlock {

struct CertificateVerdict {
  bool valid = false;
  std::string claim;      // as the certificate states it
  std::string path;       // invalid: JSON pointer of the first failing node, e.g. /tree/moves/stays
  std::string reason;     // invalid: why
  std::size_t nodes = 0;  // tree nodes checked
};

// `text` is the document, `source` its name in messages. A malformed
// document (not JSON, unknown keys, wrong types or component counts,
// indices out of range, unknown parts, an embedded contacts document that
// is not interlock-contacts/1) throws InputError "SOURCE: POINTER: PROBLEM".
CertificateVerdict check_certificate(const std::string& text, const std::string& source);

// The same for a file (InputError if it cannot be read).
CertificateVerdict check_certificate_file(const std::string& path);

}  // namespace interlock

// Reads a DualSPHysics-style case XML into a CaseDef (docs/design.md).
// Unsupported DualSPHysics elements and keys become warnings in CaseDef::warnings; anything
// unknown, misspelled or out of range is a CaseError naming the file, line and element.
#pragma once
#include <string>

#include "case/CaseDef.h"
#include "case/CaseError.h"

namespace vrsph {

/// Parses the case at `path`. Throws CaseError on any error in the file.
CaseDef readCaseXml(const std::string& path);

}  // namespace vrsph

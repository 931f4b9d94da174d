// Reader of <casedef><vres> (DualSPHysics v5.4 syntax: nested <bufferbox>).
#pragma once
#include <tinyxml2.h>

#include "case/VresDef.h"
#include "case/XmlElementReader.h"

namespace vrsph {

/// Fills out from e; warnings (unsupported DualSPHysics parts) go through r.
void readVresXml(xmlread::XmlElementReader& r, const tinyxml2::XMLElement* e, VresDef& out);

}  // namespace vrsph

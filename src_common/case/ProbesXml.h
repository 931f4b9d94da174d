// Reader of <special><probes>.
#pragma once
#include <tinyxml2.h>

#include "case/ProbeDef.h"
#include "case/XmlElementReader.h"

namespace vrsph {

void readProbesXml(xmlread::XmlElementReader& r, const tinyxml2::XMLElement* e, ProbesDef& out);

}  // namespace vrsph

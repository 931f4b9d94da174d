// Readers of <special><forces> and <special><inout>.
#pragma once
#include <tinyxml2.h>

#include <vector>

#include "case/BoundaryDef.h"
#include "case/XmlElementReader.h"

namespace vrsph {

void readBodiesXml(xmlread::XmlElementReader& r, const tinyxml2::XMLElement* e, std::vector<BodyDef>& out);
void readInoutXml(xmlread::XmlElementReader& r, const tinyxml2::XMLElement* e,
                  std::vector<InoutZoneDef>& out);

}  // namespace vrsph

#include "case/ProbesXml.h"

namespace vrsph {

void readProbesXml(xmlread::XmlElementReader& r, const tinyxml2::XMLElement* e, ProbesDef& out) {
  r.fail(e, "<probes> is not implemented yet");
  (void)out;
}

}  // namespace vrsph

#include "case/ProbesXml.h"

#include <string>

namespace vrsph {

namespace {

using xmlread::XMLElement;

// The name is a CSV column value: it must not be able to break a row.
std::string probeName(xmlread::XmlElementReader& r, const XMLElement* e) {
  const std::string name = xmlread::trim(r.text(e, "name"));
  r.require(e, !name.empty(), "attribute name must not be empty");
  r.require(e, name.find_first_of(",\"\n\r") == std::string::npos,
            "probe name '" + name + "' must not contain commas, quotes or line breaks");
  return name;
}

}  // namespace

void readProbesXml(xmlread::XmlElementReader& r, const XMLElement* e, ProbesDef& out) {
  if (out.loc.line > 0) r.fail(e, "a second <probes>; the first is at line " + std::to_string(out.loc.line));
  r.checkAttributes(e, {"interval"});
  out.loc = r.loc(e);
  out.interval = r.number(e, "interval", real(0));
  r.require(e, out.interval >= 0, "interval must be >= 0 (0 or absent: TimeOut)");

  auto add = [&](const XMLElement* c, ProbeDef p) {
    for (const ProbeDef& q : out.probes)
      if (q.name == p.name)
        r.fail(c, "duplicate probe name '" + p.name + "'; first used at line " + std::to_string(q.loc.line));
    p.loc = r.loc(c);
    out.probes.push_back(p);
  };
  r.forChildren(e, {{"point",
                     [&](const XMLElement* c) {
                       r.checkAttributes(c, {"name", "x", "y", "z"});
                       ProbeDef p;
                       p.name = probeName(r, c);
                       p.p1 = r.xyz(c);
                       p.p2 = p.p1;
                       add(c, p);
                     }},
                    {"line", [&](const XMLElement* c) {
                       r.checkAttributes(c, {"name", "x1", "y1", "z1", "x2", "y2", "z2", "points"});
                       ProbeDef p;
                       p.name = probeName(r, c);
                       p.line = true;
                       p.p1 = {r.number(c, "x1"), r.number(c, "y1"), r.number(c, "z1")};
                       p.p2 = {r.number(c, "x2"), r.number(c, "y2"), r.number(c, "z2")};
                       p.points = r.integer(c, "points", 2, 1000000, " of a <line>");
                       add(c, p);
                     }}});
  r.require(e, !out.probes.empty(), "<probes> needs at least one <point> or <line>");
}

}  // namespace vrsph

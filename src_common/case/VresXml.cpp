#include "case/VresXml.h"

#include <string>

namespace vrsph {

namespace {

using xmlread::XMLElement;
using xmlread::XmlElementReader;

// A value element <name v="..."/>. DualSPHysics reads only v; its own VRes template also writes
// value= once, so that spelling is taken too.
real valueOf(const XmlElementReader& r, const XMLElement* e) {
  r.checkAttributes(e, {"v", "value"});
  const bool v = r.has(e, "v"), value = r.has(e, "value");
  if (v && value) r.fail(e, "give either v or value, not both");
  if (!v && !value) r.fail(e, "missing attribute 'v'");
  return r.number(e, v ? "v" : "value");
}

// Each setting may appear once in its element: a second one is a copy-paste slip.
const XMLElement* once(const XmlElementReader& r, const XMLElement* e, const XMLElement*& seen) {
  if (seen)
    r.fail(e, "a second <" + std::string(e->Name()) + ">; the first is at line " +
                  std::to_string(seen->GetLineNum()));
  seen = e;
  return e;
}

real readBuffSizeH(const XmlElementReader& r, const XMLElement* e) {
  const real v = valueOf(r, e);
  r.require(e, v > 0, "buffsizeh must be > 0 (the buffer thickness in h)");
  return v;
}

// An unsupported DualSPHysics part of <vres>: warned about, not read.
XmlElementReader::Handler warnOf(XmlElementReader& r, const std::string& what) {
  return [&r, what](const XMLElement* e) { r.ignore(e, "vres " + what); };
}

// Appends the active <bufferbox> e (and its nested boxes) to boxes.
void readBox(XmlElementReader& r, const XMLElement* e, std::vector<VresBoxDef>& boxes) {
  r.checkAttributes(e, {"active"});
  if (!r.flag(e, "active", true)) return;
  VresBoxDef b;
  b.loc = r.loc(e);
  const XMLElement *ratio = nullptr, *point = nullptr, *size = nullptr, *end = nullptr, *buff = nullptr,
                   *overlap = nullptr;
  const auto corner = [&](const XMLElement*& slot) {
    return [&](const XMLElement* c) {
      once(r, c, slot);
      r.checkAttributes(c, {"x", "y", "z"});
    };
  };
  r.forChildren(
      e, {{"bufferbox", [&](const XMLElement* c) { readBox(r, c, b.children); }},
          {"dpratio",
           [&](const XMLElement* c) {
             b.dpRatio = valueOf(r, once(r, c, ratio));
             r.require(c, b.dpRatio > 1, "dpratio must be > 1 (dp of the box = parent dp / dpratio)");
           }},
          {"point", corner(point)},
          {"size", corner(size)},
          {"endpoint", corner(end)},
          {"buffsizeh", [&](const XMLElement* c) { b.buffSizeH = readBuffSizeH(r, once(r, c, buff)); }},
          {"overlappingh",
           [&](const XMLElement* c) {
             b.overlappingH = valueOf(r, once(r, c, overlap));
             r.require(c, b.overlappingH >= 0, "overlappingh must be >= 0");
           }},
          {"tracking", warnOf(r, "tracking")},
          {"transform", warnOf(r, "transform")},
          {"simulationdomain", warnOf(r, "simulationdomain")},
          {"extra", warnOf(r, "extra")}});
  r.require(e, ratio != nullptr, "missing element <dpratio>");
  r.require(e, point != nullptr, "missing element <point>");
  if (size && end)
    r.fail(e, "give the box extent with <size> (line " + std::to_string(size->GetLineNum()) +
                  ") or <endpoint> (line " + std::to_string(end->GetLineNum()) + "), not both");
  r.require(e, size != nullptr || end != nullptr, "missing element <size> or <endpoint>");
  b.point = r.xyz(point);
  b.size = size ? r.xyz(size) : r.xyz(end) - b.point;
  for (int a = 0; a < 3; ++a) {
    const char axis = "xyz"[a];
    if (component(b.size, a) < 0)
      r.fail(size ? size : end, size ? std::string("size.") + axis + " must be >= 0"
                                     : std::string("endpoint.") + axis + " is below point." + axis);
  }
  boxes.push_back(b);
}

}  // namespace

void readVresXml(XmlElementReader& r, const XMLElement* e, VresDef& out) {
  if (out.loc.line > 0) r.fail(e, "a second <vres>; the first is at line " + std::to_string(out.loc.line));
  r.checkAttributes(e, {"active"});
  out.loc = r.loc(e);
  if (!r.flag(e, "active", true)) return;
  const XMLElement* buff = nullptr;
  r.forChildren(
      e, {{"bufferbox", [&](const XMLElement* c) { readBox(r, c, out.boxes); }},
          {"buffsizeh", [&](const XMLElement* c) { out.buffSizeH = readBuffSizeH(r, once(r, c, buff)); }},
          {"simulationdomain", warnOf(r, "simulationdomain")},
          {"extra", warnOf(r, "extra")}});
  out.present = !out.boxes.empty();
  if (!out.present) r.ignore(e, "vres (no active <bufferbox>): the case runs at uniform resolution");
}

}  // namespace vrsph

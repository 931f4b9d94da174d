#include "case/BoundaryXml.h"

#include <string>

namespace vrsph {

using tinyxml2::XMLElement;
using xmlread::XmlElementReader;

namespace {

int axisOf(const XmlElementReader& r, const XMLElement* e, const char* name, int def) {
  if (!r.has(e, name)) return def;
  const std::string a = xmlread::lower(xmlread::trim(r.text(e, name)));
  if (a == "x") return 0;
  if (a == "y") return 1;
  if (a == "z") return 2;
  r.fail(e, "attribute " + std::string(name) + " must be x, y or z, got '" + a + "'");
}

int directionOf(const XmlElementReader& r, const XMLElement* e) {
  static const char* const kNames[] = {"right", "left", "back", "front", "top", "bottom"};
  const std::string d = xmlread::lower(xmlread::trim(r.text(e, "direction")));
  for (int k = 0; k < 6; ++k)
    if (d == kNames[k]) return k;
  r.fail(e,
         "direction must be one of right, left, back, front, top, bottom (the inflow direction, from "
         "the buffer into the fluid), got '" +
             d + "'");
}

void readImposeVelocity(XmlElementReader& r, const XMLElement* e, InoutZoneDef& z) {
  r.checkAttributes(e, {"mode"});
  z.velocityMode = r.integer(e, "mode", 0, 2);
  if (z.velocityMode == 0) {
    const XMLElement* v = r.requiredChild(e, "velocity");
    r.checkAttributes(v, {"v"});
    z.velValues = {r.number(v, "v")};
    z.velTimes = {0};
  } else if (z.velocityMode == 1) {
    const XMLElement* list = r.requiredChild(e, "velocitytimes");
    r.forChildren(list, {{"timevalue", [&](const XMLElement* tv) {
                            r.checkAttributes(tv, {"time", "v"});
                            const double t = r.number(tv, "time");
                            if (!z.velTimes.empty() && t <= z.velTimes.back())
                              r.fail(tv, "timevalue times must increase");
                            z.velTimes.push_back(t);
                            z.velValues.push_back(r.number(tv, "v"));
                          }}});
    r.require(list, !z.velTimes.empty(), "<velocitytimes> needs at least one <timevalue time= v=>");
  }
}

}  // namespace

void readBodiesXml(XmlElementReader& r, const XMLElement* e, std::vector<BodyDef>& out) {
  r.checkAttributes(e, {});
  r.forChildren(
      e,
      {{"body", [&](const XMLElement* b) {
          r.checkAttributes(b, {"mkbound", "refvelocity", "refdensity", "refarea", "dragaxis", "liftaxis"});
          BodyDef d;
          d.mkBound = r.integer(b, "mkbound", 0, 1000000);
          for (const BodyDef& o : out)
            if (o.mkBound == d.mkBound)
              r.fail(b, "mkbound " + std::to_string(d.mkBound) + " already has a <body>");
          d.refVelocity = r.number(b, "refvelocity");
          d.refArea = r.number(b, "refarea");
          d.refDensity = r.number(b, "refdensity", real(0));
          r.require(b, d.refVelocity > 0 && d.refArea > 0 && d.refDensity >= 0,
                    "refvelocity and refarea must be > 0, refdensity >= 0");
          d.dragAxis = axisOf(r, b, "dragaxis", 0);
          d.liftAxis = axisOf(r, b, "liftaxis", 2);
          r.require(b, d.dragAxis != d.liftAxis, "dragaxis and liftaxis must differ");
          r.forChildren(b, {{"center", [&](const XMLElement* c) {
                               r.checkAttributes(c, {"x", "y", "z"});
                               d.center = r.xyz(c);
                               d.centerGiven = true;
                             }}});
          d.loc = r.loc(b);
          out.push_back(d);
        }}});
}

void readInoutXml(XmlElementReader& r, const XMLElement* e, std::vector<InoutZoneDef>& out) {
  const auto zone = [&](const XMLElement* ze) {
    r.checkAttributes(ze, {"nonreflecting"});
    InoutZoneDef z;
    z.loc = r.loc(ze);
    z.nonReflecting = r.flag(ze, "nonreflecting", false);
    bool haveParticles = false;
    r.forChildren(ze, {{"particles",
                        [&](const XMLElement* p) {
                          r.checkAttributes(p, {"mkfluid", "direction"});
                          z.mkFluid = r.integer(p, "mkfluid", 0, 1000000);
                          z.direction = directionOf(r, p);
                          haveParticles = true;
                        }},
                       {"layers",
                        [&](const XMLElement* l) {
                          r.checkAttributes(l, {"value"});
                          z.layers = r.integer(l, "value", 1, 1000);
                        }},
                       {"imposevelocity", [&](const XMLElement* v) { readImposeVelocity(r, v, z); }},
                       {"imposerhop", [&](const XMLElement* d) {
                          r.checkAttributes(d, {"mode", "pressure"});
                          z.rhoMode = r.integer(d, "mode", 0, 2);
                          if (z.rhoMode == 1)
                            r.fail(d, "imposerhop mode 1 (hydrostatic) is not supported yet");
                          z.pressure = r.number(d, "pressure", real(0));
                        }}});
    r.require(ze, haveParticles, "missing <particles mkfluid= direction=>");
    for (const InoutZoneDef& o : out)
      if (o.mkFluid == z.mkFluid) r.fail(ze, "mkfluid " + std::to_string(z.mkFluid) + " already is a zone");
    r.require(ze, !z.nonReflecting || (z.velocityMode != 2 && z.rhoMode == 0),
              "a non-reflecting zone needs the far-field state: an imposed velocity (mode 0 or 1) and "
              "<imposerhop mode=\"0\">");
    r.require(ze, z.velocityMode != 2 || z.rhoMode != 2,
              "a zone needs an imposed velocity or an imposed density (both are extrapolated)");
    out.push_back(z);
  };
  // DualSPHysics's own form draws each zone (<inoutzone> with a <line>, <box> or <circle>) and has
  // global options; VRSPH's marks fluid the case already drew. Say so rather than name one child.
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string n = c->Name();
    if (n == "inoutzone" || n == "memoryresize" || n == "useboxlimit" || n == "determlimit" ||
        n == "extrapolatemode" || n == "refillingrate")
      r.fail(c,
             "this is DualSPHysics's <inout> form (<inoutzone> drawing its own zone), which VRSPH does not "
             "read; VRSPH's <inout> holds <zone2d> or <zone3d> with <particles mkfluid= direction=> naming "
             "fluid the case draws, <layers>, <imposevelocity>, <imposerhop> (README, \"Open boundaries\")");
  }
  r.checkAttributes(e, {});
  r.forChildren(e, {{"zone2d", zone}, {"zone3d", zone}});
  r.require(e, !out.empty(), "<inout> has no zone");
}

}  // namespace vrsph

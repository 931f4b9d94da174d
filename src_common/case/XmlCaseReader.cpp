// Reader of DualSPHysics-style case XML (TinyXML2). Every value is checked where it is read, so
// that an error points at the element that holds it; cross-field rules are left to the generator.
#include "case/XmlCaseReader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "case/BoundaryXml.h"
#include "case/ProbesXml.h"
#include "case/VresXml.h"
#include "case/XmlElementReader.h"

namespace vrsph {
namespace {

using namespace xmlread;

// Reads one <simulationdomain> bound: "default", "default - 0.1" or "default - 10%" (posmin),
// "default + 0.1" or "default + 10%" (posmax), or a number. As in DualSPHysics, the sign must
// grow the domain (an inward one is refused) and the increment is kept with its sign.
DomainBound parseDomainBound(const XmlElementReader& r, const XMLElement* e, const char* axis, bool isMin) {
  DomainBound b;
  if (!r.has(e, axis)) return b;
  const std::string raw = r.text(e, axis);
  const std::string s = trim(raw);
  const char* const grow = isMin ? "-" : "+";
  const auto bad = [&]() {
    r.fail(e, "bad domain value '" + raw + "' for attribute " + axis + "; expected default, default " + grow +
                  " X, default " + grow + " X% or a number");
  };
  if (lower(s).rfind("default", 0) != 0) {
    b.useDefault = false;
    if (!parseNumber(s, b.value)) bad();
    return b;
  }
  std::string rest = trim(s.substr(7));
  if (rest.empty()) return b;
  if (rest[0] != '+' && rest[0] != '-') bad();
  const real sign = rest[0] == '-' ? -1 : 1;
  if ((sign < 0) != isMin)
    r.fail(e, "domain value '" + raw + "' for attribute " + axis + " would shrink the domain; " +
                  (isMin ? "posmin" : "posmax") + " grows it with 'default " + grow + " X'");
  rest = trim(rest.substr(1));
  if (!rest.empty() && rest.back() == '%') {
    b.percent = true;
    rest = trim(rest.substr(0, rest.size() - 1));
  }
  if (rest.empty() || rest[0] == '-' || rest[0] == '+' || !parseNumber(rest, b.value)) bad();
  b.value *= sign;
  return b;
}

class CaseReader {
 public:
  CaseReader(const std::string& path, CaseDef& def) : r_(path, def.warnings), def_(def) {}

  void readCase(const XMLElement* root) {
    if (std::string(root->Name()) != "case") r_.fail(root, "root element must be <case>");
    bool haveCasedef = false;
    r_.forChildren(root, {{"casedef",
                           [&](const XMLElement* e) {
                             haveCasedef = true;
                             readCasedef(e);
                           }},
                          {"execution", [&](const XMLElement* e) { readExecution(e); }}});
    if (!haveCasedef) r_.fail(root, "missing element <casedef>");
    Parameters& p = def_.params;
    if (p.visco == 0) p.viscoType = ViscoType::None;
    if (p.rhopOutMin >= p.rhopOutMax) throw CaseError(paramsLoc_, "RhopOutMin must be below RhopOutMax");
  }

 private:
  void readCasedef(const XMLElement* casedef) {
    bool haveGeometry = false;
    r_.forChildren(casedef, {{"constantsdef", [&](const XMLElement* e) { readConstants(e); }},
                             {"mkconfig",
                              [&](const XMLElement* e) {
                                r_.checkAttributes(e, {"boundcount", "fluidcount"});
                                if (r_.has(e, "boundcount")) r_.integer(e, "boundcount", 0, 1 << 20);
                                if (r_.has(e, "fluidcount")) r_.integer(e, "fluidcount", 0, 1 << 20);
                                // The output's mk is the case's own mkfluid / mkbound, not
                                // DualSPHysics's global MK; fluid orientation is not kept.
                                r_.forChildren(e, {{"mkorientfluid", r_.ignorer("mkconfig mkorientfluid")}});
                              }},
                             {"geometry",
                              [&](const XMLElement* e) {
                                haveGeometry = true;
                                readGeometry(e);
                              }},
                             {"initials", [&](const XMLElement* e) { readInitials(e); }},
                             {"normals", [&](const XMLElement* e) { readNormals(e); }},
                             {"vres", [&](const XMLElement* e) { readVresXml(r_, e, def_.vres); }},
                             {"motion", r_.ignorer()},
                             {"floatings", r_.ignorer()},
                             {"properties", r_.ignorer()}});
    if (!haveGeometry) r_.fail(casedef, "missing element <geometry>");
  }

  /// <normals>: <geometryfile file=> (legacy .vtk or .vtp polydata; [CaseName] is the case file's
  /// stem without "_Def", a relative path is taken from the case file's folder) and <distanceh>.
  void readNormals(const XMLElement* ne) {
    r_.checkAttributes(ne, {"active"});
    if (!r_.flag(ne, "active", true)) return;
    NormalsDef& n = def_.normals;
    n.loc = r_.loc(ne);
    bool haveFile = false;
    r_.forChildren(ne, {{"distanceh",
                         [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"value"});
                           n.distanceH = r_.number(e, "value");
                           r_.require(e, n.distanceH > 0, "value must be > 0");
                         }},
                        {"geometryfile", [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"file"});
                           std::string f = r_.text(e, "file");
                           std::string name = def_.name;
                           if (name.size() > 4 && name.compare(name.size() - 4, 4, "_Def") == 0)
                             name.resize(name.size() - 4);
                           for (std::size_t at; (at = f.find("[CaseName]")) != std::string::npos;)
                             f.replace(at, 10, name);
                           std::filesystem::path path(f);
                           if (path.is_relative())
                             path = std::filesystem::path(def_.file).parent_path() / path;
                           r_.require(e, std::filesystem::is_regular_file(path),
                                      "geometry file '" + path.string() + "' not found");
                           n.geometryFile = path.string();
                           n.loc = r_.loc(e);
                           haveFile = true;
                         }}});
    if (!haveFile)
      r_.warn(ne, "<normals> without <geometryfile>: the mDBC normals come from the drawing commands");
  }

  void readConstants(const XMLElement* cd) {
    Constants& c = def_.constants;
    c.loc = r_.loc(cd);
    const auto positive = [&](real& v) {
      return [&](const XMLElement* e) {
        r_.checkAttributes(e, {"value"});
        v = r_.number(e, "value");
        r_.require(e, v > 0, "value must be > 0");
      };
    };
    // Given (auto="false") values must be positive; auto ones are computed later.
    const auto autoValue = [&](real& v, bool& isAuto, bool allowZero) {
      return [&, allowZero](const XMLElement* e) {
        r_.valueAuto(e, v, isAuto);
        if (!isAuto)
          r_.require(e, allowZero ? v >= 0 : v > 0, allowZero ? "value must be >= 0" : "value must be > 0");
      };
    };
    r_.forChildren(cd, {{"lattice",
                         [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"bound", "fluid"});
                           for (const char* a : {"bound", "fluid"}) {
                             if (r_.has(e, a) && r_.integer(e, a, 1, 2) != 1)
                               r_.fail(e, std::string("lattice ") + a +
                                              "=2 (body-centred) is not supported; use 1 (cubic)");
                           }
                         }},
                        {"gravity",
                         [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"x", "y", "z"});
                           c.gravity = r_.xyz(e);
                         }},
                        {"rhop0", positive(c.rho0)},
                        {"rhopgradient",
                         [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"value"});
                           c.rhopGradient = r_.integer(e, "value", 1, 3);
                         }},
                        {"hswl", autoValue(c.hswl, c.hswlAuto, true)},
                        {"gamma", positive(c.gamma)},
                        {"speedsystem", autoValue(c.speedSystem, c.speedSystemAuto, true)},
                        {"coefsound", positive(c.coefSound)},
                        {"speedsound", autoValue(c.speedSound, c.speedSoundAuto, false)},
                        {"coefh", positive(c.coefh)},
                        {"hdp", positive(c.hdp)},
                        {"cflnumber",
                         [&](const XMLElement* e) {
                           r_.checkAttributes(e, {"value"});
                           c.cflNumber = r_.number(e, "value");
                           r_.require(e, c.cflNumber > 0 && c.cflNumber <= 1, "cflnumber must be in (0, 1]");
                         }},
                        {"h", autoValue(c.h, c.hAuto, false)},
                        {"b", autoValue(c.b, c.bAuto, false)},
                        {"massbound", autoValue(c.massBound, c.massBoundAuto, false)},
                        {"massfluid", autoValue(c.massFluid, c.massFluidAuto, false)},
                        {"eps", r_.ignorer("constantsdef/eps (XSPH)")}});
  }

  void readGeometry(const XMLElement* geo) {
    bool haveDefinition = false, haveCommands = false;
    r_.forChildren(
        geo, {{"definition",
               [&](const XMLElement* e) {
                 haveDefinition = true;
                 readDefinition(e);
               }},
              {"commands", [&](const XMLElement* e) {
                 haveCommands = true;
                 r_.forChildren(
                     e, {{"mainlist", [&](const XMLElement* m) { readMainlist(m); }},
                         {"list", r_.unsupported("(named command lists) is not supported yet"), false}});
               }}});
    if (!haveDefinition) r_.fail(geo, "missing element <definition>");
    if (!haveCommands) r_.fail(geo, "missing element <commands>");
  }

  void readDefinition(const XMLElement* e) {
    r_.checkAttributes(e, {"dp"});
    def_.dp = r_.number(e, "dp");
    r_.require(e, def_.dp > 0, "dp must be > 0");
    def_.definitionLoc = r_.loc(e);
    r_.forChildren(e, {{"pointmin", [](const XMLElement*) {}}, {"pointmax", [](const XMLElement*) {}}});
    def_.pointMin = r_.xyzChild(e, "pointmin");
    def_.pointMax = r_.xyzChild(e, "pointmax");
    for (int a = 0; a < 3; ++a) {
      if (component(def_.pointMax, a) < component(def_.pointMin, a))
        r_.fail(e, std::string("pointmax.") + "xyz"[a] + " is below pointmin." + "xyz"[a]);
    }
    def_.dim = def_.pointMin.y == def_.pointMax.y ? 2 : 3;
  }

  GeoCommand command(const XMLElement* e, GeoCommandKind kind) const {
    GeoCommand c;
    c.kind = kind;
    c.loc = r_.loc(e);
    return c;
  }

  // point/size children of drawbox and fillbox; the size must span something.
  void readBoxGeometry(const XMLElement* e, GeoCommand& c) const {
    c.point = r_.xyzChild(e, "point");
    c.size = r_.xyzChild(e, "size");
    const Real3 s = c.size;
    r_.require(e, s.x >= 0 && s.y >= 0 && s.z >= 0, "size must be >= 0 on every axis");
    r_.require(e, s.x > 0 || s.y > 0 || s.z > 0, "size must not be zero on every axis");
  }

  void readMainlist(const XMLElement* list) {
    auto& cmds = def_.commands;
    const auto setMk = [&](GeoCommandKind kind) {
      return [&, kind](const XMLElement* e) {
        r_.checkAttributes(e, {"mk"});
        GeoCommand c = command(e, kind);
        c.mk = r_.integer(e, "mk", 0, 1000000);
        cmds.push_back(c);
      };
    };
    const auto notYet = r_.unsupported("is a DualSPHysics command that VRSPH does not support yet");
    r_.forChildren(
        list, {{"setshapemode", r_.ignorer()},
               {"setdrawmode",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"mode"});
                  GeoCommand c = command(e, GeoCommandKind::SetDrawMode);
                  const std::string m = lower(trim(r_.text(e, "mode")));
                  if (m == "full")
                    c.mode = DrawMode::Full;
                  else if (m == "solid")
                    c.mode = DrawMode::Solid;
                  else if (m == "face")
                    c.mode = DrawMode::Face;
                  else if (m == "wire")
                    c.mode = DrawMode::Wire;
                  else
                    r_.fail(e, "bad draw mode '" + m + "'; expected one of: full, solid, face, wire");
                  cmds.push_back(c);
                }},
               {"setmkfluid", setMk(GeoCommandKind::SetMkFluid)},
               {"setmkbound", setMk(GeoCommandKind::SetMkBound)},
               {"setmkvoid",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {});
                  cmds.push_back(command(e, GeoCommandKind::SetMkVoid));
                }},
               {"drawbox",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"objname"});
                  GeoCommand c = command(e, GeoCommandKind::DrawBox);
                  r_.forChildren(e, {{"boxfill", [&](const XMLElement* f) { c.faces = parseBoxFill(f); }},
                                     {"point", [](const XMLElement*) {}},
                                     {"size", [](const XMLElement*) {}}});
                  readBoxGeometry(e, c);
                  cmds.push_back(c);
                }},
               {"fillbox",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"x", "y", "z", "objname"});
                  GeoCommand c = command(e, GeoCommandKind::FillBox);
                  c.seed = r_.xyz(e);
                  r_.forChildren(e, {{"modefill",
                                      [&](const XMLElement* f) {
                                        const std::string m = trim(f->GetText() ? f->GetText() : "");
                                        if (lower(m) != "void")
                                          r_.fail(f, "modefill '" + m + "' is not supported; expected void");
                                      }},
                                     {"point", [](const XMLElement*) {}},
                                     {"size", [](const XMLElement*) {}}});
                  readBoxGeometry(e, c);
                  cmds.push_back(c);
                }},
               {"drawcylinder",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"radius", "objname"});
                  GeoCommand c = command(e, GeoCommandKind::DrawCylinder);
                  c.radius = r_.number(e, "radius");
                  r_.require(e, c.radius > 0, "radius must be > 0");
                  int n = 0;
                  r_.forChildren(e, {{"point", [&](const XMLElement* p) {
                                        r_.checkAttributes(p, {"x", "y", "z"});
                                        if (n >= 2) r_.fail(p, "<drawcylinder> takes exactly two <point>");
                                        (n++ == 0 ? c.point : c.point2) = r_.xyz(p);
                                      }}});
                  r_.require(e, n == 2, "<drawcylinder> needs two <point> elements (the ends of its axis)");
                  r_.require(e, norm(c.point2 - c.point) > 0, "the two points of <drawcylinder> coincide");
                  cmds.push_back(c);
                }},
               {"drawsphere",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"radius", "objname"});
                  GeoCommand c = command(e, GeoCommandKind::DrawSphere);
                  c.radius = r_.number(e, "radius");
                  r_.require(e, c.radius > 0, "radius must be > 0");
                  r_.forChildren(e, {{"point", [](const XMLElement*) {}}});
                  c.point = r_.xyzChild(e, "point");
                  cmds.push_back(c);
                }},
               {"shapeout",
                [&](const XMLElement* e) {
                  r_.checkAttributes(e, {"file", "reset"});
                  GeoCommand c = command(e, GeoCommandKind::ShapeOut);
                  if (r_.has(e, "file")) c.file = r_.text(e, "file");
                  cmds.push_back(c);
                }},
               {"setfrdrawmode", r_.ignorer()},
               {"move", notYet, false},
               {"rotate", notYet, false},
               {"rotateline", notYet, false},
               {"scale", notYet, false},
               {"matrixreset", notYet, false},
               {"matrixsave", notYet, false},
               {"matrixload", notYet, false},
               {"drawpoint", notYet, false},
               {"drawpoints", notYet, false},
               {"drawline", notYet, false},
               {"drawtriangle", notYet, false},
               {"drawpyramid", notYet, false},
               {"drawprism", notYet, false},
               {"drawbeach", notYet, false},
               {"drawfilestl", notYet, false},
               {"drawfileply", notYet, false},
               {"drawfilevtk", notYet, false},
               {"drawextrude", notYet, false},
               {"drawpolygon", notYet, false},
               {"fillpoint", notYet, false},
               {"redraw", notYet, false},
               {"redrawnear", notYet, false},
               {"runlist", notYet, false}});
  }

  unsigned parseBoxFill(const XMLElement* e) const {
    const std::string t = lower(trim(e->GetText() ? e->GetText() : ""));
    if (t == "solid") return kFaceSolid;
    if (t == "all") return kFaceAll;
    unsigned faces = 0;
    std::size_t start = 0;
    while (start <= t.size()) {
      const std::size_t bar = std::min(t.find('|', start), t.size());
      const std::string f = trim(t.substr(start, bar - start));
      static const std::map<std::string, unsigned> kFaces = {{"bottom", kFaceBottom}, {"top", kFaceTop},
                                                             {"left", kFaceLeft},     {"right", kFaceRight},
                                                             {"front", kFaceFront},   {"back", kFaceBack}};
      const auto it = kFaces.find(f);
      if (it == kFaces.end())
        r_.fail(e, "bad boxfill '" + f +
                       "'; expected solid or faces joined by |: bottom, top, left, right, front, back");
      faces |= it->second;
      start = bar + 1;
    }
    return faces;
  }

  void readInitials(const XMLElement* in) {
    Initials& ini = def_.initials;
    r_.forChildren(
        in,
        {{"velocity",
          [&](const XMLElement* e) {
            r_.checkAttributes(e, {"mkfluid", "x", "y", "z", "active"});
            if (!r_.flag(e, "active", true)) return;
            VelocityInit v;
            v.mkFluid = r_.integer(e, "mkfluid", 0, 1000000);
            v.velocity = Real3{r_.number(e, "x", 0.0), r_.number(e, "y", 0.0), r_.number(e, "z", 0.0)};
            v.loc = r_.loc(e);
            std::optional<Real3> direction;
            std::optional<real> speed;
            const auto profile = [&](const XMLElement* c) {
              r_.fail(c, std::string("<") + c->Name() +
                             "> (a linear or parabolic velocity profile) is not supported; use <velocity v=> "
                             "with <direction> for a uniform one");
            };
            r_.forChildren(
                e,
                {{"onlypos",
                  [&](const XMLElement* o) {
                    r_.checkAttributes(o, {});
                    bool lo = false, hi = false;
                    const auto corner = [&](Real3& x, bool& seen) {
                      return [&](const XMLElement* q) {
                        r_.checkAttributes(q, {"x", "y", "z"});
                        x = r_.xyz(q);
                        seen = true;
                      };
                    };
                    r_.forChildren(o, {{"posmin", corner(v.posMin, lo)}, {"posmax", corner(v.posMax, hi)}});
                    r_.require(o, lo && hi, "<onlypos> needs <posmin> and <posmax>");
                    v.onlyPos = true;
                  }},
                 {"direction",
                  [&](const XMLElement* d) {
                    r_.checkAttributes(d, {"x", "y", "z"});
                    direction = r_.xyz(d);
                    r_.require(d, norm(*direction) > 0, "the direction must not be zero");
                  }},
                 {"velocity",
                  [&](const XMLElement* s) {
                    r_.checkAttributes(s, {"v"});
                    speed = r_.number(s, "v");
                  }},
                 {"velocity2", profile},
                 {"velocity3", profile}});
            if (direction || speed) {
              r_.require(e, direction && speed,
                         "a velocity profile needs both <direction> and <velocity v=>");
              r_.require(e, !r_.has(e, "x") && !r_.has(e, "y") && !r_.has(e, "z"),
                         "give the velocity either as x, y, z or as <direction> and <velocity v=>, not both");
              v.velocity = *direction * (*speed / norm(*direction));
            }
            ini.velocities.push_back(v);
          }},
         {"taylorgreen", [&](const XMLElement* e) {
            r_.checkAttributes(e, {"mkfluid", "u0", "length"});
            TaylorGreenInit& tg = ini.taylorGreen;
            if (tg.enabled) r_.fail(e, "only one <taylorgreen> is allowed");
            tg.enabled = true;
            tg.mkFluid = r_.has(e, "mkfluid") ? r_.integer(e, "mkfluid", 0, 1000000) : 0;
            tg.u0 = r_.number(e, "u0");
            tg.length = r_.number(e, "length");
            r_.require(e, tg.length > 0, "length must be > 0");
            tg.loc = r_.loc(e);
          }}});
  }

  void readExecution(const XMLElement* ex) {
    r_.forChildren(ex, {{"special", [&](const XMLElement* sp) { readSpecial(sp); }},
                        {"parameters", [&](const XMLElement* e) { readParameters(e); }},
                        {"lts", [&](const XMLElement* e) { readLts(e); }}});
  }

  /// <lts active="true" levelrule="round|floor" maxleveldiff="1" maxlevel="8" repeatmargin="1.25" />
  void readLts(const XMLElement* e) {
    r_.checkAttributes(e, {"active", "levelrule", "maxleveldiff", "maxlevel", "repeatmargin", "comment"});
    LtsDef& l = def_.lts;
    l.loc = r_.loc(e);
    l.active = r_.flag(e, "active", true);
    if (r_.has(e, "levelrule")) {
      const std::string rule = lower(trim(r_.text(e, "levelrule")));
      if (rule == "round")
        l.rule = LevelRule::Round;
      else if (rule == "floor")
        l.rule = LevelRule::Floor;
      else
        r_.fail(e, "bad levelrule '" + r_.text(e, "levelrule") + "'; expected round or floor");
    }
    if (r_.has(e, "maxleveldiff")) l.maxLevelDiff = r_.integer(e, "maxleveldiff", 1, 8);
    if (r_.has(e, "maxlevel")) l.maxLevel = r_.integer(e, "maxlevel", 0, 16);
    if (r_.has(e, "repeatmargin")) {
      l.repeatMargin = r_.number(e, "repeatmargin");
      r_.require(e, l.repeatMargin >= 1, "repeatmargin must be >= 1 (a factor on the stable step)");
    }
  }

  /// <special>: the VRSPH sections are read by their own files (case/*Xml.cpp); other
  /// DualSPHysics specials are ignored with a warning.
  void readSpecial(const XMLElement* sp) {
    for (const XMLElement* c = sp->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (isComment(c)) continue;
      const std::string name = c->Name();
      if (name == "probes")
        readProbesXml(r_, c, def_.probes);
      else if (name == "forces")
        readBodiesXml(r_, c, def_.bodies);
      else if (name == "inout")
        readInoutXml(r_, c, def_.inout);
      else
        r_.ignore(c, "special/" + name);
    }
  }

  void readParameters(const XMLElement* ps);
  void readParameter(const XMLElement* e);

  XmlElementReader r_;
  CaseDef& def_;
  SourceLoc paramsLoc_;
  std::set<std::string> keysSeen_;  // <parameter> keys given, for the defaults' warnings
};

void CaseReader::readParameters(const XMLElement* ps) {
  paramsLoc_ = r_.loc(ps);
  r_.forChildren(
      ps, {{"parameter", [&](const XMLElement* e) { readParameter(e); }},
           {"simulationdomain", [&](const XMLElement* e) {
              DomainSpec& d = def_.params.domain;
              d.loc = r_.loc(e);
              const auto bounds = [&](std::array<DomainBound, 3>& b, bool isMin) {
                return [&, isMin](const XMLElement* p) {
                  r_.checkAttributes(p, {"x", "y", "z"});
                  for (int a = 0; a < 3; ++a)
                    b[a] = parseDomainBound(r_, p, a == 0 ? "x" : a == 1 ? "y" : "z", isMin);
                };
              };
              r_.forChildren(e, {{"posmin", bounds(d.posMin, true)}, {"posmax", bounds(d.posMax, false)}});
            }}});
  // Keys whose absence DualSPHysics treats otherwise (a default of its own, or an error): the
  // value used here is said, so that a case written for it does not change silently.
  const Parameters d;
  const std::pair<const char*, std::string> defaults[] = {
      {"StepAlgorithm", "2 (symplectic); DualSPHysics's default is 1 (Verlet)"},
      {"Visco", std::to_string(d.visco) + "; DualSPHysics requires it"},
      {"TimeMax", std::to_string(d.timeMax) + " s; DualSPHysics requires it"},
      {"TimeOut", std::to_string(d.timeOut) + " s; DualSPHysics requires it"}};
  for (const auto& [key, what] : defaults)
    if (!keysSeen_.count(key))
      r_.warn(ps, std::string("parameter ") + key + " not given: VRSPH uses " + what);
}

void CaseReader::readParameter(const XMLElement* e) {
  r_.checkAttributes(e, {"key", "value"});
  const std::string key = r_.text(e, "key");
  keysSeen_.insert(key);
  if (!key.empty() && key[0] == '#') {  // DualSPHysics's way of commenting a key out: it never asks for it
    r_.ignore(e, "parameter " + key + " (commented out)");
    return;
  }
  const std::string ctx = " of parameter " + key;
  Parameters& p = def_.params;
  const auto num = [&]() { return r_.number(e, "value", ctx); };
  const auto nonNeg = [&]() {
    const real v = num();
    r_.require(e, v >= 0, "parameter " + key + " must be >= 0");
    return v;
  };
  const auto positive = [&]() {
    const real v = num();
    r_.require(e, v > 0, "parameter " + key + " must be > 0");
    return v;
  };
  const auto integer = [&](int lo, int hi) { return r_.integer(e, "value", lo, hi, ctx); };
  using Setter = std::function<void()>;
  const std::map<std::string, Setter> keys = {
      {"StepAlgorithm", [&] { p.stepAlgorithm = static_cast<StepAlgorithm>(integer(1, 2)); }},
      {"VerletSteps", [&] { p.verletSteps = integer(1, 1 << 30); }},
      {"Kernel", [&] { p.kernel = static_cast<KernelType>(integer(1, 2)); }},
      {"ViscoTreatment",
       [&] {
         // DualSPHysics: 1 artificial, 2 laminar + SPS, 3 laminar (JSph::LoadConfigParameters).
         const int v = integer(1, 3);
         if (v == 2)
           r_.warn(e,
                   "ViscoTreatment 2 is DualSPHysics's laminar + SPS; VRSPH has no SPS turbulence model and "
                   "runs it as laminar (ViscoTreatment 3)");
         p.viscoType = v == 1 ? ViscoType::Artificial : ViscoType::Laminar;
       }},
      {"Visco", [&] { p.visco = nonNeg(); }},
      {"ViscoBoundFactor", [&] { p.viscoBoundFactor = nonNeg(); }},
      {"WallNoSlip", [&] { p.wallNoSlip = integer(0, 1) == 1; }},        // VRSPH extension
      {"BackgroundPressure", [&] { p.backgroundPressure = nonNeg(); }},  // VRSPH extension
      {"ShiftingModel", [&] { p.shiftModel = integer(0, 1); }},          // VRSPH extension
      {"PartsOutMax",
       [&] {
         p.partsOutMax = nonNeg();
         if (p.partsOutMax > 1) r_.fail(e, "PartsOutMax is a fraction of the fluid particles, in [0, 1]");
       }},
      {"DensityDT", [&] { p.densityDT = static_cast<DensityDiffusionType>(integer(0, 3)); }},
      {"DensityDTvalue", [&] { p.densityDTValue = nonNeg(); }},
      {"DeltaSPH",  // DualSPHysics 4 spelling of Molteni-Colagrossi diffusion
       [&] {
         p.densityDTValue = nonNeg();
         p.densityDT = p.densityDTValue > 0 ? DensityDiffusionType::Molteni : DensityDiffusionType::None;
       }},
      {"Shifting", [&] { p.shifting = static_cast<ShiftingMode>(integer(0, 3)); }},
      {"ShiftCoef", [&] { p.shiftCoef = num(); }},
      {"ShiftTFS", [&] { p.shiftTFS = nonNeg(); }},
      {"Boundary", [&] { p.boundary = integer(1, 2) == 2 ? BoundaryMethod::MDBC : BoundaryMethod::DBC; }},
      {"SlipMode", [&] { p.slipMode = integer(1, 3); }},
      {"TimeMax", [&] { p.timeMax = positive(); }},
      {"TimeOut", [&] { p.timeOut = positive(); }},
      {"RhopOutMin", [&] { p.rhopOutMin = num(); }},
      {"RhopOutMax", [&] { p.rhopOutMax = num(); }},
      {"DtIni",
       [&] {
         p.dtIni = nonNeg();
         r_.warn(e,
                 "parameter DtIni is read but not applied: the first step's dt comes from the stability "
                 "criteria of the initial state");
       }},
      {"DtMin", [&] { p.dtMin = nonNeg(); }},
      {"DtFixed", [&] { p.dtFixed = nonNeg(); }},
      {"CoefDtMin", [&] { p.coefDtMin = nonNeg(); }},
      {"CFLnumber",
       [&] {
         def_.constants.cflNumber = num();
         r_.require(e, def_.constants.cflNumber > 0 && def_.constants.cflNumber <= 1,
                    "CFLnumber must be in (0, 1]");
       }},
      {"IncZ",  // old DualSPHysics: grow the domain upwards by a fraction of its height
       [&] {
         p.domain.posMax[2] = DomainBound{true, nonNeg() * 100, true};
       }},
      // VRSPH spellings of DualSPHysics's -vres_order, -vres_method, -vres_threshold options.
      {"VResOrder", [&] { def_.vres.order = integer(0, 2); }},
      {"VResMidStepRefill", [&] { def_.vres.midStepRefill = integer(0, 1) == 1; }},
      // Read and checked, not applied: the correction is Liu-Liu's, trusted where |det| >= 1e-3
      // (physics/PointInterpolation.h), so a case is told rather than silently run otherwise.
      {"VResMethod",
       [&] {
         def_.vres.method = static_cast<VresMethod>(integer(0, 1));
         r_.warn(e, "parameter VResMethod is read but not applied (the Liu-Liu correction is used)");
       }},
      {"VResThreshold",
       [&] {
         def_.vres.threshold = positive();
         r_.warn(e,
                 "parameter VResThreshold is read but not applied (the correction is trusted where |det| >= "
                 "1e-3)");
       }},
      {"DtFixedFile",
       [&] {
         if (lower(trim(r_.text(e, "value"))) != "none") r_.ignore(e, "parameter DtFixedFile");
       }},
  };
  // Harmless here: double positions are the default.
  static const char* const kHarmless[] = {"SavePosDouble", "PosDouble", "WrnPartsOut"};
  static const char* const kIgnored[] = {
      "RigidAlgorithm", "FtPause", "FtIgnoreRadius", "DtAllParticles", "MinFluidStop", "NstepsBreak",
      "SvTimers", "DomainFixed", "DomainFixedXmin", "DomainFixedXmax", "DomainFixedYmin", "DomainFixedYmax",
      "DomainFixedZmin", "DomainFixedZmax",
      // mDBC options of DualSPHysics this mDBC does not have (NoPenetration changes its physics).
      "NoPenetration", "MdbcFastSingle", "MdbcThreshold"};
  if (const auto it = keys.find(key); it != keys.end()) {
    it->second();
    return;
  }
  // XPeriodicIncY and kin: the first letter is the periodic axis.
  if (key.size() == 13 && key.compare(1, 11, "PeriodicInc") == 0 && key[0] >= 'X' && key[0] <= 'Z' &&
      key[12] >= 'X' && key[12] <= 'Z' && key[0] != key[12]) {
    p.periodic[key[0] - 'X'] = true;
    if (num() != 0) r_.fail(e, "periodic increments not supported (" + key + " must be 0)");
    return;
  }
  const auto in = [&](const auto& list) {
    return std::any_of(std::begin(list), std::end(list), [&](const char* k) { return key == k; });
  };
  if (in(kHarmless)) return;
  // VResFast (-vres_fast, single or double interpolation) does not apply: precision follows the
  // build. Other VRes keys only warn, in case a DualSPHysics version has them.
  if (in(kIgnored) || key.rfind("VRes", 0) == 0) {
    r_.ignore(e, "parameter " + key);
    return;
  }
  std::string expected;
  for (const auto& kv : keys) expected += (expected.empty() ? "" : ", ") + kv.first;
  r_.fail(e,
          "unknown parameter key '" + key + "'; expected one of: " + expected +
              ", XPeriodicIncY, XPeriodicIncZ, YPeriodicIncX, YPeriodicIncZ, ZPeriodicIncX, ZPeriodicIncY");
}

}  // namespace

CaseDef readCaseXml(const std::string& path) {
  CaseDef def;
  def.file = path;
  def.name = std::filesystem::path(path).stem().string();
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError err = doc.LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
    throw CaseError(SourceLoc{path, 0, ""}, "cannot open the case file");
  if (err != tinyxml2::XML_SUCCESS)
    throw CaseError(SourceLoc{path, doc.ErrorLineNum(), ""},
                    std::string("XML syntax error: ") + doc.ErrorStr());
  if (!doc.RootElement()) throw CaseError(SourceLoc{path, 0, ""}, "the file has no root element");
  try {
    CaseReader(path, def).readCase(doc.RootElement());
  } catch (CaseError& e) {
    e.setWarnings(def.warnings);
    throw;
  }
  return def;
}

}  // namespace vrsph

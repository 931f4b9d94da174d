// Element-level reading of a case XML (TinyXML2): strict numbers, allowed attributes, child
// dispatch with "expected one of" errors, warnings for ignored elements. Used by XmlCaseReader.cpp.
#pragma once
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "case/CaseError.h"

namespace vrsph::xmlread {

using tinyxml2::XMLElement;
using Names = std::initializer_list<const char*>;

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Strict: the whole trimmed text must be one finite number ("1.2.3", "abc", "" are rejected).
// from_chars, unlike strtod, ignores the locale, so "0.5" reads the same everywhere.
inline bool parseNumber(const std::string& text, real& out) {
  const std::string s = trim(text);
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') {
    ++b;
    if (b != e && *b == '-') return false;
  }
  if (b == e) return false;
  double v = 0;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return false;
  out = static_cast<real>(v);
  return true;
}

inline bool isComment(const XMLElement* e) {
  return e->Name()[0] == '_';
}

// Reads elements of one file; every problem becomes a CaseError pointing at its element.
class XmlElementReader {
 public:
  using Handler = std::function<void(const XMLElement*)>;
  struct Entry {
    const char* name;
    Handler handle;
    bool listed = true;  // named in "expected one of" (false for known-but-unsupported names)
  };

  XmlElementReader(const std::string& file, std::vector<std::string>& warnings)
      : file_(file), warnings_(warnings) {}

  SourceLoc loc(const XMLElement* e) const { return SourceLoc{file_, e->GetLineNum(), e->Name()}; }
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    throw CaseError(loc(e), what);
  }
  void warn(const XMLElement* e, const std::string& what) {
    warnings_.push_back(what + " (" + file_ + ":" + std::to_string(e->GetLineNum()) + ")");
  }
  void ignore(const XMLElement* e, const std::string& what = "") {
    warn(e, "ignored: " + (what.empty() ? std::string(e->Name()) : what));
  }
  Handler ignorer(const std::string& what = "") {
    return [this, what](const XMLElement* e) { ignore(e, what); };
  }
  Handler unsupported(const std::string& what) {
    return [this, what](const XMLElement* e) { fail(e, "<" + std::string(e->Name()) + "> " + what); };
  }

  // Runs the handler of every child of parent by name; `_name` children are comments.
  void forChildren(const XMLElement* parent, std::initializer_list<Entry> entries) const {
    for (const XMLElement* c = parent->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (isComment(c)) continue;
      const auto it = std::find_if(entries.begin(), entries.end(),
                                   [&](const Entry& en) { return std::string(en.name) == c->Name(); });
      if (it != entries.end()) {
        it->handle(c);
        continue;
      }
      std::string expected;
      for (const Entry& en : entries) {
        if (!en.listed) continue;
        expected += (expected.empty() ? "" : ", ") + std::string("<") + en.name + ">";
      }
      fail(c, "unknown element <" + std::string(c->Name()) + "> in <" + parent->Name() +
                  ">; expected one of: " + expected);
    }
  }

  const XMLElement* requiredChild(const XMLElement* parent, const char* name) const {
    if (const XMLElement* c = parent->FirstChildElement(name)) return c;
    fail(parent, "missing element <" + std::string(name) + ">");
  }

  // Attributes other than `allowed` (and comment, units_comment) are errors: they are typos.
  void checkAttributes(const XMLElement* e, Names allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string n = a->Name();
      if (n == "comment" || n == "units_comment") continue;
      if (std::any_of(allowed.begin(), allowed.end(), [&](const char* s) { return n == s; })) continue;
      std::string list;
      for (const char* s : allowed) list += (list.empty() ? "" : ", ") + std::string(s);
      fail(e, "unknown attribute '" + n + "'; expected " + (list.empty() ? "none" : "one of: " + list));
    }
  }

  bool has(const XMLElement* e, const char* name) const { return e->Attribute(name) != nullptr; }

  std::string text(const XMLElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, "missing attribute '" + std::string(name) + "'");
    return v;
  }

  real number(const XMLElement* e, const char* name, const std::string& context = "") const {
    const std::string s = text(e, name);
    real v = 0;
    if (!parseNumber(s, v)) fail(e, "bad number '" + s + "' for attribute " + name + context);
    return v;
  }
  real number(const XMLElement* e, const char* name, real def) const {
    return has(e, name) ? number(e, name) : def;
  }

  int integer(const XMLElement* e, const char* name, int lo, int hi, const std::string& context = "") const {
    const real v = number(e, name, context);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(e, "attribute " + std::string(name) + context + " must be an integer in [" + std::to_string(lo) +
                  ", " + std::to_string(hi) + "], got '" + text(e, name) + "'");
    return static_cast<int>(v);
  }

  bool flag(const XMLElement* e, const char* name, bool def) const {
    if (!has(e, name)) return def;
    const std::string s = lower(trim(text(e, name)));
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0") return false;
    fail(e, "bad boolean '" + text(e, name) + "' for attribute " + name + "; expected true or false");
  }

  Real3 xyz(const XMLElement* e) const { return {number(e, "x"), number(e, "y"), number(e, "z")}; }
  Real3 xyzChild(const XMLElement* parent, const char* name) const {
    const XMLElement* c = requiredChild(parent, name);
    checkAttributes(c, {"x", "y", "z"});
    return xyz(c);
  }

  // value/auto pairs of constantsdef: auto defaults to "no value given".
  void valueAuto(const XMLElement* e, real& value, bool& isAuto) const {
    checkAttributes(e, {"value", "auto"});
    isAuto = flag(e, "auto", !has(e, "value"));
    if (!isAuto || has(e, "value")) value = number(e, "value");
  }

  void require(const XMLElement* e, bool ok, const std::string& what) const {
    if (!ok) fail(e, what);
  }

 private:
  std::string file_;
  std::vector<std::string>& warnings_;
};

}  // namespace vrsph::xmlread

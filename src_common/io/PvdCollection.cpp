#include "io/PvdCollection.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "io/AtomicFile.h"

namespace vrsph {

namespace {

// Shortest text that reads back as the same double, so a re-read collection matches exactly
// and the file stays readable ("0.1", not "0.10000000000000001").
std::string formatTime(double t) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), t);
  return std::string(buf, res.ptr);
}

[[noreturn]] void fail(const std::string& path, const tinyxml2::XMLElement* at, const std::string& what) {
  throw std::runtime_error(path + (at ? ":" + std::to_string(at->GetLineNum()) : std::string()) + ": " +
                           what);
}

}  // namespace

void PvdCollection::add(double time, int part, const std::string& relativeFile) {
  entries_.push_back(Entry{time, part, relativeFile});
}

void PvdCollection::truncateAfter(double t) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [t](const Entry& e) { return e.time > t; }),
                 entries_.end());
}

void PvdCollection::write(const std::string& path) const {
  tinyxml2::XMLPrinter printer;
  printer.PushHeader(false, true);
  printer.OpenElement("VTKFile");
  printer.PushAttribute("type", "Collection");
  printer.PushAttribute("version", "0.1");
  printer.PushAttribute("byte_order", "LittleEndian");
  printer.OpenElement("Collection");
  for (const Entry& e : entries_) {
    printer.OpenElement("DataSet");
    printer.PushAttribute("timestep", formatTime(e.time).c_str());
    printer.PushAttribute("group", "");
    printer.PushAttribute("part", e.part);
    printer.PushAttribute("file", e.file.c_str());
    printer.CloseElement();
  }
  printer.CloseElement();
  printer.CloseElement();
  writeTextAtomically(path, std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1)));
}

PvdCollection PvdCollection::read(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ": cannot read collection: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "VTKFile") fail(path, root, "expected a <VTKFile> root element");
  const char* type = root->Attribute("type");
  if (!type || std::string(type) != "Collection") {
    fail(path, root,
         "expected <VTKFile type=\"Collection\">, found type=\"" + std::string(type ? type : "") + "\"");
  }
  const tinyxml2::XMLElement* coll = root->FirstChildElement("Collection");
  if (!coll) fail(path, root, "missing <Collection> element");

  PvdCollection out;
  for (const auto* ds = coll->FirstChildElement("DataSet"); ds; ds = ds->NextSiblingElement("DataSet")) {
    Entry e;
    if (ds->QueryDoubleAttribute("timestep", &e.time) != tinyxml2::XML_SUCCESS) {
      fail(path, ds, "<DataSet> needs a numeric 'timestep' attribute");
    }
    // ParaView treats a missing part as part 0.
    if (ds->QueryIntAttribute("part", &e.part) == tinyxml2::XML_WRONG_ATTRIBUTE_TYPE) {
      fail(path, ds, "<DataSet> attribute 'part' must be an integer");
    }
    const char* file = ds->Attribute("file");
    if (!file || !*file) fail(path, ds, "<DataSet> needs a 'file' attribute");
    e.file = file;
    out.entries_.push_back(std::move(e));
  }
  return out;
}

}  // namespace vrsph

// The checks before urdfdom: see urdf_xml.hpp.
#include "urdf_xml.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>

#include "dyngen/robot_file.hpp"

namespace dyngen::urdf_xml {
namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw RobotFileError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

// Lines of the elements, and the tree checks urdfdom leaves out: it silently keeps the last
// parent of a link that has two, and says only "no root" for a cycle.
// urdfdom 3.0 hands console_bridge messages that contain attribute values as the printf format
// (fixed in urdfdom 5.1, ros/urdfdom pull requests 243 and 244): "%s" there crashes, "%n" writes.
// The values are checked as tinyxml decodes them, so that "&#37;" counts too.
void refuse_percent(const std::string& path_, const TiXmlElement* e) {
  for (; e; e = e->NextSiblingElement()) {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (std::strchr(a->Value(), '%'))
        fail(path_, e->Row(), "<" + std::string(e->Value()) + "> attribute '" + a->Name() +
                           "': a '%' is not supported (urdfdom 3.0 would take the value for a printf format)");
    refuse_percent(path_, e->FirstChildElement());
  }
}

void scan_xml(const std::string& path_, const std::string& text, Lines& lines) {
  TiXmlDocument doc;
  // tinyxml 2.6 reads up to 3 bytes past a truncated UTF-8 sequence at the end: pad with NULs.
  const std::string padded = text + std::string(4, '\0');
  doc.Parse(padded.c_str(), nullptr, TIXML_ENCODING_UNKNOWN);  // the file's declaration decides
  if (doc.Error()) {
    const std::string where = doc.ErrorRow() > 0
                                  ? ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol())
                                  : "";
    throw RobotFileError(path_ + where + ": XML syntax error: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") fail(path_, robot ? robot->Row() : 0, "the root element is not <robot>");
  refuse_percent(path_, robot);
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::map<std::string, std::string> parent_link;
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (!name) continue;  // urdfdom names what is missing
    if (std::string(e->Value()) == "link") {
      lines.links[name] = e->Row();
      if (const TiXmlElement* in = e->FirstChildElement("inertial")) lines.inertials[name] = in->Row();
    } else if (std::string(e->Value()) == "joint") {
      lines.joints[name] = e->Row();
      const TiXmlElement* child = e->FirstChildElement("child");
      const TiXmlElement* parent = e->FirstChildElement("parent");
      if (!child || !child->Attribute("link") || !parent || !parent->Attribute("link")) continue;
      const std::string c = child->Attribute("link");
      if (const auto it = parent_joint.find(c); it != parent_joint.end())
        fail(path_, e->Row(), "joint '" + std::string(name) + "': link '" + c + "' is already the child of joint '" +
                           it->second + "' (line " + std::to_string(lines.joint(it->second)) +
                           "): closed kinematic loops are not supported, the links must form a tree");
      parent_joint[c] = name;
      parent_link[c] = parent->Attribute("link");
    }
  }
  // Walk up from every link: reaching a link twice on one walk is a cycle. A walk stops at a
  // link an earlier walk has cleared, so that the whole check is linear.
  std::set<std::string> cleared;
  for (const auto& [start, line] : lines.links) {
    std::set<std::string> seen{start};
    for (auto it = parent_link.find(start); it != parent_link.end() && !cleared.count(it->first);
         it = parent_link.find(it->second))
      if (!seen.insert(it->second).second)
        fail(path_, lines.joint(parent_joint[it->first]), "joint '" + parent_joint[it->first] +
                                                         "' closes a kinematic loop through link '" + it->second +
                                                         "': the links must form a tree");
    cleared.insert(seen.begin(), seen.end());
  }
}

// tinyxml 2.6 steps over a whole UTF-8 sequence by its lead byte even where the text ends first
// (TiXmlBase::GetChar) and reads past the buffer; urdfdom parses the text with it again. So both
// get only well-formed UTF-8 without NUL bytes, which is all XML 1.0 allows anyway.
void check_utf8(const std::string& path, const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t len = b < 0x80 ? 1 : b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
    char32_t c = len == 1 ? b : b & (len == 2 ? 0x1Fu : len == 3 ? 0x0Fu : 0x07u);
    for (std::size_t k = 1; len && k < len; ++k) {
      const auto cont = i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
      if ((cont & 0xC0) != 0x80)
        len = 0;
      else
        c = (c << 6) | (cont & 0x3Fu);
    }
    if (len && ((len == 3 && c < 0x800) || (len == 4 && (c < 0x10000 || c > 0x10FFFF)) || (c >= 0xD800 && c <= 0xDFFF)))
      len = 0;
    if (b == 0 || len == 0) {
      char what[64];
      std::snprintf(what, sizeof what, b == 0 ? "a NUL byte" : "not UTF-8 (byte 0x%02X)", b);
      throw RobotFileError(path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                           ": XML syntax error: " + what + "; a URDF file must be UTF-8");
    }
    if (b == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

// urdfdom 3.0 hands its messages, which quote the file's attribute values, to console_bridge as
// printf formats: a '%' there is a format-string attack ("%n" writes; found by fuzzing). So a '%'
// is allowed in comments only.
void check_no_percent(const std::string& path, const std::string& text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      for (std::size_t k = i; k < std::min(end, text.size()); ++k) line += text[k] == '\n';
      if (end == std::string::npos) return;  // tinyxml reports the unclosed comment
      i = end + 2;
      continue;
    }
    if (text[i] == '\n') ++line;
    if (text[i] == '%')
      throw RobotFileError(path + ":" + std::to_string(line) +
                           ": '%' outside a comment: urdfdom 3.0 would pass it to printf as a format; remove it");
  }
}

}  // namespace

Lines check(const std::string& path, const std::string& text) {
  check_utf8(path, text);
  check_no_percent(path, text);
  Lines lines;
  scan_xml(path, text, lines);
  return lines;
}

}  // namespace dyngen::urdf_xml

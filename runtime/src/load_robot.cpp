// Loading a robot file of either kind, told apart by its content: URDF (an XML <robot>) or
// dyngen's TOML (robot_file.hpp).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dyngen/urdf_file.hpp"

namespace dyngen {
namespace {

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw RobotFileError(path + ": cannot read robot file: is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw RobotFileError(path + ": cannot open robot file" + (error ? std::string(": ") + std::strerror(error) : ""));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw RobotFileError(path + ": cannot read robot file");
  return text.str();
}

bool ends_with(std::string s, const std::string& tail) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A xacro element outside comments (xacro-made files keep commented-out calls).
bool has_xacro_element(const std::string& text) {
  for (std::size_t i = 0; (i = text.find('<', i)) != std::string::npos; ++i) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i + 4);
      if (i == std::string::npos) return false;
    } else if (text.compare(i, 7, "<xacro:") == 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

RobotFileKind robot_file_kind(const std::string& path, const std::string& text) {
  // xacro-made URDFs keep the xmlns:xacro of their source; a xacro call is what must be expanded.
  if (ends_with(path, ".xacro") || has_xacro_element(text))
    throw RobotFileError(path + ": a xacro file, not a URDF: run xacro first (xacro " + path +
                         " > robot.urdf) and give dyngen its output");
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a UTF-8 byte-order mark
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  // TOML cannot start with '<'; an XML file that is no <robot> gets the URDF reader's message.
  if (text.find("<robot") != std::string::npos || (i < text.size() && text[i] == '<')) return RobotFileKind::urdf;
  return RobotFileKind::toml;
}

LoadResult load_urdf_file(const std::string& path, const UrdfOptions& urdf, const LoadOptions& options) {
  return parse_urdf(read_file(path), path, urdf, options);
}

bool is_urdf_file(const std::string& path) { return robot_file_kind(path, read_file(path)) == RobotFileKind::urdf; }

LoadResult load_robot(const std::string& path, const UrdfOptions& urdf, const LoadOptions& options) {
  const std::string text = read_file(path);
  if (robot_file_kind(path, text) == RobotFileKind::urdf) return parse_urdf(text, path, urdf, options);
  if (!urdf.base.empty() || !urdf.tip.empty() || urdf.gravity || !urdf.locks.empty() || urdf.lock_rest)
    throw RobotFileError(path + ": --base, --tip, --gravity, --lock and --lock-rest apply to URDF files only");
  return parse_robot(text, path, options);
}

}  // namespace dyngen

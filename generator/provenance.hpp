// Provenance: the banner every generated file opens with (templates/header.h.in,
// templates/source.cpp.in: dyngen's and GiNaC's versions, the robot file and its SHA-256, the
// command that regenerates it), and the files' texts built from the templates.
#pragma once
#include <string>
#include <vector>

#include "generate.hpp"

namespace dyngen::gen {

/// SHA-256 of a byte string, as 64 hex digits.
std::string sha256_hex(const std::string& bytes);

/// "dyngen X.Y.Z" (CMakeLists.txt's project version) and, on a second line, the GiNaC version
/// dyngen was built with, which the generated text depends on (GiNaC orders terms); for --version.
std::string version_text();

/// The robot's name in capitals, the prefix of the header's macros.
std::string macro_name(const RobotDescription& robot);

/// The text of one source file: the banner, then the sincos kernel (if any) and the functions.
std::string source_text(const GenerateOptions& options, const std::string& file, const std::string& title,
                        const std::string& ops, const std::string& header, const std::string& kernel,
                        const std::string& functions);

/// The text of the header: the banner, what the functions compute, and their declarations.
std::string header_text(const RobotDescription& robot, const GenerateOptions& options, const std::string& file,
                        const std::vector<ScalarType>& types, const std::string& declarations);

}  // namespace dyngen::gen

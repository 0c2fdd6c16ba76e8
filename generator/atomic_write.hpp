// Writing what dyngen makes, all or nothing: every file goes to a temporary in its target
// directory and is renamed into place only when all are written, so that an error (a full disk,
// a directory that is not writable) leaves the old files, not half-written ones.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace dyngen::gen {

struct GeneratedFile {
  std::string filename;
  std::string text;
};

/// The output cannot be written (a path under a regular file, not writable).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes every file into dir, creating dir and its missing parents, through temporaries renamed
/// at the end; a failure restores what was there and removes the directories it created. Files
/// in `owned` that this run did not write (a formulation generated before, not now) are removed.
/// Throws OutputError, naming the path.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files,
                 const std::vector<std::string>& owned = {});
/// One file, the same way (its directory created if missing).
void write_file(const std::string& path, const std::string& text);

}  // namespace dyngen::gen

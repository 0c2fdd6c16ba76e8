#include "atomic_write.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace dyngen::gen {

namespace fs = std::filesystem;

namespace {

// Creates out and its missing parents; returns those it created, outermost first, for undoing.
std::vector<fs::path> make_directories(const fs::path& out, const std::string& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path d = out; !d.empty(); d = d.parent_path()) {
    const fs::file_status st = fs::status(d, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st))
        throw OutputError(fmt::format("{}: cannot create the output directory: {} is not a directory", dir, d.string()));
      break;
    }
    missing.insert(missing.begin(), d);
    if (d == d.parent_path()) break;  // a root that does not exist
  }
  std::vector<fs::path> made;
  for (const fs::path& d : missing) {
    fs::create_directory(d, ec);
    if (ec) {
      for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove(*it, ec);
      throw OutputError(fmt::format("{}: cannot create the output directory {}: {}", dir, d.string(), ec.message()));
    }
    made.push_back(d);
  }
  return made;
}

}  // namespace

void write_files(const std::string& dir, const std::vector<GeneratedFile>& files,
                 const std::vector<std::string>& owned) {
  fs::path out = fs::path(dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "a/b/" is the directory a/b
  if (out.empty()) out = ".";
  const std::vector<fs::path> created = make_directories(out, dir);
  std::error_code ec;
  // Three steps, each undone on failure: write temporaries; move the old files aside; move the
  // new ones in. Only then are the old files, and outputs of an earlier run that this one no
  // longer makes, removed.
  std::vector<fs::path> temporaries, set_aside, moved_in;
  auto undo = [&] {
    for (const fs::path& f : moved_in) fs::remove(f, ec);
    for (const fs::path& old : set_aside) {
      std::string name = old.filename().string();  // ".x.cpp.old" -> "x.cpp"
      fs::rename(old, out / name.substr(1, name.size() - 5), ec);
    }
    for (const fs::path& t : temporaries) fs::remove(t, ec);
    for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);  // only if empty
  };
  try {
    for (const GeneratedFile& f : files) {
      const fs::path tmp = out / ("." + f.filename + ".tmp");
      std::ofstream s(tmp, std::ios::binary);
      if (s) temporaries.push_back(tmp);
      s << f.text;
      s.close();
      if (!s) throw OutputError(fmt::format("{}: cannot write (is the directory writable?)", tmp.string()));
    }
    for (const GeneratedFile& f : files) {
      if (!fs::exists(out / f.filename)) continue;
      const fs::path old = out / ("." + f.filename + ".old");
      fs::rename(out / f.filename, old, ec);
      if (ec) throw OutputError(fmt::format("{}: cannot replace: {}", (out / f.filename).string(), ec.message()));
      set_aside.push_back(old);
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      fs::rename(temporaries[i], out / files[i].filename, ec);
      if (ec) throw OutputError(fmt::format("{}: cannot write: {}", (out / files[i].filename).string(), ec.message()));
      moved_in.push_back(out / files[i].filename);
    }
  } catch (...) {
    undo();
    throw;
  }
  for (const fs::path& old : set_aside) fs::remove(old, ec);
  for (const std::string& name : owned) {
    const bool written = std::any_of(files.begin(), files.end(), [&](const GeneratedFile& f) { return f.filename == name; });
    if (!written) fs::remove(out / name, ec);
  }
}

void write_file(const std::string& path, const std::string& text) {
  const fs::path p = fs::path(path).lexically_normal();
  if (p.filename().empty()) throw OutputError(fmt::format("{}: not a file name", path));
  write_files(p.has_parent_path() ? p.parent_path().string() : ".", {{p.filename().string(), text}});
}

}  // namespace dyngen::gen

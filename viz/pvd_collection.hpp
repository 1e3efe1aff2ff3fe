#pragma once
// viz/: what a person opens: VTK XML files for ParaView (particles .vtu, and with later
// issues grid .vti and images). Files are written under a temporary name and renamed, so
// a run killed at any moment leaves only complete files behind.
#include <filesystem>
#include <string>
#include <vector>

namespace surfsph::viz {

// A ParaView .pvd time collection, rewritten (atomically) after every member added.
class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}
  void add(double time, const std::string& member_relative_path);
  // Continuing a run: the collection as it was (rewritten at once).
  void restore(std::vector<std::pair<double, std::string>> members);
  const std::filesystem::path& file() const { return file_; }
  std::size_t size() const { return members_.size(); }

 private:
  void write() const;
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> members_;
};

// Writes `text` to `file` through a temporary file and a rename.
void write_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace surfsph::viz

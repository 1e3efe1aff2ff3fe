#include "viz/pvd_collection.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace surfsph::viz {

void write_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void PvdCollection::add(double time, const std::string& member) {
  members_.emplace_back(time, member);
  write();
}

void PvdCollection::restore(std::vector<std::pair<double, std::string>> members) {
  members_ = std::move(members);
  write();
}

void PvdCollection::write() const {
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& [t, f] : members_)
    s << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  write_atomically(file_, s.str());
}

}  // namespace surfsph::viz

#include "io/vtk_file.hpp"

#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sfrdem::io {

namespace {

// Shortest text that reads back to the same value (std::to_chars without a precision).
template <class T>
void append_number(std::string& out, T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string number_text(double value) {
  std::string s;
  append_number(s, value);
  return s;
}

template <class Get>
void append_array(std::string& out, const char* type, const char* name, int components, std::size_t n, Get get) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"" + std::to_string(components) + "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) {
    out += "          ";
    get(out, k);
    out += '\n';
  }
  out += "        </DataArray>\n";
}

void append_vec3(std::string& out, const Vec3& v) {
  append_number(out, v.x());
  out += ' ';
  append_number(out, v.y());
  out += ' ';
  append_number(out, v.z());
}

std::string vtp_text(const ParticleStore& p, double time, std::uint64_t step) {
  const std::size_t n = p.size();
  const std::string count = std::to_string(n);
  std::string out;
  out.reserve(200 * n + 2048);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n";
  out += "    <FieldData>\n";
  out += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" +
         number_text(time) + "</DataArray>\n";
  out += "      <DataArray type=\"UInt64\" Name=\"step\" NumberOfTuples=\"1\" format=\"ascii\">" +
         std::to_string(step) + "</DataArray>\n";
  out += "    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  append_array(out, "UInt64", "id", 1, n, [&](std::string& o, std::size_t k) { append_number(o, p.id[k]); });
  append_array(out, "Float64", "radius", 1, n, [&](std::string& o, std::size_t k) { append_number(o, p.radius[k]); });
  append_array(out, "UInt8", "group", 1, n,
               [&](std::string& o, std::size_t k) { append_number(o, static_cast<unsigned>(p.group[k])); });
  append_array(out, "Float64", "velocity", 3, n, [&](std::string& o, std::size_t k) { append_vec3(o, p.v[k]); });
  append_array(out, "Float64", "angular_velocity", 3, n,
               [&](std::string& o, std::size_t k) { append_vec3(o, p.omega[k]); });
  append_array(out, "Float64", "force", 3, n, [&](std::string& o, std::size_t k) { append_vec3(o, p.f[k]); });
  out += "      </PointData>\n";
  out += "      <Points>\n";
  append_array(out, "Float64", "position", 3, n, [&](std::string& o, std::size_t k) { append_vec3(o, p.x[k]); });
  out += "      </Points>\n";
  out += "      <Verts>\n";
  append_array(out, "Int64", "connectivity", 1, n, [](std::string& o, std::size_t k) { append_number(o, k); });
  append_array(out, "Int64", "offsets", 1, n, [](std::string& o, std::size_t k) { append_number(o, k + 1); });
  out += "      </Verts>\n";
  out += "    </Piece>\n";
  out += "  </PolyData>\n";
  out += "</VTKFile>\n";
  return out;
}

// The value of attribute `name` in one XML element's text, as written by write_collection().
bool attribute(const std::string& element, const std::string& name, std::string& value) {
  const std::string key = " " + name + "=\"";
  const auto a = element.find(key);
  if (a == std::string::npos) return false;
  const auto begin = a + key.size();
  const auto end = element.find('"', begin);
  if (end == std::string::npos) return false;
  value = element.substr(begin, end - begin);
  return true;
}

}  // namespace

void write_vtk_particles(const std::string& path, const ParticleStore& particles, double time, std::uint64_t step) {
  const std::string text = vtp_text(particles, time, step);
  write_atomically(path, [&](std::ostream& out) { out << text; });
}

VtkSeries::VtkSeries(std::string folder, std::string name) : folder_(std::move(folder)), name_(std::move(name)) {
  std::filesystem::create_directories(folder_);
  if (std::filesystem::exists(collection_path())) read_collection();
}

std::string VtkSeries::collection_path() const { return (std::filesystem::path(folder_) / (name_ + ".pvd")).string(); }

std::string VtkSeries::add(const ParticleStore& particles, double time, std::uint64_t step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%09llu", static_cast<unsigned long long>(step));
  const std::string file = name_ + "_" + digits + ".vtp";
  const std::string path = (std::filesystem::path(folder_) / file).string();
  write_vtk_particles(path, particles, time, step);
  std::erase_if(entries_, [&](const Entry& e) { return e.time >= time; });
  entries_.push_back({time, file});
  write_collection();
  return path;
}

std::string VtkSeries::add(const Simulation& simulation) {
  return add(simulation.particles(), simulation.time(), simulation.step_count());
}

void VtkSeries::write_collection() const {
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const auto& e : entries_)
    out += "    <DataSet timestep=\"" + number_text(e.time) + "\" group=\"\" part=\"0\" file=\"" + e.file + "\"/>\n";
  out += "  </Collection>\n";
  out += "</VTKFile>\n";
  write_atomically(collection_path(), [&](std::ostream& o) { o << out; });
}

void VtkSeries::read_collection() {
  const std::string path = collection_path();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the VTK collection");
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  if (all.find("<VTKFile type=\"Collection\"") == std::string::npos)
    throw std::runtime_error(path + ": is not a VTK collection (.pvd) file");
  entries_.clear();
  for (std::size_t at = all.find("<DataSet"); at != std::string::npos; at = all.find("<DataSet", at + 1)) {
    const auto end = all.find("/>", at);
    if (end == std::string::npos) throw std::runtime_error(path + ": unterminated DataSet element");
    const std::string element = all.substr(at, end - at);
    std::string time, file;
    if (!attribute(element, "timestep", time) || !attribute(element, "file", file))
      throw std::runtime_error(path + ": a DataSet lacks its timestep or file");
    Entry e;
    const auto parsed = std::from_chars(time.data(), time.data() + time.size(), e.time);
    if (parsed.ec != std::errc() || parsed.ptr != time.data() + time.size())
      throw std::runtime_error(path + ": bad timestep \"" + time + "\"");
    e.file = file;
    entries_.push_back(e);
  }
}

}  // namespace sfrdem::io

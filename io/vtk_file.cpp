#include "io/vtk_file.hpp"

#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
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

// VTK's element type names of the C++ types written.
template <class T>
const char* vtk_type();
template <>
const char* vtk_type<double>() { return "Float64"; }
template <>
const char* vtk_type<std::uint64_t>() { return "UInt64"; }
template <>
const char* vtk_type<std::int64_t>() { return "Int64"; }
template <>
const char* vtk_type<std::uint8_t>() { return "UInt8"; }

// zlib's blocks as VTK's readers take them: the header (UInt64 block count, block size, size of a
// partial last block or 0, then each block's compressed size) followed by the compressed blocks.
void append_compressed(std::string& appended, const std::string& raw) {
  constexpr std::size_t kBlock = std::size_t{1} << 20;
  const std::size_t blocks = (raw.size() + kBlock - 1) / kBlock;
  std::vector<std::uint64_t> header{blocks, kBlock, raw.size() % kBlock};
  std::string data;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t size = std::min(kBlock, raw.size() - b * kBlock);
    uLongf packed = compressBound(size);
    const std::size_t at = data.size();
    data.resize(at + packed);
    if (compress2(reinterpret_cast<Bytef*>(&data[at]), &packed, reinterpret_cast<const Bytef*>(raw.data() + b * kBlock),
                  size, Z_BEST_SPEED) != Z_OK)
      throw std::runtime_error("zlib could not compress a VTK data array");
    data.resize(at + packed);
    header.push_back(packed);
  }
  appended.append(reinterpret_cast<const char*>(header.data()), header.size() * sizeof(std::uint64_t));
  appended += data;
}

// One DataArray of n tuples of `components` values get(k, c): written inline as text, or (zlib) as
// raw little-endian bytes compressed into the file's appended section, at the offset the element gives.
template <class T, class Get>
void append_array(std::string& out, std::string& appended, VtkEncoding encoding, const char* name, int components,
                  std::size_t n, Get get) {
  out += "        <DataArray type=\"";
  out += vtk_type<T>();
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"" + std::to_string(components) + "\"";
  if (encoding == VtkEncoding::zlib) {
    out += " format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
    std::string raw(n * components * sizeof(T), '\0');
    for (std::size_t k = 0; k < n; ++k)
      for (int c = 0; c < components; ++c) {
        const T value = get(k, c);
        std::memcpy(&raw[(k * components + c) * sizeof(T)], &value, sizeof(T));
      }
    append_compressed(appended, raw);
    return;
  }
  out += " format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) {
    out += "         ";
    for (int c = 0; c < components; ++c) {
      out += ' ';
      append_number(out, get(k, c));
    }
    out += '\n';
  }
  out += "        </DataArray>\n";
}

std::string vtp_text(const ParticleStore& p, double time, std::uint64_t step, VtkEncoding encoding) {
  static_assert(std::endian::native == std::endian::little, "the files say LittleEndian");
  const std::size_t n = p.size();
  const std::string count = std::to_string(n);
  std::string out, appended;
  out.reserve((encoding == VtkEncoding::ascii ? 200 * n : 0) + 2048);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  out += encoding == VtkEncoding::zlib ? " compressor=\"vtkZLibDataCompressor\">\n" : ">\n";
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
  const auto vec3 = [](const std::vector<Vec3>& v) { return [&v](std::size_t k, int c) { return v[k][c]; }; };
  append_array<std::uint64_t>(out, appended, encoding, "id", 1, n, [&](std::size_t k, int) { return std::uint64_t(p.id[k]); });
  append_array<double>(out, appended, encoding, "radius", 1, n, [&](std::size_t k, int) { return p.radius[k]; });
  append_array<std::uint8_t>(out, appended, encoding, "group", 1, n,
                             [&](std::size_t k, int) { return static_cast<std::uint8_t>(p.group[k]); });
  append_array<double>(out, appended, encoding, "velocity", 3, n, vec3(p.v));
  append_array<double>(out, appended, encoding, "angular_velocity", 3, n, vec3(p.omega));
  append_array<double>(out, appended, encoding, "force", 3, n, vec3(p.f));
  out += "      </PointData>\n";
  out += "      <Points>\n";
  append_array<double>(out, appended, encoding, "position", 3, n, vec3(p.x));
  out += "      </Points>\n";
  out += "      <Verts>\n";
  append_array<std::int64_t>(out, appended, encoding, "connectivity", 1, n, [](std::size_t k, int) { return std::int64_t(k); });
  append_array<std::int64_t>(out, appended, encoding, "offsets", 1, n, [](std::size_t k, int) { return std::int64_t(k + 1); });
  out += "      </Verts>\n";
  out += "    </Piece>\n";
  out += "  </PolyData>\n";
  if (encoding == VtkEncoding::zlib) {
    out += "  <AppendedData encoding=\"raw\">\n   _";
    out += appended;
    out += "\n  </AppendedData>\n";
  }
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

void write_vtk_particles(const std::string& path, const ParticleStore& particles, double time, std::uint64_t step,
                         VtkEncoding encoding) {
  const std::string text = vtp_text(particles, time, step, encoding);
  write_atomically(path, [&](std::ostream& out) { out << text; }, /*binary=*/true);
}

VtkSeries::VtkSeries(std::string folder, VtkEncoding encoding, std::string name)
    : folder_(std::move(folder)), name_(std::move(name)), encoding_(encoding) {
  std::filesystem::create_directories(folder_);
  if (std::filesystem::exists(collection_path())) read_collection();
}

std::string VtkSeries::collection_path() const { return (std::filesystem::path(folder_) / (name_ + ".pvd")).string(); }

std::string VtkSeries::add(const ParticleStore& particles, double time, std::uint64_t step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%09llu", static_cast<unsigned long long>(step));
  const std::string file = name_ + "_" + digits + ".vtp";
  const std::string path = (std::filesystem::path(folder_) / file).string();
  write_vtk_particles(path, particles, time, step, encoding_);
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

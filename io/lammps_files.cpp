#include "io/lammps_files.hpp"

#include <zlib.h>

#include <cmath>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sfrdem::io {

namespace {

// Line reader over plain or gzip-compressed text.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), file_(gzopen(path.c_str(), "rb")) {
    if (!file_) throw std::runtime_error(path + ": cannot open the file");
  }
  ~LineReader() { gzclose(file_); }
  bool next(std::string& line) {
    line.clear();
    char buffer[4096];
    while (gzgets(file_, buffer, sizeof buffer)) {
      line += buffer;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        ++number_;
        return true;
      }
    }
    if (!line.empty()) {
      ++number_;
      return true;
    }
    return false;
  }
  long number() const { return number_; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw std::runtime_error(path_ + ": line " + std::to_string(number_) + ": " + reason);
  }

 private:
  std::string path_;
  gzFile file_;
  long number_ = 0;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::string strip_comment(const std::string& s) { return trim(s.substr(0, s.find('#'))); }

constexpr double kPi = 3.14159265358979323846;

}  // namespace

LammpsParticles read_lammps_data(const std::string& path) {
  LineReader in(path);
  LammpsParticles out;
  std::string line;
  in.next(line);  // the first line is a title
  long long atoms = -1;
  std::map<long long, std::size_t> slot_of_id;
  while (in.next(line)) {
    const std::string s = strip_comment(line);
    if (s.empty()) continue;
    std::istringstream words(s);
    if (s.find("atoms") != std::string::npos && s.find("xlo") == std::string::npos) {
      words >> atoms;
      continue;
    }
    double a, b;
    std::string k1, k2;
    if (s.find("xlo xhi") != std::string::npos || s.find("ylo yhi") != std::string::npos ||
        s.find("zlo zhi") != std::string::npos) {
      words >> a >> b >> k1 >> k2;
      const int axis = k1[0] - 'x';
      out.box_lo[axis] = a;
      out.box_hi[axis] = b;
      continue;
    }
    if (s.find("atom types") != std::string::npos || s.find("xy xz yz") != std::string::npos) continue;
    if (s.rfind("Atoms", 0) == 0) {
      if (s.find("#") != std::string::npos && s.find("sphere") == std::string::npos)
        in.fail("only atom_style sphere is supported");
      if (atoms < 0) in.fail("the header does not give the number of atoms");
      out.particles.reserve(atoms);
      while (static_cast<long long>(out.particles.size()) < atoms) {
        if (!in.next(line)) in.fail("the Atoms section ends early");
        const std::string row = strip_comment(line);
        if (row.empty()) continue;
        std::istringstream r(row);
        long long id;
        int type;
        double diameter, density;
        ParticleState p;
        if (!(r >> id >> type >> diameter >> density >> p.x[0] >> p.x[1] >> p.x[2]))
          in.fail("expected 'id type diameter density x y z' (atom_style sphere)");
        if (!(diameter > 0.0) || !(density > 0.0)) in.fail("diameter and density must be positive");
        p.id = static_cast<std::uint64_t>(id);
        p.radius = 0.5 * diameter;
        p.mass = density * kPi / 6.0 * diameter * diameter * diameter;
        slot_of_id[id] = out.particles.size();
        out.particles.push_back(p);
        out.type.push_back(type);
      }
      continue;
    }
    if (s.rfind("Velocities", 0) == 0) {
      std::size_t read = 0;
      while (read < out.particles.size() && in.next(line)) {
        const std::string row = strip_comment(line);
        if (row.empty()) continue;
        std::istringstream r(row);
        long long id;
        Vec3 v, w;
        if (!(r >> id >> v[0] >> v[1] >> v[2] >> w[0] >> w[1] >> w[2]))
          in.fail("expected 'id vx vy vz wx wy wz' (atom_style sphere)");
        const auto it = slot_of_id.find(id);
        if (it == slot_of_id.end()) in.fail("velocity for an unknown atom id");
        out.particles[it->second].v = v;
        out.particles[it->second].omega = w;
        ++read;
      }
      continue;
    }
    // Other sections (Masses, Pair Coeffs, ...) do not apply to spheres with per-atom mass; skip them.
  }
  if (atoms < 0 || static_cast<long long>(out.particles.size()) != atoms) in.fail("no Atoms section");
  return out;
}

int DumpTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

std::vector<DumpTable> read_lammps_dump_tables(const std::string& path, std::size_t max_frames) {
  LineReader in(path);
  std::vector<DumpTable> frames;
  DumpTable frame;
  std::string line;
  long long atoms = -1;
  while (frames.size() < max_frames && in.next(line)) {
    const std::string s = trim(line);
    if (s == "ITEM: TIMESTEP") {
      if (!in.next(line)) in.fail("missing timestep");
      frame = DumpTable{};
      frame.timestep = std::stoll(line);
    } else if (s == "ITEM: NUMBER OF ATOMS") {
      if (!in.next(line)) in.fail("missing atom count");
      atoms = std::stoll(line);
    } else if (s.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      std::istringstream flags(s.substr(16));
      std::string flag;
      for (int a = 0; a < 3 && flags >> flag; ++a) frame.periodic[a] = flag == "pp";
      for (int a = 0; a < 3; ++a) {
        if (!in.next(line)) in.fail("missing box bounds");
        std::istringstream r(line);
        r >> frame.box_lo[a] >> frame.box_hi[a];
      }
    } else if (s.rfind("ITEM: ATOMS", 0) == 0) {
      if (atoms < 0) in.fail("ATOMS before NUMBER OF ATOMS");
      std::istringstream header(s.substr(11));
      std::string name;
      while (header >> name) frame.columns.push_back(name);
      const std::size_t n = frame.columns.size();
      frame.rows.assign(atoms, std::vector<double>(n));
      for (long long k = 0; k < atoms; ++k) {
        if (!in.next(line)) in.fail("the ATOMS section ends early");
        std::istringstream r(line);
        for (std::size_t c = 0; c < n; ++c)
          if (!(r >> frame.rows[k][c])) in.fail("too few columns");
      }
      frames.push_back(std::move(frame));
    }
  }
  if (frames.empty()) in.fail("no ITEM: ATOMS section");
  return frames;
}

PositionFrame position_frame_of(const DumpTable& t, double dt, const std::string& path) {
  const auto either = [&](const char* a, const char* b) { return t.column(a) >= 0 ? t.column(a) : t.column(b); };
  const int cid = t.column("id"), cx = either("x", "xu"), cy = either("y", "yu"), cz = either("z", "zu");
  if (cid < 0 || cx < 0 || cy < 0 || cz < 0)
    throw std::runtime_error(path + ": the ATOMS columns must include id and x, y, z (or xu, yu, zu)");
  PositionFrame f;
  f.step = static_cast<std::uint64_t>(t.timestep);
  f.time = static_cast<double>(t.timestep) * dt;
  f.images.periodic = t.periodic;
  // Only the periodic lengths matter; a shrink-wrapped axis changes its bounds from frame to frame.
  for (int a = 0; a < 3; ++a)
    if (t.periodic[a]) f.images.lo[a] = t.box_lo[a], f.images.hi[a] = t.box_hi[a];
  for (const auto& row : t.rows) {
    f.id.push_back(static_cast<std::uint64_t>(row[cid]));
    f.x.push_back(Vec3(row[cx], row[cy], row[cz]));
  }
  return f;
}

LammpsParticles read_lammps_dump(const std::string& path) {
  const DumpTable t = read_lammps_dump_tables(path, 1).front();
  auto col = [&](const std::string& a, const std::string& b = "") {
    const int k = t.column(a);
    return k >= 0 || b.empty() ? k : t.column(b);
  };
  const int cid = col("id"), cx = col("x"), cy = col("y"), cz = col("z");
  const int cr = col("radius"), cd = col("diameter"), ctype = col("type");
  const int cvx = col("vx"), cvy = col("vy"), cvz = col("vz");
  const int cwx = col("omegax", "wx"), cwy = col("omegay", "wy"), cwz = col("omegaz", "wz");
  const int cm = col("mass"), cdens = col("density");
  if (cid < 0 || cx < 0 || cy < 0 || cz < 0 || (cr < 0 && cd < 0))
    throw std::runtime_error(path + ": the ATOMS columns must include id, x, y, z and radius or diameter");
  LammpsParticles out;
  out.timestep = t.timestep;
  out.box_lo = t.box_lo;
  out.box_hi = t.box_hi;
  for (const auto& value : t.rows) {
    ParticleState p;
    p.id = static_cast<std::uint64_t>(value[cid]);
    p.x = Vec3(value[cx], value[cy], value[cz]);
    if (cvx >= 0 && cvy >= 0 && cvz >= 0) p.v = Vec3(value[cvx], value[cvy], value[cvz]);
    if (cwx >= 0 && cwy >= 0 && cwz >= 0) p.omega = Vec3(value[cwx], value[cwy], value[cwz]);
    p.radius = cr >= 0 ? value[cr] : 0.5 * value[cd];
    if (!(p.radius > 0.0)) throw std::runtime_error(path + ": radius must be positive (atom " + std::to_string(p.id) + ")");
    const double d = 2.0 * p.radius;
    const double density = cdens >= 0 ? value[cdens] : 6.0 / kPi;
    p.mass = cm >= 0 ? value[cm] : density * kPi / 6.0 * d * d * d;
    out.particles.push_back(p);
    out.type.push_back(ctype >= 0 ? static_cast<int>(value[ctype]) : 1);
  }
  return out;
}

void write_lammps_dump(std::ostream& out, const DumpFrame& frame, const ParticleStore& p) {
  out.precision(17);  // exact: a packing saved as a dump must start later runs from the very same state
  out << "ITEM: TIMESTEP\n" << frame.timestep << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\nITEM: BOX BOUNDS";
  for (int a = 0; a < 3; ++a) out << (frame.periodic[a] ? " pp" : " ff");
  out << "\n";
  for (int a = 0; a < 3; ++a) out << frame.box_lo[a] << " " << frame.box_hi[a] << "\n";
  out << "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz fx fy fz radius\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << p.id[i] << " " << 1 + static_cast<int>(p.group[i]);
    for (const Vec3* q : {&p.x[i], &p.v[i], &p.omega[i], &p.f[i]})
      out << " " << (*q)[0] << " " << (*q)[1] << " " << (*q)[2];
    out << " " << p.radius[i] << "\n";
  }
}

}  // namespace sfrdem::io

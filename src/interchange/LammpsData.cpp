#include "interchange/LammpsData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <istream>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "params/Number.h"

namespace fj::interchange {

namespace {

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double sphere_volume(double d) { return std::numbers::pi * d * d * d / 6.0; }

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw std::runtime_error("LAMMPS data file, line " + std::to_string(line) + ": " + what);
}

}  // namespace

void write_lammps_data(const dem::SystemState& s, std::ostream& out) {
  const dem::Particles& p = s.particles;
  const double half = 0.5 * s.box.L;
  out << "LAMMPS data file from fricjam: 2D frictional disks, strain " << g17(s.box.strain)
      << ", time " << g17(s.time()) << "\n\n";
  out << p.size() << " atoms\n2 atom types\n\n";
  out << g17(-half) << ' ' << g17(half) << " xlo xhi\n";
  out << g17(-half) << ' ' << g17(half) << " ylo yhi\n";
  out << "-0.5 0.5 zlo zhi\n";
  out << g17(s.box.reduced_offset()) << " 0 0 xy xz yz\n\n";
  out << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = p.diameter[i] == dem::kLargeDiameter ? 1 : 2;
    out << i + 1 << ' ' << type << ' ' << g17(p.diameter[i]) << ' '
        << g17(p.mass[i] / sphere_volume(p.diameter[i])) << ' ' << g17(p.x[i]) << ' '
        << g17(p.y[i]) << " 0 0 0 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << i + 1 << ' ' << g17(p.px[i] / p.mass[i]) << ' ' << g17(p.py[i] / p.mass[i]) << " 0 0 0 "
        << g17(p.spin[i]) << '\n';
}

dem::SystemState read_lammps_data(std::istream& in) {
  struct Atom {
    double d = 0, density = 0, x = 0, y = 0, vx = 0, vy = 0, wz = 0;
    bool has_velocity = false;
    std::size_t atom_line = 0, velocity_line = 0;  // 0: no such line
  };
  std::map<long, Atom> atoms;
  long n_atoms = -1;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, tilt = 0;
  std::size_t tilt_line = 0;
  bool have_x = false, have_y = false;
  std::string section, line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) continue;  // the title line
    const std::string text = line.substr(0, line.find('#'));
    std::istringstream ls(text);
    std::vector<std::string> w;
    for (std::string t; ls >> t;) w.push_back(t);
    if (w.empty()) continue;
    auto num = [&](std::size_t k) {
      const std::optional<double> v = k < w.size() ? params::parse_real(w[k]) : std::nullopt;
      if (!v) fail(number, "expected a number in column " + std::to_string(k + 1));
      return *v;
    };
    auto whole = [&](std::size_t k, const char* what) {
      const std::optional<std::int64_t> v =
          k < w.size() ? params::parse_integer(w[k]) : std::nullopt;
      if (!v) fail(number, std::string("expected ") + what + " in column " + std::to_string(k + 1));
      return static_cast<long>(*v);
    };
    if (w.size() == 1 && (w[0] == "Atoms" || w[0] == "Velocities")) {
      section = w[0];
      continue;
    }
    if (section.empty()) {
      if (w.size() == 2 && w[1] == "atoms") {
        n_atoms = whole(0, "the number of atoms");
        if (n_atoms < 1) fail(number, "the header says " + w[0] + " atoms; a packing has at least one");
      }
      else if (w.size() == 4 && w[2] == "xlo") xlo = num(0), xhi = num(1), have_x = true;
      else if (w.size() == 4 && w[2] == "ylo") ylo = num(0), yhi = num(1), have_y = true;
      else if (w.size() == 6 && w[3] == "xy") tilt = num(0), tilt_line = number;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(w[0][0]))) fail(number, "unsupported section " + w[0]);
    const long id = whole(0, "an atom id");
    if (section == "Atoms") {
      if (w.size() < 7) fail(number, "an atom_style sphere line needs 7 columns");
      Atom& a = atoms[id];
      if (a.atom_line)
        fail(number, "atom " + w[0] + " is given twice in Atoms (first at line " +
                         std::to_string(a.atom_line) + ")");
      a.atom_line = number;
      a.d = num(2);
      a.density = num(3);
      a.x = num(4);
      a.y = num(5);
      if (!(a.d > 0.0)) fail(number, "atom " + w[0] + " has diameter " + w[2] + "; it must be > 0");
      if (!(a.density > 0.0))
        fail(number, "atom " + w[0] + " has density " + w[3] + "; it must be > 0");
      if (num(6) != 0.0)
        fail(number, "atom " + w[0] + " has z = " + w[6] + "; a 2D packing lies in z = 0");
    } else {
      if (w.size() < 7) fail(number, "a sphere velocity line needs 7 columns");
      Atom& a = atoms[id];
      if (a.velocity_line)
        fail(number, "atom " + w[0] + " is given twice in Velocities (first at line " +
                         std::to_string(a.velocity_line) + ")");
      a.velocity_line = number;
      a.vx = num(1);
      a.vy = num(2);
      a.wz = num(6);
      a.has_velocity = true;
    }
  }
  if (!have_x || !have_y) fail(number, "no xlo xhi / ylo yhi box lines");
  const double L = xhi - xlo;
  if (!(L > 0.0) || std::fabs((yhi - ylo) - L) > 1e-12 * L) fail(number, "the box is not square");
  if (tilt_line && !(std::fabs(tilt) <= 0.5 * L))
    fail(tilt_line, "the tilt xy = " + g17(tilt) + " is outside [-L/2, L/2] for the box side L = " +
                        g17(L) + " (LAMMPS writes a tilt within half the box)");
  for (const auto& [id, a] : atoms)
    if (!a.atom_line)
      fail(a.velocity_line, "atom " + std::to_string(id) + " has a Velocities line but no Atoms line");
  if (n_atoms >= 0 && static_cast<long>(atoms.size()) != n_atoms)
    fail(number, "header says " + std::to_string(n_atoms) + " atoms, found " +
                     std::to_string(atoms.size()));

  dem::SystemState s;
  s.box.L = L;
  s.box.strain = tilt / L;
  const double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
  std::vector<std::pair<std::pair<double, double>, long>> at;  // (position in the box, id)
  for (const auto& [id, a] : atoms) {
    double x = a.x - cx, y = a.y - cy;
    s.box.wrap(x, y);
    at.push_back({{x, y}, id});
    s.particles.add(x, y, a.d);
    dem::Particles& p = s.particles;
    const std::size_t i = p.size() - 1;
    // density * volume gives back m = d^2 only to rounding: keep the SPEC value exactly when
    // that is what the file means, any other mass as the file says.
    const double m = a.density * sphere_volume(a.d);
    p.mass[i] = std::fabs(m - a.d * a.d) <= 1e-14 * m ? a.d * a.d : m;
    p.inertia[i] = p.mass[i] * a.d * a.d / 8.0;
    p.px[i] = a.vx * p.mass[i];
    p.py[i] = a.vy * p.mass[i];
    p.spin[i] = a.wz;
  }
  // Two disks at one position have no contact normal (linear used to fail on it much later).
  std::sort(at.begin(), at.end());
  for (std::size_t k = 1; k < at.size(); ++k)
    if (at[k].first == at[k - 1].first)
      fail(atoms.at(std::max(at[k].second, at[k - 1].second)).atom_line,
           "atoms " + std::to_string(std::min(at[k].second, at[k - 1].second)) + " and " +
               std::to_string(std::max(at[k].second, at[k - 1].second)) +
               " are at the same position");
  return s;
}

}  // namespace fj::interchange

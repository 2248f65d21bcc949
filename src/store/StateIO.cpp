#include "store/StateIO.h"

#include <stdexcept>

namespace fj::store {
namespace {

std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("state: x and y sizes differ");
  std::vector<double> out(2 * a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    out[2 * k] = a[k];
    out[2 * k + 1] = b[k];
  }
  return out;
}

void deinterleave(const Content& c, const std::string& path, std::size_t n, std::vector<double>& a,
                  std::vector<double>& b) {
  const auto& v = c.get<double>(path);
  const auto& shape = c.at(path).shape;
  if (shape.size() != 2 || shape[0] != n || shape[1] != 2)
    throw std::runtime_error("state: " + path + " is not (N, 2)");
  a.resize(n);
  b.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = v[2 * k];
    b[k] = v[2 * k + 1];
  }
}

const std::vector<double>& column(const Content& c, const std::string& path, std::size_t n) {
  const auto& v = c.get<double>(path);
  if (v.size() != n) throw std::runtime_error("state: " + path + " does not have N entries");
  return v;
}

}  // namespace

void put_h5md_header(Content& c) {
  c.set_attribute("h5md", "version", std::vector<std::int64_t>{1, 1});
  c.set_attribute("h5md/author", "name", std::string("fricjam"));
  c.set_attribute("h5md/creator", "name", std::string("fricjam"));
  c.set_attribute("h5md/creator", "version", std::string("0.1.0"));
}

void put_state(Content& c, const dem::SystemState& s, const std::string& prefix) {
  const auto& p = s.particles;
  const std::size_t n = p.size();
  for (const auto* v : {&p.y, &p.px, &p.py, &p.spin, &p.diameter, &p.mass, &p.inertia})
    if (v->size() != n) throw std::invalid_argument("state: particle arrays differ in size");
  put_h5md_header(c);
  const std::string all = prefix + "particles/all/";
  c.put(all + "position", interleave(p.x, p.y), {n, 2});
  c.put(all + "momentum", interleave(p.px, p.py), {n, 2});
  c.put(all + "spin", p.spin);
  c.put(all + "diameter", p.diameter);
  c.put(all + "mass", p.mass);
  c.put(all + "inertia", p.inertia);
  c.set_unit(all + "position", "d0");
  c.set_unit(all + "momentum", "m0 d0/tau");  // peculiar: the streaming velocity left out
  c.set_unit(all + "spin", "1/tau");          // angular velocity
  c.set_unit(all + "diameter", "d0");
  c.set_unit(all + "mass", "m0");
  c.set_unit(all + "inertia", "m0 d0^2");

  const std::string box = all + "box";
  c.set_attribute(box, "dimension", std::int64_t{2});
  c.set_attribute(box, "boundary", std::vector<std::string>{"periodic", "periodic"});
  c.set_attribute(box, "shear", std::string("lees-edwards: images across y faces shift by offset"));
  const double offset = s.box.strain * s.box.L;
  c.put(box + "/edges", std::vector<double>{s.box.L, 0.0, offset, s.box.L}, {2, 2});
  c.put_scalar(box + "/length", s.box.L);
  c.put_scalar(box + "/strain", s.box.strain);
  c.put_scalar(box + "/offset", offset);
  for (const char* length : {"/edges", "/length", "/offset"}) c.set_unit(box + length, "d0");
  c.set_unit(box + "/strain", "1");

  const std::string contacts = prefix + "connectivity/contacts/";
  std::vector<std::uint32_t> ci, cj;
  std::vector<double> delta;
  for (const auto& k : s.contacts) {
    ci.push_back(k.i);
    cj.push_back(k.j);
    delta.push_back(k.delta);
  }
  c.put(contacts + "i", std::move(ci));
  c.put(contacts + "j", std::move(cj));
  c.put(contacts + "delta", std::move(delta));
  c.set_unit(contacts + "delta", "d0");  // the tangential spring's stretch

  const std::string clock = prefix + "clock/";
  c.put_scalar(clock + "dt", s.dt);
  c.put_scalar(clock + "time_origin", s.time_origin);
  c.put_scalar(clock + "step", std::uint64_t{s.step});
  c.put_scalar(clock + "time", s.time());
  c.put_scalar(prefix + "observables/phi", s.packing_fraction());
  for (const char* time : {"dt", "time_origin", "time"}) c.set_unit(clock + time, "tau");
  c.set_unit(prefix + "observables/phi", "1");
}

dem::SystemState get_state(const Content& c, const std::string& prefix) {
  dem::SystemState s;
  auto& p = s.particles;
  const std::string all = prefix + "particles/all/";
  const auto& shape = c.at(all + "position").shape;
  if (shape.size() != 2) throw std::runtime_error("state: position is not (N, 2)");
  const std::size_t n = shape[0];
  deinterleave(c, all + "position", n, p.x, p.y);
  deinterleave(c, all + "momentum", n, p.px, p.py);
  p.spin = column(c, all + "spin", n);
  p.diameter = column(c, all + "diameter", n);
  p.mass = column(c, all + "mass", n);
  p.inertia = column(c, all + "inertia", n);

  s.box.L = c.get_scalar_double(all + "box/length");
  s.box.strain = c.get_scalar_double(all + "box/strain");

  const std::string contacts = prefix + "connectivity/contacts/";
  const auto& ci = c.get<std::uint32_t>(contacts + "i");
  const auto& cj = c.get<std::uint32_t>(contacts + "j");
  const auto& delta = c.get<double>(contacts + "delta");
  if (ci.size() != cj.size() || ci.size() != delta.size())
    throw std::runtime_error("state: contact arrays differ in size");
  s.contacts.reserve(ci.size());
  for (std::size_t k = 0; k < ci.size(); ++k) s.contacts.push_back({ci[k], cj[k], delta[k]});

  const std::string clock = prefix + "clock/";
  s.dt = c.get_scalar_double(clock + "dt");
  s.time_origin = c.get_scalar_double(clock + "time_origin");
  s.step = c.get_scalar_u64(clock + "step");
  return s;
}

}  // namespace fj::store

#pragma once
// A scene's checkpointed state listed once: a scene writes one template over its fields, which
// SceneFieldsOut walks to write the checkpoint and SceneFieldsIn to read it back, as
// Simulation::state_fields does for the engine. Numbers are little-endian (measure/profile_serialization.hpp);
// objects that keep their own state (a table, the profiles, the pourer) save and load themselves.
#include "measure/profile_serialization.hpp"

#include <cstdint>
#include <istream>
#include <memory>
#include <ostream>
#include <string>

namespace sfrdem::scenarios {

struct SceneFieldsOut {
  std::ostream& out;

  template <class Integer>
  void u64(const Integer& v) {
    binary::put_u64(out, static_cast<std::uint64_t>(v));
  }
  void f64(double v) { binary::put_f64(out, v); }
  // An object that saves itself (object.save(out)).
  template <class T>
  void object(const T& o) {
    o.save(out);
  }
  // An object held by pointer and made again before it is read (its settings come from fields
  // read earlier): the writer only saves it.
  template <class T, class Make>
  void remade(const std::unique_ptr<T>& p, Make&&) {
    p->save(out);
  }
  // An object that exists only in some states: a flag, then the object where it is there.
  template <class T, class Make>
  void optional(const std::unique_ptr<T>& p, bool present, Make&&) {
    u64(present && p ? 1 : 0);
    if (present && p) p->save(out);
  }
  // A value read and set through functions (a random stream's state).
  template <class Get, class Set>
  void u64_through(Get&& get, Set&&) {
    u64(get());
  }
};

struct SceneFieldsIn {
  std::istream& in;
  binary::Reader read;

  SceneFieldsIn(std::istream& stream, std::string what) : in(stream), read(stream, std::move(what)) {}

  template <class Integer>
  void u64(Integer& v) {
    v = static_cast<Integer>(read.u64());
  }
  void f64(double& v) { v = read.f64(); }
  template <class T>
  void object(T& o) {
    o.load(in);
  }
  template <class T, class Make>
  void remade(std::unique_ptr<T>& p, Make&& make) {
    p = make();
    p->load(in);
  }
  template <class T, class Make>
  void optional(std::unique_ptr<T>& p, bool, Make&& make) {
    p.reset();
    if (read.u64()) remade(p, make);
  }
  template <class Get, class Set>
  void u64_through(Get&&, Set&& set) {
    set(read.u64());
  }
};

}  // namespace sfrdem::scenarios

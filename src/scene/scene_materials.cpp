#include "scene/scene_materials.h"

#include <cmath>

namespace granbox::scene_detail {
namespace {

const Range& poisson_range() {
  static const Range r = interval(-1.0, false, 0.5, true);
  return r;
}

}  // namespace

MaterialTable::MaterialTable(const Scene& defaults)
    : list_{defaults.grains.material, defaults.intruders.material, defaults.wall_material} {}

void MaterialTable::read(const Section& materials) {
  if (!materials.table()) return;
  for (auto&& [key, node] : *materials.table()) read_one(materials.sub(key.str()));
}

Material MaterialTable::resolve(const Section& s, std::string_view key,
                                const Material& current) const {
  std::string name = current.name;
  s.string(key, name);
  for (const Material& m : list_) {
    if (m.name == name) return m;
  }
  std::vector<std::string_view> known;
  for (const Material& m : list_) known.push_back(m.name);
  s.fail(key, unknown_name_message("material", name, known) + " (or add a [materials." + name +
                  "] table with E, nu and rho)");
}

void MaterialTable::read_one(const Section& s) {
  const std::string name = s.path().substr(std::string("materials.").size());
  Material* m = find(name);
  const bool is_new = m == nullptr;
  Material fresh{name, NAN, NAN, NAN};
  Material& target = is_new ? fresh : *m;
  s.number("E", target.youngs_modulus, positive());
  s.number("nu", target.poisson_ratio, poisson_range());
  s.number("rho", target.density, positive());
  for (std::string_view key : {"E", "nu", "rho"}) {
    if (is_new && !s.has(key)) {
      s.fail(key, "new material \"" + name + "\" needs E, nu and rho; " + std::string(key) +
                      " is missing");
    }
  }
  if (is_new) list_.push_back(fresh);
}

Material* MaterialTable::find(const std::string& name) {
  for (Material& m : list_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace granbox::scene_detail

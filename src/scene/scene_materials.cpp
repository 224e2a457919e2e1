#include "scene/scene_materials.h"

#include <cmath>

namespace granbox::scene_detail {
MaterialTable::MaterialTable(const Scene& defaults)
    : list_{defaults.grains.material, defaults.intruders.material, defaults.wall_material} {}

void MaterialTable::read(const Section& materials, const ReadContext& context) {
  if (!materials.table()) return;
  for (auto&& [key, node] : *materials.table()) read_one(materials.sub(key.str()), context);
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

void MaterialTable::read_one(const Section& s, const ReadContext& context) {
  const std::string name = s.path().substr(std::string("materials.").size());
  Material* m = find(name);
  const bool is_new = m == nullptr;
  Material fresh{name, NAN, NAN, NAN};
  Material& target = is_new ? fresh : *m;
  for (const Key<Material>& k : material_keys().keys) k.read(s, target, context);
  for (const Key<Material>& k : material_keys().keys) {
    if (is_new && !s.has(k.name)) {
      s.fail(k.name, "new material \"" + name + "\" needs E, nu and rho; " + std::string(k.name) +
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

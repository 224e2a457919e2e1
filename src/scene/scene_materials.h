#pragma once
// The materials a scene can name: the built-in ones (the defaults of core/scene.h:
// polyurethane, steel, glass), overridden or extended by [materials.<name>] tables.
#include <string>
#include <string_view>
#include <vector>

#include "core/material.h"
#include "core/scene.h"
#include "scene/key_table.h"
#include "scene/toml_access.h"

namespace granbox::scene_detail {

class MaterialTable {
 public:
  explicit MaterialTable(const Scene& defaults);

  // Reads every [materials.<name>] table: a built-in name overrides the keys it gives, a
  // new name must give E, nu and rho.
  void read(const Section& materials, const ReadContext& context);

  // The material named by `key` in section s (current.name when the key is absent).
  Material resolve(const Section& s, std::string_view key, const Material& current) const;

 private:
  void read_one(const Section& s, const ReadContext& context);
  Material* find(const std::string& name);

  std::vector<Material> list_;
};

}  // namespace granbox::scene_detail

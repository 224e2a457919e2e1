#pragma once
// One declarative row per scene key. A settings struct of core/scene.h has one Table here: each
// row names its key, unit, what is allowed, what it means, and how it is read (with its checks)
// and written. The reader, the unknown-key check, the resolved-scene writer, `granbox keys` and
// the generated tables of docs/scene-format.md all come from these rows (scene_tables.cpp), so
// a new key is one row. Recipe: ARCHITECTURE.md, "Add a scene key".
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "scene/toml_access.h"

namespace granbox::scene_detail {

class MaterialTable;

// What a row's reader may need beyond its own table.
struct ReadContext {
  const Scene& scene;                 // the scene as read so far (tables are read in order)
  const MaterialTable& materials;     // the built-in and the file's [materials.<name>]
  const std::string& base_directory;  // the scene file's directory (relative paths)
};

// TOML text of a key's value; none: the key is not written (an unset optional, an alias).
using ValueText = std::optional<std::string>;

template <class S>
struct Key {
  std::string_view name;     // the key, e.g. "Lx"
  std::string_view unit;     // SI unit or "-" (docs)
  std::string allowed;       // docs: the values allowed, e.g. "> 0" (made from the range)
  std::string_view note;     // docs: what it means and the rules it shares with other keys
  std::string_view comment;  // the resolved scene's comment after the value
  std::function<void(const Section&, S&, const ReadContext&)> read;  // leaves S when absent
  std::function<ValueText(const S&)> write;
  std::string_view default_text = {};  // docs default when it is not the struct's default
};

template <class S>
struct Table {
  std::vector<Key<S>> keys;
  // Rules between this table's keys, after every row is read (e.g. sample_interval <= duration).
  std::function<void(const Section&, S&, const ReadContext&)> check = {};
};

std::string point_text(const Vec2& p);
std::string quoted(const std::string& s);
std::string names_text(const std::vector<std::string_view>& names);  // "\"a\", \"b\" or \"c\""
std::string toml_key(const std::string& key);  // bare when it can be, else quoted

// Row builders. `at` is a pointer to a data member (&RunSpec::duration) or a callable that
// returns a reference to the field ([](auto& s) -> auto& { return s.cell.length_x; }).
namespace row {

template <class S, class At>
Key<S> number(std::string_view name, At at, Range range, std::string_view unit,
              std::string_view comment, std::string_view note = {}) {
  return {name,
          unit,
          range.describe(),
          note,
          comment,
          [=](const Section& s, S& o, const ReadContext&) {
            s.number(name, std::invoke(at, o), range);
          },
          [=](const S& o) -> ValueText { return format_number(std::invoke(at, o)); }};
}

template <class S, class At>
Key<S> integer(std::string_view name, At at, int min, int max, std::string_view unit,
               std::string_view comment, std::string_view note = {}) {
  return {name,
          unit,
          "integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
          note,
          comment,
          [=](const Section& s, S& o, const ReadContext&) {
            s.integer(name, std::invoke(at, o), min, max);
          },
          [=](const S& o) -> ValueText { return std::to_string(std::invoke(at, o)); }};
}

template <class S, class At>
Key<S> boolean(std::string_view name, At at, std::string_view comment, std::string_view note = {}) {
  return {name,
          "-",
          "true or false",
          note,
          comment,
          [=](const Section& s, S& o, const ReadContext&) { s.boolean(name, std::invoke(at, o)); },
          [=](const S& o) -> ValueText { return std::invoke(at, o) ? "true" : "false"; }};
}

// An enum field whose values are the strings of `names()` (index = enum value).
template <class S, class At>
Key<S> choice(std::string_view name, At at, const std::vector<std::string_view>& (*names)(),
              std::string_view comment, std::string_view note = {}) {
  return {name,
          "-",
          names_text(names()),
          note,
          comment,
          [=](const Section& s, S& o, const ReadContext&) {
            std::size_t index = 0;
            auto& field = std::invoke(at, o);
            if (s.choice(name, names(), index))
              field = static_cast<std::remove_reference_t<decltype(field)>>(index);
          },
          [=](const S& o) -> ValueText {
            return quoted(std::string(names().at(static_cast<std::size_t>(std::invoke(at, o)))));
          }};
}

// A string field that holds one of the names `names()` gives (engines, laws: the registries).
template <class S, class At>
Key<S> named(std::string_view name, At at, std::vector<std::string_view> (*names)(),
             std::string_view comment, std::string_view note = {}) {
  return {name,
          "-",
          names_text(names()),
          note,
          comment,
          [=](const Section& s, S& o, const ReadContext&) {
            const std::vector<std::string_view> allowed = names();
            std::size_t index = 0;
            if (s.choice(name, allowed, index)) std::invoke(at, o) = std::string(allowed[index]);
          },
          [=](const S& o) -> ValueText { return quoted(std::invoke(at, o)); }};
}

// Any other key: its own reader and writer (materials by name, a path, a point, an alias).
template <class S>
Key<S> custom(std::string_view name, std::string_view unit, std::string allowed,
              std::string_view comment, std::string_view note,
              std::function<void(const Section&, S&, const ReadContext&)> read,
              std::function<ValueText(const S&)> write, std::string_view default_text = {}) {
  return {name,        unit, std::move(allowed), note, comment, std::move(read), std::move(write),
          default_text};
}

}  // namespace row

// Writes "key = value  # comment" lines under [table] headers (the resolved scene's layout).
class TomlWriter {
 public:
  void table(const std::string& header);
  void line(const std::string& key, const std::string& value, const std::string& comment);
  void raw(const std::string& text) { out_ += text; }
  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

// A documented row, for `granbox keys` and docs/scene-format.md.
struct KeyDoc {
  std::string name, unit, default_text, allowed;  // allowed: the values and the note
};

// A Table bound to its place in the document and its struct inside Scene.
struct SceneTable {
  std::string path;                      // dotted path, "" for the document root
  std::vector<std::string_view> keys;    // value keys (aliases included)
  std::vector<std::string_view> tables;  // sub-table names ("*": any name)
  std::function<void(const Section& table, Scene&, const ReadContext&)> read;
  std::function<void(TomlWriter&, const Scene&)> write;  // header and every written key
  std::function<std::vector<KeyDoc>()> docs;             // defaults of Scene{}
};

// Binds `table` to `path`; `project` returns the struct inside a Scene (const or not), e.g.
// [](auto& s) -> auto& { return s.run; }.
template <class S, class Project>
SceneTable bind(std::string path, Table<S> table, Project project,
                std::vector<std::string_view> tables = {}) {
  SceneTable t;
  t.path = std::move(path);
  for (const Key<S>& k : table.keys) t.keys.push_back(k.name);
  t.tables = std::move(tables);
  t.read = [table, project](const Section& s, Scene& scene, const ReadContext& context) {
    S& target = project(scene);
    for (const Key<S>& k : table.keys) k.read(s, target, context);
    if (table.check) table.check(s, target, context);
  };
  t.write = [table, project, path = t.path](TomlWriter& w, const Scene& scene) {
    const S& source = project(scene);
    if (!path.empty() && !table.keys.empty()) w.table(path);
    for (const Key<S>& k : table.keys)
      if (const ValueText v = k.write(source))
        w.line(std::string(k.name), *v, std::string(k.comment));
  };
  t.docs = [table, project]() {
    const Scene defaults;
    std::vector<KeyDoc> rows;
    for (const Key<S>& k : table.keys) {
      std::string given(k.default_text);
      if (given.empty()) given = k.write(project(defaults)).value_or("-");
      std::string allowed = k.allowed;
      if (!k.note.empty()) allowed += (allowed.empty() ? "" : "; ") + std::string(k.note);
      rows.push_back({std::string(k.name), std::string(k.unit), given, allowed});
    }
    return rows;
  };
  return t;
}

// Every table of the format, in the resolved scene's order (root first). The materials'
// tables (materials.*) are read by MaterialTable, in scene_materials.cpp, from their rows here.
const std::vector<SceneTable>& scene_tables();
const SceneTable* find_scene_table(std::string_view path);
const Table<Material>& material_keys();

}  // namespace granbox::scene_detail

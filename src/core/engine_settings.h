#pragma once
// Each engine's own settings (the run.<engine>.* scene keys), held in RunSpec without core naming
// their types. The struct and its key table live in the engine's folder
// (engines/<name>/<name>_settings.h), whose accessor reads them through get<S>(): an engine that
// was never set holds its defaults. ARCHITECTURE.md, "Add an engine".
#include <memory>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

namespace granbox {

class EngineSettings {
 public:
  EngineSettings() = default;
  EngineSettings(const EngineSettings& other) {
    for (const auto& e : other.entries_) entries_.push_back(e->clone());
  }
  EngineSettings& operator=(const EngineSettings& other) {
    if (this != &other) {
      EngineSettings copy(other);
      entries_.swap(copy.entries_);
    }
    return *this;
  }
  EngineSettings(EngineSettings&&) noexcept = default;
  EngineSettings& operator=(EngineSettings&&) noexcept = default;
  ~EngineSettings() = default;

  // The settings of type S, made with S's defaults on first use.
  template <class S>
  S& get() {
    if (Base* e = find(typeid(S))) return static_cast<Entry<S>*>(e)->value;
    entries_.push_back(std::make_unique<Entry<S>>());
    return static_cast<Entry<S>*>(entries_.back().get())->value;
  }
  // The settings of type S; S's defaults when none were set.
  template <class S>
  const S& get() const {
    if (const Base* e = find(typeid(S))) return static_cast<const Entry<S>*>(e)->value;
    static const S defaults{};
    return defaults;
  }

  // Every engine's settings equal, one that was never set counting as its defaults.
  bool operator==(const EngineSettings& other) const {
    for (const auto& e : entries_) {
      const Base* o = other.find(e->type());
      if (o ? !e->equals(*o) : !e->is_default()) return false;
    }
    for (const auto& o : other.entries_)
      if (!find(o->type()) && !o->is_default()) return false;
    return true;
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> clone() const = 0;
    virtual std::type_index type() const = 0;
    virtual bool equals(const Base& other) const = 0;  // other has the same type
    virtual bool is_default() const = 0;
  };
  template <class S>
  struct Entry final : Base {
    S value{};
    std::unique_ptr<Base> clone() const override { return std::make_unique<Entry>(*this); }
    std::type_index type() const override { return typeid(S); }
    bool equals(const Base& other) const override {
      return value == static_cast<const Entry&>(other).value;
    }
    bool is_default() const override { return value == S{}; }
  };

  Base* find(std::type_index type) const {
    for (const auto& e : entries_)
      if (e->type() == type) return e.get();
    return nullptr;
  }

  std::vector<std::unique_ptr<Base>> entries_;
};

}  // namespace granbox

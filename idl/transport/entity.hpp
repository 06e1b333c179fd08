#pragma once
// Owning handle of one Cyclone DDS entity (participant, topic, publisher, subscriber, writer,
// reader, condition, waitset): deleted with dds_delete when the handle goes, move-only.
#include <utility>

#include <dds/dds.h>

namespace aero::transport {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) : e_(e) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& o) noexcept : e_(std::exchange(o.e_, 0)) {}
  Entity& operator=(Entity&& o) noexcept {
    if (this != &o) {
      reset();
      e_ = std::exchange(o.e_, 0);
    }
    return *this;
  }
  ~Entity() { reset(); }

  [[nodiscard]] dds_entity_t get() const { return e_; }
  explicit operator bool() const { return e_ > 0; }
  void reset() {
    if (e_ > 0) dds_delete(e_);
    e_ = 0;
  }

 private:
  dds_entity_t e_ = 0;
};

}  // namespace aero::transport

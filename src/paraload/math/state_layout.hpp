// What each component of an integrator's state is, for the error norm
// (docs/numerics.md, "State layout and error norm"): a position (measured
// from an arbitrary origin: absolute tolerance only) or a rate (absolute
// and relative tolerance), and its scale (the unit its absolute tolerance
// is counted in: component i is held to atol * scale_i).
//
// The model builds its layout once (dynamics/packed_state.hpp); a component
// that adds states appends its own block at the end, and its states are
// packed at the indices append() returns.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace paraload {

enum class StateKind : unsigned char {
    position,  // tolerance atol * scale
    rate,      // tolerance atol * scale + rtol * |value|
};

struct StateComponent {
    std::string name;  // "forebody.z", "canopy.area": unique within a layout
    StateKind kind = StateKind::rate;
    double scale = 1.;  // > 0, in the component's SI unit
};

class StateLayout {
  public:
    StateLayout() = default;

    // Appends one component; returns its index. Throws std::invalid_argument
    // for a name already in the layout or a scale that is not positive and
    // finite.
    std::size_t append(std::string name, StateKind kind, double scale = 1.) {
        if (!(scale > 0.) || !std::isfinite(scale))
            throw std::invalid_argument("state layout: the scale of '" + name +
                                        "' must be positive and finite");
        if (find(name))
            throw std::invalid_argument("state layout: '" + name + "' is already a component");
        components_.push_back({std::move(name), kind, scale});
        return components_.size() - 1;
    }

    // Appends every component of `block`, each name prefixed with `prefix`
    // (e.g. "canopy."); returns the index of the block's first component.
    std::size_t append(const StateLayout& block, std::string_view prefix = {}) {
        const std::size_t offset = size();
        const std::vector<StateComponent> added = block.components_;  // block may be *this
        for (const StateComponent& c : added) append(std::string(prefix) + c.name, c.kind, c.scale);
        return offset;
    }

    std::size_t size() const { return components_.size(); }
    const StateComponent& operator[](std::size_t i) const { return components_[i]; }
    std::vector<StateComponent>::const_iterator begin() const { return components_.begin(); }
    std::vector<StateComponent>::const_iterator end() const { return components_.end(); }

    std::optional<std::size_t> find(std::string_view name) const {
        for (std::size_t i = 0; i < components_.size(); ++i)
            if (components_[i].name == name) return i;
        return std::nullopt;
    }

  private:
    std::vector<StateComponent> components_;
};

}  // namespace paraload

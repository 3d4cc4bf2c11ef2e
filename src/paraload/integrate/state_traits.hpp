// The state types the integrators take: a fixed size, std::array<double, N>
// (no allocation; the current model's StateVector), or a size chosen at run
// time, std::vector<double> (what Boost.Odeint's range algebra and resizing
// take as they are; the Rosenbrock's linear algebra maps its storage).
// Everything an integrator needs beyond size() and operator[] is here.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace paraload {

template <typename S>
struct StateTraits;

template <std::size_t N>
struct StateTraits<std::array<double, N>> {
    static constexpr int kEigenSize = static_cast<int>(N);  // Eigen's compile-time size
    template <typename T>
    using Array = std::array<T, N>;  // one T per component
    static std::array<double, N> zeros(std::size_t) { return {}; }
    template <typename T>
    static Array<T> array(std::size_t, T value) {
        Array<T> a;
        a.fill(value);
        return a;
    }
    static void resize(std::array<double, N>&, std::size_t) {}
};

template <>
struct StateTraits<std::vector<double>> {
    static constexpr int kEigenSize = Eigen::Dynamic;
    template <typename T>
    using Array = std::vector<T>;
    static std::vector<double> zeros(std::size_t n) { return std::vector<double>(n, 0.); }
    template <typename T>
    static Array<T> array(std::size_t n, T value) {
        return Array<T>(n, value);
    }
    static void resize(std::vector<double>& x, std::size_t n) { x.resize(n); }
};

// A zero state of x's size.
template <typename S>
S zeros_like(const S& x) {
    return StateTraits<S>::zeros(x.size());
}

// Gives y the size of x (a no-op for a fixed size).
template <typename S>
void resize_like(S& y, const S& x) {
    StateTraits<S>::resize(y, x.size());
}

}  // namespace paraload

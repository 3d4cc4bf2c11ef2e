// The cases and helpers the adaptive integrators' tests share
// (adaptive_integrator_test.cpp: dopri5; rosenbrock_integrator_test.cpp:
// ros34pw2): the sample deck under the manual's equations, a stiff riser
// variant, and what the observer saw.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::test {

inline Case sample_deck_case() {
    const Deck deck =
        read_deck_file(std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck");
    Case c = deck.runs.at(0);
    c.run.print_every1 = c.run.print_every2 = 1 << 30;  // no printed rows between the ends
    return c;
}

// A light decelerator (MP = 20 kg) on a stiff riser (KKS = 4e6 N/m) with a
// stiff bridle (KH1 = KH2 = 4e7 N/m): K = 6.7e6 N/m against 166 kg at the
// start, omega = 201 rad/s, so RK4 at the deck's DT = 0.025 s has omega DT
// = 5.0, beyond its limit 2.83. (With the deck's bridle, K = 1.3e6 N/m and
// omega DT = 2.2: RK4 stays stable.) The riser snaps slack at 0.0124 s and
// taut again at 0.0193 s.
inline Case stiff_case() {
    Case c = sample_deck_case();
    c.decelerator.mass = 20.;
    c.riser.spring_constant.y = {4e6, 4e6};
    c.bridle.leg1_stiffness = c.bridle.leg2_stiffness = 4e7;
    c.run.end_time = 2.;
    return c;
}

inline Model manual_model(const Case& c) {
    return build_model(c, ModelOptions::manual());
}

inline const Event* first_event(const RunResult& r, EventKind kind) {
    for (const Event& e : r.events)
        if (e.kind == kind) return &e;
    return nullptr;
}

// The state the observer saw at time `at` (within 1e-9 s), or NaN.
struct StateAt {
    double time = -1;
    State state{};
    Evaluation evaluation{};
};
inline StateAt run_and_take(const Model& m, const IntegratorSettings& s, double at,
                            RunResult* result = nullptr) {
    StateAt out;
    StepObserver observer;
    observer.on_step = [&](double t, const State& st, const Evaluation& e) {
        if (std::fabs(t - at) < 1e-9) out = {t, st, e};
    };
    RunResult r = run_case(m, 1, s, &observer);
    if (result) *result = std::move(r);
    return out;
}

// Largest component of a - b, each relative to |b| + 1 (m, m/s, rad, rad/s).
inline double state_difference(const State& a, const State& b) {
    const StateVector x = pack(a), y = pack(b);
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        d = std::max(d, std::fabs(x[i] - y[i]) / (std::fabs(y[i]) + 1.));
    return d;
}

}  // namespace paraload::test

// The right-hand side of the sample deck's full descent (manual equations)
// behind a plain C interface, for rosenbrock_probe.cpp, which must be
// compiled as C++17: Boost 1.74's uBLAS (which Odeint's rosenbrock4 needs)
// does not compile as C++20 (std::allocator::construct is gone).
#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"

namespace {
paraload::Model* model = nullptr;
}

void probe_init(const char* deck, double* x0) {
    using namespace paraload;
    Case c = read_deck_file(deck).runs.at(0);
    c.run.end_time = 400.;
    c.run.end_altitude = 0.;
    model = new Model(build_model(c, ModelOptions::manual()));
    const StateVector x = pack(initial_state(*model));
    for (std::size_t i = 0; i < x.size(); ++i) x0[i] = x[i];
}

void probe_rhs(const double* x, double t, double* dxdt, double* tension) {
    using namespace paraload;
    StateVector y{};
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = x[i];
    Evaluation e{};
    evaluate(*model, t, unpack(y), ReactionControlState{}, e);
    const StateVector d = derivative(unpack(y), e.acceleration);
    for (std::size_t i = 0; i < d.size(); ++i) dxdt[i] = d[i];
    *tension = e.tether.tension;
}

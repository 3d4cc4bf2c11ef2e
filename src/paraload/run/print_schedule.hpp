// When a run prints: the blocks' times (T0 + k DTP1 DT1 up to TDTC, then
// every DTP2 DT2) for the adaptive run, and how many blocks to expect.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "paraload/case.hpp"

namespace paraload::run_internal {

// The printed blocks a run will make, roughly, so that their vector is
// allocated once: regrowing it (and faulting in its new pages) costs more
// than writing them. Capped, and 0 for a case whose times make no sense.
inline std::size_t expected_blocks(const RunControl& rc) {
    constexpr double kMost = 1 << 20;
    const double first = rc.step1 * rc.print_every1, second = rc.step2 * rc.print_every2;
    if (!(first > 0) || !(second > 0)) return 0;
    const double switch_time = std::clamp(rc.step_switch_time, rc.start_time, rc.end_time);
    const double n = (switch_time - rc.start_time) / first + (rc.end_time - switch_time) / second;
    return n >= 0 ? static_cast<std::size_t>(std::min(n, kMost)) + 4 : 0;
}

// Printed rows at T0 + k DTP1 DT1 up to TDTC, then every DTP2 DT2 from the
// last of those (times as products, so they do not drift).
class PrintSchedule {
  public:
    PrintSchedule(const RunControl& rc)
        : base_(rc.start_time),
          period_(rc.print_every1 * rc.step1),
          switch_(rc.step_switch_time),
          period2_(rc.print_every2 * rc.step2) {}
    double next() {
        if (k_ > 0 && !(period_ > 0.)) return HUGE_VAL;  // no schedule (DTP or DT zero)
        double t = base_ + static_cast<double>(k_) * period_;
        if (!switched_ && t > switch_ + 1e-9 * period_) {
            base_ = base_ + static_cast<double>(k_ - 1) * period_;
            period_ = period2_;
            k_ = 1;
            switched_ = true;
            if (!(period_ > 0.)) return HUGE_VAL;
            t = base_ + period_;
        }
        return t;
    }
    void advance() { ++k_; }
    double tolerance() const {
        const double p = std::min(period_, period2_);
        return p > 0. && std::isfinite(p) ? 1e-9 * p : 0.;
    }

  private:
    double base_, period_, switch_, period2_;
    long k_ = 0;
    bool switched_ = false;
};

}  // namespace paraload::run_internal

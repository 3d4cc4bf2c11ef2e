#include "paraload/io/output/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

namespace paraload {
namespace {

double steady_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

bool stderr_is_terminal() {
    return isatty(fileno(stderr)) == 1;
}

Progress::Progress(std::ostream& out, TerminalCheck is_terminal, ProgressOptions options,
                   Clock clock)
    : out_(out),
      active_(is_terminal ? is_terminal() : false),
      options_(options),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)) {
    started_ = clock_();
}

Progress::~Progress() {
    finish();
}

void Progress::begin_run(int run_number, double end_time) {
    finish();
    run_ = run_number;
    end_time_ = end_time;
}

void Progress::update(double t) {
    if (!active_) {
        if (!(options_.log_interval > 0.)) return;
        const double now = clock_();
        if (now - (logged_ ? last_draw_ : started_) < options_.log_interval) return;
        out_ << text(t) << '\n' << std::flush;
        logged_ = true;
        last_draw_ = now;
        return;
    }
    const double now = clock_();
    if (now - started_ < options_.delay) return;
    if (shown_ && now - last_draw_ < options_.interval) return;
    std::string line = text(t);
    const std::size_t width = line.size();
    // Blank out what is left of a longer previous line.
    if (width < width_) line.append(width_ - width, ' ');
    out_ << '\r' << line << std::flush;
    width_ = std::max(width_, width);
    shown_ = true;
    last_draw_ = now;
}

std::string Progress::text(double t) const {
    char buffer[96];
    const int n =
        std::snprintf(buffer, sizeof buffer, "run %d: T = %.1f / %.1f s", run_, t, end_time_);
    return std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
}

void Progress::finish() {
    if (!shown_) return;
    out_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
    shown_ = false;
    width_ = 0;
}

StepObserver Progress::observer() {
    return StepObserver{[this](double t, const State&, const Evaluation&) { update(t); }};
}

}  // namespace paraload

// SIGINT and SIGTERM stop a run at its next step instead of killing the
// process: the handler sets the flag that IntegratorSettings::stop_request
// points to, the command keeps what was computed as FILE.partial and exits
// 128 + the signal (130, 143). A second signal kills as usual.
#pragma once

#include <atomic>
#include <csignal>

namespace paraload::app {

inline std::atomic<bool> stop_requested{false};
inline volatile std::sig_atomic_t stop_signal = 0;

extern "C" inline void on_stop_signal(int signal) {
    stop_signal = signal;
    stop_requested.store(true);
}

inline void install_stop_handlers() {
    static_assert(std::atomic<bool>::is_always_lock_free);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

// 130 for SIGINT, 143 for SIGTERM.
inline int interrupted_status() {
    return 128 + static_cast<int>(stop_signal);
}

inline const char* stop_signal_name() {
    return stop_signal == SIGTERM ? "SIGTERM" : "SIGINT";
}

}  // namespace paraload::app

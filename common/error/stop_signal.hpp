#pragma once
// SIGTERM and SIGINT as a request to stop between commands: the handler only records the
// signal; the coupler looks at it after every committed step and ends the run cleanly (STOP to
// the nodes, summary.json "stopped", exit 128 + signal); a physics node looks after every command.
namespace aero {

/// Installs the handlers (once; later calls do nothing).
void install_stop_handlers();
/// The signal received (SIGTERM or SIGINT), 0 if none.
[[nodiscard]] int stop_requested();
/// "SIGTERM" / "SIGINT" / "signal N".
const char* signal_name(int sig);

}  // namespace aero

#pragma once
/// \file interrupt.h
/// \brief SIGINT and SIGTERM: a flag set by the signal handler, polled by the
/// application's loops.
///
/// The handler only stores into a lock-free atomic flag (async-signal-safe).
/// The run loop polls it once per control period (runToFolder's observer), the
/// sweep's and reproduce's workers through the runs they make, and the plots
/// after gnuplot: throwIfInterrupted() throws Interrupted, whose unwinding
/// removes the temporary folders (AtomicOutputDir), and withExitStatus() turns
/// it into one line, `episervo: interrupted`, and exit status 130. The core
/// knows nothing of it.

namespace episervo {
namespace app {

/// The exit status of an interrupted command (SIGINT or SIGTERM): 128 + SIGINT,
/// as a shell reports Ctrl-C.
constexpr int kExitInterrupted = 130;

/// Thrown by throwIfInterrupted(). Not a std::exception, so that no `catch
/// (const std::exception&)` takes an interruption for a failure of the run (a
/// sweep trial's error, a plot's warning).
struct Interrupted {};

/// Installs the handlers of SIGINT and SIGTERM (once; the executable's main()
/// calls it). The first signal sets the flag; the handler is then reset, so
/// that a second signal ends the process at once.
void installInterruptHandlers();

/// True once SIGINT or SIGTERM has arrived (always false without
/// installInterruptHandlers()).
bool interruptRequested();

/// Throws Interrupted when interruptRequested().
void throwIfInterrupted();

}  // namespace app
}  // namespace episervo

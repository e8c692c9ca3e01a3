#pragma once
/// \file exit_status.h
/// \brief The exit statuses of the command line (README, "Running a scenario") and the one place
///        that maps exceptions onto them.

#include <functional>
#include <ostream>

namespace episervo {
namespace app {

/// 0: done (a run that did not converge is done: its summary says so); 1: any
/// other failure; 2: bad input (configuration, scene, arguments, an output
/// folder that may not be written); 130 (kExitInterrupted, app/interrupt.h):
/// ended by SIGINT or SIGTERM.
enum ExitStatus { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

/// Runs \p body and returns its status; an exception becomes one line on \p err
/// and a status: Interrupted `episervo: interrupted`, kExitInterrupted;
/// io::InputError and ConfigError (bad input) `episervo: MESSAGE`, kExitBadInput; any other
/// std::exception `episervo: error: MESSAGE`, kExitFailure. Every subcommand runs through it.
int withExitStatus(std::ostream& err, const std::function<int()>& body);

}  // namespace app
}  // namespace episervo

#pragma once
/// \file keys_command.h
/// \brief `episervo keys`: every scenario key, its default, unit and meaning (the README's table).

#include <ostream>

namespace episervo {
namespace app {

/// Prints io::scenarioKeysMarkdown() on \p out; returns kExitOk.
int printKeys(std::ostream& out);

}  // namespace app
}  // namespace episervo

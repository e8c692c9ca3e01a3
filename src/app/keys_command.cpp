#include "episervo/app/keys_command.h"

#include "episervo/app/exit_status.h"
#include "episervo/io/scenario_yaml.h"

namespace episervo {
namespace app {

int printKeys(std::ostream& out) {
  out << io::scenarioKeysMarkdown();
  return kExitOk;
}

}  // namespace app
}  // namespace episervo

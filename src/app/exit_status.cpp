#include "episervo/app/exit_status.h"

#include <exception>

#include "episervo/app/interrupt.h"
#include "episervo/io/yaml_strict.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace app {

int withExitStatus(std::ostream& err, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Interrupted&) {
    err << "episervo: interrupted\n";
    return kExitInterrupted;
  } catch (const io::InputError& e) {
    err << "episervo: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ConfigError& e) {
    err << "episervo: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "episervo: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace app
}  // namespace episervo

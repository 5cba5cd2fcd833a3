// flexhex generate KIND -o FILE  (wired to the generate module once it lands)
#include "cli_common.hpp"

namespace flexhex::cli {
void addGenerateCommand(CLI::App&, CommandBody&) {}
}  // namespace flexhex::cli

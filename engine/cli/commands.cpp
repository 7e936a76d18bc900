#include "cli/commands.h"
namespace gbr {
int runCli(int, char**) { return 0; }
}

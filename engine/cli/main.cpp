#include "cli/commands.h"

int main(int argc, char** argv) { return gbr::runCli(argc, argv); }

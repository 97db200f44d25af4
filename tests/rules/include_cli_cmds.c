/* include_cli_cmds.c - includes the command line's header (src/cli).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "cli_cmds.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

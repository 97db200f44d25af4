/* include_reference.c - includes a reference-wing header (src/tools/reference).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "reference.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

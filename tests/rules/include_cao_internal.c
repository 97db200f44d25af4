/* include_cao_internal.c - includes the library's private header (src/lib).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "cao_internal.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

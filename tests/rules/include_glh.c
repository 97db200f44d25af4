/* include_glh.c - includes the GL layer's helpers (src/gl).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "glh.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

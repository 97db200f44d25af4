/* include_curvao.c - includes the public header (src/curvao).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "curvao.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

/* include_scene.c - includes a scene-wing header (src/tools/scene).
 * tests/rules/CMakeLists.txt builds it in a room that may see it and in
 * rooms that may not. */
#include "scene.h"

int rule_probe(void);
int rule_probe(void)
{
    return 0;
}

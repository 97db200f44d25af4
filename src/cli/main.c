/* main.c - the curvao command line: subcommand dispatch. */
#include "cli_cmds.h"
#ifdef CURVAO_HAVE_VIEWER
#include "viewer.h"
#endif

#include <stdio.h>
#include <string.h>

static const struct {
    const char *name, *summary;
    int (*run)(int argc, char **argv);
} k_commands[] = {
    {"render", "G-buffer, AO of one method, shaded image", cli_cmd_render},
    {"reference", "ray-traced reference AO (Embree)", cli_cmd_reference},
    {"bench", "timing and error of every method against the reference",
     cli_cmd_bench},
#ifdef CURVAO_HAVE_VIEWER
    {"view", "interactive window: orbit, method and knobs, live ms",
     viewer_main},
#endif
};

static void usage(FILE *f)
{
    fprintf(f, "usage: curvao COMMAND [options]   (curvao COMMAND --help)\n\n"
               "commands:\n");
    for (size_t i = 0; i < sizeof k_commands / sizeof k_commands[0]; i++)
        fprintf(f, "  %-10s %s\n", k_commands[i].name, k_commands[i].summary);
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 ||
        strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    for (size_t i = 0; i < sizeof k_commands / sizeof k_commands[0]; i++)
        if (strcmp(argv[1], k_commands[i].name) == 0)
            return k_commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "curvao: unknown command \"%s\"\n", argv[1]);
    usage(stderr);
    return 2;
}

/* cli_cmds.h - the subcommands; each takes argv from its own name on and
 * returns an exit code: 0 ok, 1 a run failed, 2 bad usage or bad input
 * (nothing written). */
#ifndef CURVAO_CLI_CMDS_H
#define CURVAO_CLI_CMDS_H

enum { CLI_OK = 0, CLI_FAILED = 1, CLI_USAGE = 2 };

int cli_cmd_render(int argc, char **argv);
int cli_cmd_reference(int argc, char **argv);
int cli_cmd_bench(int argc, char **argv);

#endif

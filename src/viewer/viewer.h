/* viewer.h - `curvao view`: the interactive viewer (GLFW window, Dear ImGui
 * panel). A room of its own (src/viewer): it uses the tool wings for the
 * scene, G-buffer and composite and drives AO only through curvao.h.
 * Prefix `viewer_` / `ui_`. Built only with CURVAO_VIEWER. */
#ifndef CURVAO_VIEWER_H
#define CURVAO_VIEWER_H

/* argv[0] is "view"; returns 0 ok, 1 failed, 2 bad usage (as the CLI). */
int viewer_main(int argc, char **argv);

#endif

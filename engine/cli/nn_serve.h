/* nn_serve: `nurnie serve STYLE FRAME` — the studio, a local web page that
 * shows the ship in an orbit view and runs it again as its parameters change.
 *
 * Owns (nn_serve.c): the command and its options, and the main loop that
 * moves the studio's state on (nn_serve_studio: starts and cancels
 * generations), watches the style, its packs and the frame as --watch does,
 * and stops on Ctrl-C. The HTTP side is nn_serve_http, which answers from
 * that state through the calls below (nn_serve_studio.c), on its own thread;
 * every call takes the state's lock. */
#ifndef NN_SERVE_H
#define NN_SERVE_H

#include <stddef.h>
#include <stdint.h>

int nn_cmd_serve(int argc, char **argv);

typedef struct nn_studio nn_studio;

/* An answer: an HTTP status, and a malloc'd JSON body (NULL: none). */
typedef struct nn_answer {
    int status;
    char *body;
} nn_answer;

/* GET /api/style: the parameters, as nurnie.studio describes them. */
nn_answer nn_studio_style(nn_studio *s);
/* GET /api/state: what runs, its progress, the ship shown, the last error. */
nn_answer nn_studio_state(nn_studio *s);
/* POST /api/run {"seed": N, "params": {...}}: checked, then queued (the
 * running generation is cancelled); 400 with the message when refused. */
nn_answer nn_studio_run(nn_studio *s, const char *body, size_t n);
/* POST /api/export {"format": "obj"|"glb"|"ply"}: the shown ship in that
 * format, made after any view generation waiting. */
nn_answer nn_studio_export(nn_studio *s, const char *body, size_t n);

/* The current file of an output (a name of the route table: "ship.glb",
 * "layout.svg", ...), opened; -1 when there is none yet. *download: the name
 * to offer for saving it. */
int nn_studio_open(nn_studio *s, const char *file, uint64_t *size, char *download, size_t n);

#endif

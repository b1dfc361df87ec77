/* nn_serve_http: the studio's HTTP server (libmicrohttpd, one internal
 * polling thread).
 *
 * Owns: the table of routes — the page's own assets, three.js and its
 * loaders from Debian's libjs-three, the studio's API and its current
 * outputs — and what every request must pass before any of them answers:
 * the token (403 without it), a known route (404; no part of a request's path
 * ever reaches the file system), the route's method (405), a body of at most
 * NN_HTTP_BODY_MAX bytes (413). Connections are bounded in number, in memory
 * and in idle time, so a flood or a slow client cannot take the server. */
#ifndef NN_SERVE_HTTP_H
#define NN_SERVE_HTTP_H

#include "nn_error.h"
#include "nn_serve.h"

#define NN_HTTP_BODY_MAX (64 * 1024)
#define NN_HTTP_TOKEN_LEN 32

typedef struct nn_http nn_http;

typedef struct nn_http_config {
    const char *listen;    /* the address to bind, "127.0.0.1" by default */
    int port;              /* 0: any free port */
    const char *web_dir;   /* the page's assets (index.html, studio.js, studio.css) */
    const char *three_dir; /* libjs-three's folder (/usr/share/javascript/three) */
    const char *token;     /* NN_HTTP_TOKEN_LEN hex digits */
    nn_studio *studio;
} nn_http_config;

/* Reads the assets and starts the server; NULL with err set. */
nn_http *nn_http_start(const nn_http_config *cfg, nn_error *err);
/* The port it listens on. */
int nn_http_port(const nn_http *h);
/* Stops the server (open connections are closed) and frees it. */
void nn_http_stop(nn_http *h);

#endif

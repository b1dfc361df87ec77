#include "nn_progress.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define SHOW_AFTER 0.5   /* seconds: quicker work never shows a bar */
#define MAX_DELAY 60.0
#define REDRAW_EVERY 0.1
#define BAR 24

/* The delay before a bar shows: SHOW_AFTER, or NURNIE_PROGRESS_DELAY seconds
 * (0 to MAX_DELAY; anything else is ignored), so that a test of the bar does
 * not depend on how fast the machine gets through its work. Set by
 * nn_progress_start, before any worker thread that updates the bar runs. */
static double show_after = SHOW_AFTER;

static double delay_from_env(void)
{
    const char *s = getenv("NURNIE_PROGRESS_DELAY");
    if (!s || !*s) return SHOW_AFTER;
    char *end;
    double d = strtod(s, &end);
    return *end == 0 && d >= 0 && d <= MAX_DELAY ? d : SHOW_AFTER;
}

double nn_progress_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* NURNIE_PROGRESS_FD as a descriptor (3 or more: never one of the standard
 * three), else 0. */
static int lines_fd_from_env(void)
{
    const char *s = getenv("NURNIE_PROGRESS_FD");
    if (!s || !*s) return 0;
    char *end;
    long fd = strtol(s, &end, 10);
    return *end == 0 && fd >= 3 && fd < 65536 ? (int)fd : 0;
}

void nn_progress_start(nn_progress *p, const char *label, int quiet)
{
    memset(p, 0, sizeof *p);
    p->label = label;
    p->lines_fd = quiet ? 0 : lines_fd_from_env();
    p->enabled = p->lines_fd || (!quiet && isatty(STDERR_FILENO));
    p->start = nn_progress_now();
    show_after = delay_from_env();
}

static void draw(nn_progress *p, double done, const char *detail, double elapsed)
{
    char bar[BAR + 1];
    int k = (int)(done * BAR + 0.5);
    memset(bar, '#', (size_t)k);
    memset(bar + k, '-', (size_t)(BAR - k));
    bar[BAR] = 0;
    char eta[32] = "";
    double left = done > 0.02 && done < 1 ? elapsed * (1 - done) / done : -1;
    if (left >= 0) snprintf(eta, sizeof eta, left < 10 ? ", about %.1f s left" : ", about %.0f s left", left);
    fprintf(stderr, "\r\033[K%s [%s] %3d%% %.1f s%s%s%s", p->label, bar, (int)(done * 100), elapsed, eta,
            detail ? "  " : "", detail ? detail : "");
    fflush(stderr);
    p->shown = 1;
}

void nn_progress_update(nn_progress *p, double done, const char *detail)
{
    if (!p->enabled) return;
    double t = nn_progress_now(), elapsed = t - p->start;
    if (p->lines_fd) {
        if (t - p->last_draw < REDRAW_EVERY) return;
        p->last_draw = t;
        char line[96];
        int n = snprintf(line, sizeof line, "%s %.3f\n", p->label, done < 0 ? 0 : done > 1 ? 1 : done);
        if (write(p->lines_fd, line, (size_t)n) < 0) p->lines_fd = 0, p->enabled = 0; /* the reader left */
        return;
    }
    if (elapsed < show_after || t - p->last_draw < REDRAW_EVERY) return;
    p->last_draw = t;
    draw(p, done < 0 ? 0 : done > 1 ? 1 : done, detail, elapsed);
}

void nn_progress_end(nn_progress *p)
{
    if (!p->shown) return;
    fputs("\r\033[K", stderr);
    fflush(stderr);
    p->shown = 0;
}

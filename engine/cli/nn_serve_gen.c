#include "nn_serve_gen.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define PROGRESS_FD 3 /* the child's descriptor for its progress lines */

static void close_fd(int *fd)
{
    if (*fd >= 0) close(*fd);
    *fd = -1;
}

/* In the child, between fork and exec: only async-signal-safe calls. */
static void exec_child(const char *const *argv, const char *dir, int err_w, int prog_w, int null_fd)
{
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL); /* the server's threads block some */
    signal(SIGPIPE, SIG_DFL);
    setpgid(0, 0); /* its own group: the kill takes every process it starts */
    if (chdir(dir) != 0) _exit(127);
    dup2(null_fd, STDIN_FILENO);
    dup2(null_fd, STDOUT_FILENO);
    dup2(err_w, STDERR_FILENO);
    if (prog_w != PROGRESS_FD) {
        dup2(prog_w, PROGRESS_FD);
        close(prog_w);
    } else fcntl(PROGRESS_FD, F_SETFD, 0);
    execv("/proc/self/exe", (char *const *)argv);
    _exit(127);
}

/* A pipe whose ends the children of other starts do not inherit. */
static int cloexec_pipe(int p[2])
{
    if (pipe(p) != 0) return -1;
    fcntl(p[0], F_SETFD, FD_CLOEXEC);
    fcntl(p[1], F_SETFD, FD_CLOEXEC);
    return 0;
}

int nn_gen_start(nn_gen *g, const char *const *argv, const char *dir, nn_error *err)
{
    int ep[2], pp[2];
    memset(g, 0, sizeof *g);
    g->err_fd = g->prog_fd = -1;
    /* set once (the server's other thread never reads the environment) */
    const char *was = getenv("NURNIE_PROGRESS_FD");
    if ((!was || strcmp(was, "3")) && setenv("NURNIE_PROGRESS_FD", "3", 1) != 0)
        return nn_error_set(err, "out of memory");
    int null_fd = open("/dev/null", O_RDWR | O_CLOEXEC);
    if (null_fd < 0) return nn_error_set(err, "/dev/null: %s", strerror(errno));
    if (cloexec_pipe(ep) != 0) {
        close(null_fd);
        return nn_error_set(err, "pipe: %s", strerror(errno));
    }
    if (cloexec_pipe(pp) != 0) {
        close(ep[0]), close(ep[1]), close(null_fd);
        return nn_error_set(err, "pipe: %s", strerror(errno));
    }
    pid_t pid = fork();
    if (pid == 0) exec_child(argv, dir, ep[1], pp[1], null_fd);
    int e = errno;
    close(ep[1]), close(pp[1]), close(null_fd);
    if (pid < 0) {
        close(ep[0]), close(pp[0]);
        return nn_error_set(err, "cannot start a run: %s", strerror(e));
    }
    setpgid(pid, pid); /* as the child does, so that a kill right now finds the group */
    g->pid = pid;
    g->err_fd = ep[0];
    g->prog_fd = pp[0];
    fcntl(g->err_fd, F_SETFL, O_NONBLOCK);
    fcntl(g->prog_fd, F_SETFL, O_NONBLOCK);
    return 0;
}

static void read_err(nn_gen *g)
{
    char buf[4096];
    ssize_t n;
    while ((n = read(g->err_fd, buf, sizeof buf)) > 0) {
        size_t room = NN_GEN_ERR_MAX - g->nerr, k = (size_t)n < room ? (size_t)n : room;
        memcpy(g->err + g->nerr, buf, k);
        g->nerr += k;
        g->err[g->nerr] = 0;
    }
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) close_fd(&g->err_fd);
}

/* "LABEL FRACTION" lines: the run's ("nurnie") bar is the one that counts. */
static void take_line(nn_gen *g)
{
    g->line[g->nline] = 0;
    const char *sp = strchr(g->line, ' ');
    if (sp && !strncmp(g->line, "nurnie ", 7)) {
        double x = strtod(sp + 1, NULL);
        if (x >= 0 && x <= 1) g->progress = x;
    }
    g->nline = 0;
}

static void read_progress(nn_gen *g)
{
    char buf[1024];
    ssize_t n;
    while ((n = read(g->prog_fd, buf, sizeof buf)) > 0)
        for (ssize_t i = 0; i < n; i++) {
            if (buf[i] == '\n') take_line(g);
            else if (g->nline < sizeof g->line - 1) g->line[g->nline++] = buf[i];
        }
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) close_fd(&g->prog_fd);
}

int nn_gen_poll(nn_gen *g, int timeout_ms, int *status)
{
    if (!g->pid) {
        if (timeout_ms > 0) poll(NULL, 0, timeout_ms);
        return 0;
    }
    struct pollfd fds[2];
    int n = 0;
    if (g->err_fd >= 0) fds[n++] = (struct pollfd){.fd = g->err_fd, .events = POLLIN};
    if (g->prog_fd >= 0) fds[n++] = (struct pollfd){.fd = g->prog_fd, .events = POLLIN};
    poll(fds, (nfds_t)n, timeout_ms);
    if (g->err_fd >= 0) read_err(g);
    if (g->prog_fd >= 0) read_progress(g);
    int ws;
    pid_t r = waitpid(g->pid, &ws, WNOHANG);
    if (r != g->pid) return 0;
    if (g->err_fd >= 0) read_err(g); /* what it wrote last */
    close_fd(&g->err_fd);
    close_fd(&g->prog_fd);
    g->pid = 0;
    *status = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + (WIFSIGNALED(ws) ? WTERMSIG(ws) : 0);
    return 1;
}

void nn_gen_kill(nn_gen *g)
{
    if (g->pid) {
        kill(-g->pid, SIGKILL);
        kill(g->pid, SIGKILL);
        while (waitpid(g->pid, NULL, 0) < 0 && errno == EINTR) {
        }
        g->pid = 0;
    }
    close_fd(&g->err_fd);
    close_fd(&g->prog_fd);
}

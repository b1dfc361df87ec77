/* nn_signal: a signal removes the tracked temporaries and exits with 128 +
 * the signal; a held stretch is never cut; and a thread that asks for a hold
 * once a handler has begun never gets it (it would create or rename files the
 * handler no longer looks at). Each case runs in a child of its own, since
 * the handler ends the process. */
#include <check.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "nn_signal.h"
#include "scratch.h"

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void touch(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) close(fd);
}

static void sleep_ms(long ms)
{
    struct timespec t = {ms / 1000, (ms % 1000) * 1000000};
    nanosleep(&t, NULL);
}

/* Runs `child` in a fork and returns its exit code (-1 unless it exited). */
static int run_child(void (*child)(void))
{
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        alarm(20); /* a child that hangs fails the case rather than the run */
        child();
        _exit(0);
    }
    int status;
    ck_assert_int_eq(waitpid(pid, &status, 0), pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static char tracked[512], untracked[512], late[512];

static void paths(void)
{
    snprintf(tracked, sizeof tracked, "%s/.ship.obj.tracked", tmpdir);
    snprintf(untracked, sizeof untracked, "%s/ship.obj", tmpdir);
    snprintf(late, sizeof late, "%s/.ship.obj.late", tmpdir);
}

static void term_with_a_tracked_file(void)
{
    nn_signal_install();
    touch(tracked);
    touch(untracked);
    nn_signal_track(tracked);
    raise(SIGTERM);
    _exit(3); /* not reached */
}

START_TEST(a_signal_removes_the_tracked_and_exits)
{
    paths();
    ck_assert_int_eq(run_child(term_with_a_tracked_file), 143);
    ck_assert(!exists(tracked));
    ck_assert(exists(untracked));
}
END_TEST

static void *sleeper(void *arg)
{
    (void)arg;
    for (;;) sleep_ms(1000);
    return NULL;
}

/* Holds, has a signal taken on another thread, and only then creates and
 * tracks the temporary: the handler waited, so it removes it. */
static void signal_during_a_hold(void)
{
    nn_signal_install();
    pthread_t w;
    pthread_create(&w, NULL, sleeper, NULL);
    nn_signal_hold();
    pthread_kill(w, SIGTERM);
    sleep_ms(200);
    touch(tracked);
    nn_signal_track(tracked);
    nn_signal_release();
    for (;;) sleep_ms(1000);
}

START_TEST(the_handler_waits_for_a_hold)
{
    paths();
    ck_assert_int_eq(run_child(signal_during_a_hold), 143);
    ck_assert(!exists(tracked));
}
END_TEST

static void *hold_for_a_while(void *arg)
{
    (void)arg;
    nn_signal_hold();
    sleep_ms(600);
    nn_signal_release();
    for (;;) sleep_ms(1000);
    return NULL;
}

/* One thread holds; the handler begins on a second and waits for it; the
 * main thread then asks for a hold. Granting it would let the main thread
 * create a temporary the handler's list never sees. */
static void hold_after_the_handler_began(void)
{
    nn_signal_install();
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, NULL); /* the signal goes to w */
    pthread_t h, w;
    pthread_create(&h, NULL, hold_for_a_while, NULL);
    sigset_t none;
    sigemptyset(&none);
    pthread_sigmask(SIG_SETMASK, &none, NULL);
    pthread_create(&w, NULL, sleeper, NULL);
    sleep_ms(100); /* h holds */
    pthread_kill(w, SIGTERM);
    sleep_ms(200); /* the handler waits for h */
    nn_signal_hold();
    touch(late);
    nn_signal_release();
    _exit(4);
}

START_TEST(no_hold_once_the_handler_began)
{
    paths();
    ck_assert_int_eq(run_child(hold_after_the_handler_began), 143);
    ck_assert(!exists(late));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("signal");
    TCase *tc = tcase_create("handler");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, a_signal_removes_the_tracked_and_exits);
    tcase_add_test(tc, the_handler_waits_for_a_hold);
    tcase_add_test(tc, no_hold_once_the_handler_began);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

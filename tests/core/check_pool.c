/* nn_pool: every job runs once and is delivered in order, whatever the thread
 * count and window; no more results wait than the window allows; the first
 * failure in job order is the one reported, and nothing after it delivered. */
#include <check.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "nn_pool.h"

enum { JOBS = 500 };

typedef struct trial {
    int fail_at;            /* work fails on this job (-1: never) */
    int deliver_fail_at;    /* deliver fails on this job (-1: never) */
    int runs[JOBS];         /* times each job's work ran */
    int order[JOBS];        /* jobs in delivery order */
    int ndelivered, ndiscarded;
    int in_flight, max_in_flight;
    pthread_mutex_t mu;
} trial;

typedef struct result {
    int job;
    long value;
    int *owned;             /* must be freed by deliver or discard */
} result;

static int work(void *ctx, int job, void *out)
{
    trial *t = ctx;
    result *r = out;
    pthread_mutex_lock(&t->mu);
    t->runs[job]++;
    if (++t->in_flight > t->max_in_flight) t->max_in_flight = t->in_flight;
    pthread_mutex_unlock(&t->mu);
    long v = job;
    for (int i = 0; i < (job * 7919) % 20000; i++) v = (v * 31 + i) % 1000003; /* uneven job lengths */
    r->job = job;
    r->value = v;
    r->owned = malloc(sizeof *r->owned);
    return job == t->fail_at ? 3 : 0;
}

static void release(trial *t, result *r)
{
    free(r->owned);
    pthread_mutex_lock(&t->mu);
    t->in_flight--;
    pthread_mutex_unlock(&t->mu);
}

static int deliver(void *ctx, int job, void *out)
{
    trial *t = ctx;
    result *r = out;
    ck_assert_int_eq(r->job, job);
    t->order[t->ndelivered++] = job;
    release(t, r);
    return job == t->deliver_fail_at ? 5 : 0;
}

static void discard(void *ctx, int job, void *out)
{
    trial *t = ctx;
    (void)job;
    t->ndiscarded++;
    release(t, out);
}

static int run(trial *t, int threads, int window, int fail_at, int deliver_fail_at)
{
    memset(t, 0, sizeof *t);
    pthread_mutex_init(&t->mu, NULL);
    t->fail_at = fail_at;
    t->deliver_fail_at = deliver_fail_at;
    nn_pool_spec s = {.njobs = JOBS,
                      .threads = threads,
                      .window = window,
                      .result_size = sizeof(result),
                      .work = work,
                      .deliver = deliver,
                      .discard = discard,
                      .ctx = t};
    int st = nn_pool_run(&s);
    pthread_mutex_destroy(&t->mu);
    return st;
}

START_TEST(every_job_once_in_order)
{
    static const int threads[] = {1, 2, 3, 7, 16};
    static const int windows[] = {0, 1, 2, 5, 64};
    trial t;
    for (size_t a = 0; a < sizeof threads / sizeof *threads; a++)
        for (size_t b = 0; b < sizeof windows / sizeof *windows; b++) {
            ck_assert_int_eq(run(&t, threads[a], windows[b], -1, -1), 0);
            ck_assert_int_eq(t.ndelivered, JOBS);
            ck_assert_int_eq(t.ndiscarded, 0);
            ck_assert_int_eq(t.in_flight, 0);
            for (int i = 0; i < JOBS; i++) {
                ck_assert_int_eq(t.runs[i], 1);
                ck_assert_int_eq(t.order[i], i);
            }
            int bound = threads[a] <= 1 ? 1 : windows[b] ? windows[b] : 2 * threads[a];
            ck_assert_int_le(t.max_in_flight, bound);
        }
}
END_TEST

START_TEST(first_failure_in_job_order_wins)
{
    static const int threads[] = {1, 2, 4, 7};
    static const int fails[] = {0, 1, 137, JOBS - 1};
    trial t;
    for (size_t a = 0; a < sizeof threads / sizeof *threads; a++)
        for (size_t b = 0; b < sizeof fails / sizeof *fails; b++) {
            ck_assert_int_eq(run(&t, threads[a], 0, fails[b], -1), 3);
            ck_assert_int_eq(t.ndelivered, fails[b]);
            for (int i = 0; i < t.ndelivered; i++) ck_assert_int_eq(t.order[i], i);
            ck_assert_int_eq(t.in_flight, 0); /* every computed result was freed */
            ck_assert_int_ge(t.ndiscarded, 1);
        }
}
END_TEST

START_TEST(a_failing_delivery_stops_the_run)
{
    trial t;
    for (int threads = 1; threads <= 5; threads += 2) {
        ck_assert_int_eq(run(&t, threads, 0, -1, 42), 5);
        ck_assert_int_eq(t.ndelivered, 43);
        ck_assert_int_eq(t.in_flight, 0);
    }
}
END_TEST

START_TEST(no_jobs_and_cores)
{
    trial t;
    memset(&t, 0, sizeof t);
    nn_pool_spec s = {.threads = 4, .result_size = sizeof(result), .work = work, .deliver = deliver, .discard = discard, .ctx = &t};
    ck_assert_int_eq(nn_pool_run(&s), 0);
    ck_assert_int_eq(t.ndelivered, 0);
    ck_assert_int_ge(nn_pool_cores(), 1);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("pool");
    TCase *tc = tcase_create("ordered map");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, every_job_once_in_order);
    tcase_add_test(tc, first_failure_in_job_order_wins);
    tcase_add_test(tc, a_failing_delivery_stops_the_run);
    tcase_add_test(tc, no_jobs_and_cores);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

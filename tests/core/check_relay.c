/* nn_relay: jobs' bytes reach the file in job order, each job's counts see the
 * sum of every earlier job's, whatever the threads, the budget and the jobs'
 * sizes — including jobs far bigger than the budget, empty jobs, and jobs that
 * end without counting (failed ones). */
#include <check.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_pool.h"
#include "nn_relay.h"
#include "scratch.h"

enum { JOBS = 90, MIB = 1 << 20 };

typedef struct trial {
    nn_relay *relay;
    int skip_count_every;    /* these jobs end without counting (0: none) */
    uint64_t before[JOBS][NN_RELAY_COUNTS];
} trial;

static uint64_t next(uint64_t *s)
{
    *s = *s * 6364136223846793005u + 1442695040888963407u;
    return *s >> 33;
}

/* How many bytes job j makes: mostly small, some empty, every 9th several
 * times the smallest budget. */
static size_t job_bytes(int j)
{
    uint64_t s = (uint64_t)j * 7919u + 1;
    if (j % 9 == 4) return 5 * MIB + next(&s) % (4 * MIB);
    if (j % 7 == 3) return 0;
    return next(&s) % (300 * 1024);
}

static int counts_of(const trial *t, int j)
{
    return !(t->skip_count_every && j % t->skip_count_every == 0);
}

/* Job j's text: lines naming the job and what came before it, of uneven
 * lengths (up to the 1 MiB a room may be), exactly job_bytes(j) long. */
static size_t make_line(char *buf, int j, uint64_t before, uint64_t *s, size_t left)
{
    size_t n = (size_t)snprintf(buf, 64, "job %d after %llu:", j, (unsigned long long)before);
    size_t pad = next(s) % 8 == 0 ? next(s) % (MIB - 64) : next(s) % 200;
    size_t len = n + pad + 1;
    if (len > left) len = left;
    if (len < n + 1) { /* the job's last few bytes */
        memset(buf, 'z', len);
        return len;
    }
    memset(buf + n, 'a' + (char)(j % 26), len - n - 1);
    buf[len - 1] = '\n';
    return len;
}

static void write_job(nn_relay_pen *pen, int j, uint64_t before)
{
    uint64_t s = (uint64_t)j + 99;
    for (size_t left = job_bytes(j); left;) {
        char *at = nn_relay_room(pen, MIB);
        ck_assert_ptr_nonnull(at);
        size_t n = make_line(at, j, before, &s, left);
        nn_relay_wrote(pen, n);
        left -= n;
    }
}

static int work(void *ctx, int job, void *out)
{
    trial *t = ctx;
    (void)out;
    nn_relay_pen pen;
    nn_relay_begin(t->relay, job, &pen);
    if (counts_of(t, job)) {
        uint64_t add[NN_RELAY_COUNTS] = {job_bytes(job), 1};
        nn_relay_count(&pen, add, t->before[job]);
        write_job(&pen, job, t->before[job][0]);
    }
    nn_relay_end(&pen);
    return 0;
}

static int deliver(void *ctx, int job, void *out)
{
    (void)ctx, (void)job, (void)out;
    return 0;
}

/* What a single thread writing the jobs one after the other makes. */
static char *expected(const trial *t, size_t *len)
{
    size_t total = 0;
    for (int j = 0; j < JOBS; j++) total += counts_of(t, j) ? job_bytes(j) : 0;
    char *buf = malloc(total + MIB), *at = buf;
    ck_assert_ptr_nonnull(buf);
    uint64_t before = 0;
    for (int j = 0; j < JOBS; j++) {
        if (!counts_of(t, j)) continue;
        uint64_t s = (uint64_t)j + 99;
        for (size_t left = job_bytes(j); left;) {
            size_t n = make_line(at, j, before, &s, left);
            at += n, left -= n;
        }
        before += job_bytes(j);
    }
    *len = total;
    return buf;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    ck_assert_ptr_nonnull(buf);
    ck_assert_uint_eq(fread(buf, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    *len = (size_t)n;
    return buf;
}

static void check_counts(const trial *t)
{
    uint64_t sum[NN_RELAY_COUNTS] = {0};
    for (int j = 0; j < JOBS; j++) {
        if (!counts_of(t, j)) continue;
        ck_assert_uint_eq(t->before[j][0], sum[0]);
        ck_assert_uint_eq(t->before[j][1], sum[1]);
        sum[0] += job_bytes(j), sum[1]++;
    }
}

static void run(int threads, size_t budget, int skip_every)
{
    static trial t;
    memset(&t, 0, sizeof t);
    t.skip_count_every = skip_every;
    nn_error err;
    nn_file *f = nn_file_open(in_tmp("out.txt"), &err);
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(t.relay = nn_relay_new(f, JOBS, budget));
    nn_pool_spec s = {.njobs = JOBS, .threads = threads, .result_size = 1, .work = work, .deliver = deliver, .ctx = &t};
    ck_assert_int_eq(nn_pool_run(&s), 0);
    ck_assert_int_eq(nn_relay_out_of_memory(t.relay), 0);
    nn_relay_free(t.relay);
    ck_assert_int_eq(nn_file_commit(f, &err), 0);
    check_counts(&t);
    size_t got_len, want_len;
    char *got = read_all(in_tmp("out.txt"), &got_len), *want = expected(&t, &want_len);
    ck_assert_uint_eq(got_len, want_len);
    ck_assert(memcmp(got, want, want_len) == 0);
    free(got);
    free(want);
}

START_TEST(bytes_in_job_order_whatever_the_threads)
{
    static const int threads[] = {1, 2, 3, 7};
    for (size_t i = 0; i < sizeof threads / sizeof *threads; i++) run(threads[i], 0, 0);
}
END_TEST

START_TEST(within_a_large_budget_too)
{
    run(2, 64 * (size_t)MIB, 0);
    run(5, 12 * (size_t)MIB, 0);
}
END_TEST

START_TEST(jobs_that_never_count_release_the_rest)
{
    run(3, 0, 5);
    run(2, 0, 1); /* nobody counts: an empty file */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("relay");
    TCase *tc = tcase_create("ordered text");
    tcase_set_timeout(tc, 120);
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, bytes_in_job_order_whatever_the_threads);
    tcase_add_test(tc, within_a_large_budget_too);
    tcase_add_test(tc, jobs_that_never_count_release_the_rest);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

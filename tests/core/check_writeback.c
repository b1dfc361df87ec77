/* nn_writeback: windows go to the disk as they fill, what lies more than the
 * kept span behind the end leaves the cache, and none of it touches the bytes. */
#include <check.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_writeback.h"
#include "scratch.h"

enum { KIB = 1024 };

START_TEST(windows_and_the_kept_span)
{
    int fd = open(in_tmp("out.bin"), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ck_assert_int_ge(fd, 0);
    nn_writeback wb = {.window = 64 * KIB, .keep_cached = 256 * KIB};
    char block[10 * KIB];
    size_t total = 0;
    for (int i = 0; i < 100; i++) {
        memset(block, 'a' + i % 26, sizeof block);
        ck_assert_int_eq(write(fd, block, sizeof block), (ssize_t)sizeof block);
        nn_writeback_wrote(&wb, fd, sizeof block);
        total += sizeof block;
        ck_assert_uint_eq(wb.written, total);
        ck_assert_uint_lt(wb.written - wb.sent, 64 * KIB); /* never a whole window unsent */
        ck_assert_uint_le(wb.dropped, wb.sent);
        if (wb.dropped) ck_assert_uint_eq(wb.sent - wb.dropped, 256 * KIB);
        else ck_assert_uint_le(wb.sent, 256 * KIB);
    }
    ck_assert_uint_gt(wb.dropped, 0);
    ck_assert_int_eq(close(fd), 0);
    FILE *f = fopen(in_tmp("out.bin"), "rb");
    ck_assert_ptr_nonnull(f);
    char want[sizeof block];
    for (int i = 0; i < 100; i++) {
        ck_assert_uint_eq(fread(block, 1, sizeof block, f), sizeof block);
        memset(want, 'a' + i % 26, sizeof want);
        ck_assert(memcmp(block, want, sizeof block) == 0);
    }
    fclose(f);
}
END_TEST

START_TEST(defaults_leave_a_small_file_alone)
{
    int fd = open(in_tmp("small.bin"), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ck_assert_int_ge(fd, 0);
    nn_writeback wb;
    memset(&wb, 0, sizeof wb);
    char block[4 * KIB] = {0};
    for (int i = 0; i < 64; i++) {
        ck_assert_int_eq(write(fd, block, sizeof block), (ssize_t)sizeof block);
        nn_writeback_wrote(&wb, fd, sizeof block);
    }
    ck_assert_uint_eq(wb.sent, 0); /* 256 KiB: less than a default window */
    ck_assert_uint_eq(wb.dropped, 0);
    close(fd);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("writeback");
    TCase *tc = tcase_create("hints");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, windows_and_the_kept_span);
    tcase_add_test(tc, defaults_leave_a_small_file_alone);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

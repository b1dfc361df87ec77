/* nn_text: UTF-8 well-formedness as the standard has it (no overlong forms,
 * no surrogates, nothing above U+10FFFF), and text cleaned for a terminal:
 * whatever the bytes, one readable line with whole characters only. Also the
 * grid's cell count, which the cell limit reads before a grid is made. */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "nn_text.h"

static size_t len_of(const char *s) { return nn_utf8_len((const unsigned char *)s, strlen(s)); }

START_TEST(utf8_sequences)
{
    ck_assert_uint_eq(len_of("\xc3\xa9"), 2);         /* é */
    ck_assert_uint_eq(len_of("\xe2\x82\xac"), 3);     /* € */
    ck_assert_uint_eq(len_of("\xf0\x9f\x9a\x80"), 4); /* a rocket */
    ck_assert_uint_eq(len_of("\xf4\x8f\xbf\xbf"), 4); /* U+10FFFF, the last */
    ck_assert_uint_eq(len_of("a"), 0);                /* ASCII is not a multi-byte sequence */
    ck_assert_uint_eq(len_of("\xc0\xaf"), 0);         /* overlong '/' */
    ck_assert_uint_eq(len_of("\xc1\xbf"), 0);
    ck_assert_uint_eq(len_of("\xe0\x80\xaf"), 0);     /* overlong, three bytes */
    ck_assert_uint_eq(len_of("\xf0\x80\x80\xaf"), 0); /* overlong, four bytes */
    ck_assert_uint_eq(len_of("\xed\xa0\x80"), 0);     /* U+D800, a surrogate */
    ck_assert_uint_eq(len_of("\xf4\x90\x80\x80"), 0); /* above U+10FFFF */
    ck_assert_uint_eq(len_of("\xf5\x80\x80\x80"), 0);
    ck_assert_uint_eq(len_of("\x80"), 0);             /* a lone continuation byte */
    ck_assert_uint_eq(len_of("\xc3"), 0);             /* cut short */
    ck_assert_uint_eq(len_of("\xe2\x82"), 0);
    ck_assert_uint_eq(len_of("\xc3("), 0);            /* a bad continuation */
    ck_assert_uint_eq(nn_utf8_len((const unsigned char *)"\xe2\x82\xac", 2), 0); /* n bounds the read */
}
END_TEST

START_TEST(bad_bytes)
{
    ck_assert_int_eq(nn_text_bad_byte("engine", 6), -1);
    ck_assert_int_eq(nn_text_bad_byte("", 0), -1);
    ck_assert_int_eq(nn_text_bad_byte("r\xc3\xa9servoir", 10), -1);
    ck_assert_int_eq(nn_text_bad_byte("en\xe9gine", 7), 2);
    ck_assert_int_eq(nn_text_bad_byte("ab\ncd", 5), 2); /* a name stays on its line */
    ck_assert_int_eq(nn_text_bad_byte("tab\there", 8), 3);
    ck_assert_int_eq(nn_text_bad_byte("x\x7f", 2), 1);
    ck_assert_int_eq(nn_text_bad_byte("ok\0no", 5), 2); /* an embedded NUL */
}
END_TEST

START_TEST(clean_escapes)
{
    char out[128];
    const char in[] = "bad \xff\xfe and \x1b[2J \xc3\xa9\nnext";
    size_t n = nn_text_clean(out, sizeof out, in, sizeof in - 1, 0);
    ck_assert_str_eq(out, "bad \\xff\\xfe and \\x1b[2J \xc3\xa9\\x0anext");
    ck_assert_uint_eq(n, strlen(out));
    nn_text_clean(out, sizeof out, in, sizeof in - 1, 1);
    ck_assert_str_eq(out, "bad \\xff\\xfe and \\x1b[2J \xc3\xa9\nnext");
    ck_assert_int_eq(nn_text_bad_byte(out, strlen(out) - 5), -1); /* the first line is clean text */
}
END_TEST

/* A short buffer cuts before a character or an escape, never inside one. */
START_TEST(clean_cuts_whole_characters)
{
    char out[6];
    nn_text_clean(out, sizeof out, "ab\xe2\x82\xac", 5, 0);
    ck_assert_str_eq(out, "ab\xe2\x82\xac");
    nn_text_clean(out, sizeof out, "abc\xe2\x82\xac", 6, 0);
    ck_assert_str_eq(out, "abc");
    nn_text_clean(out, sizeof out, "ab\xff", 3, 0);
    ck_assert_str_eq(out, "ab");
    nn_text_clean(out, sizeof out, "a\xff", 2, 0);
    ck_assert_str_eq(out, "a\\xff");
    ck_assert_uint_eq(nn_text_clean(out, 1, "abc", 3, 0), 0);
    ck_assert_str_eq(out, "");
}
END_TEST

/* Every byte string cleans to text nn_text_bad_byte accepts, within the buffer. */
START_TEST(clean_any_bytes)
{
    unsigned long long x = 0x243f6a8885a308d3ULL;
    for (int iter = 0; iter < 5000; iter++) {
        char in[64], out[96];
        size_t n = (size_t)(iter % 64);
        for (size_t i = 0; i < n; i++) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            in[i] = (char)(x >> 24);
        }
        size_t m = nn_text_clean(out, sizeof out, in, n, 0);
        if (m >= sizeof out || out[m] != '\0' || nn_text_bad_byte(out, m) != -1)
            ck_abort_msg("iteration %d: not clean", iter);
    }
}
END_TEST

/* "did you mean": a swap of neighbours is one edit, like a substitution. */
START_TEST(distance_between_words)
{
    ck_assert_int_eq(nn_text_distance("", ""), 0);
    ck_assert_int_eq(nn_text_distance("cell", "cell"), 0);
    ck_assert_int_eq(nn_text_distance("cel", "cell"), 1);
    ck_assert_int_eq(nn_text_distance("cell", "cel"), 1);
    ck_assert_int_eq(nn_text_distance("clel", "cell"), 1); /* a swap */
    ck_assert_int_eq(nn_text_distance("kitten", "sitting"), 3);
    ck_assert_int_eq(nn_text_distance("", "abc"), 3);
    ck_assert_int_eq(nn_text_distance("ca", "abc"), 3); /* OSA, not Damerau: no edit inside a swap */
    char a[300], b[300];
    memset(a, 'x', sizeof a - 1), a[sizeof a - 1] = 0;
    memset(b, 'x', sizeof b - 1), b[sizeof b - 1] = 0;
    b[200] = 'y'; /* past the bytes compared */
    ck_assert_int_eq(nn_text_distance(a, b), 0);
    ck_assert_int_eq(nn_text_distance(a, "x"), NN_TEXT_DISTANCE_MAX - 1);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("text");
    TCase *t = tcase_create("text");
    tcase_add_test(t, utf8_sequences);
    tcase_add_test(t, bad_bytes);
    tcase_add_test(t, clean_escapes);
    tcase_add_test(t, clean_cuts_whole_characters);
    tcase_add_test(t, distance_between_words);
    tcase_add_test(t, clean_any_bytes);
    suite_add_tcase(s, t);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}

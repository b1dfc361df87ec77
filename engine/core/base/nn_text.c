#include "nn_text.h"

#include <stdio.h>
#include <string.h>

size_t nn_utf8_len(const unsigned char *s, size_t n)
{
    unsigned c = n ? s[0] : 0;
    size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    if (c < 0xC2 || c > 0xF4 || n < len) return 0;
    for (size_t i = 1; i < len; i++)
        if ((s[i] & 0xC0) != 0x80) return 0;
    /* the second byte's range that excludes overlong forms, surrogates and > U+10FFFF */
    if (c == 0xE0 && s[1] < 0xA0) return 0;
    if (c == 0xED && s[1] > 0x9F) return 0;
    if (c == 0xF0 && s[1] < 0x90) return 0;
    if (c == 0xF4 && s[1] > 0x8F) return 0;
    return len;
}

/* Bytes of the character at s that may be shown as they are; 0 for one that
 * must be escaped. */
static size_t plain_len(const unsigned char *s, size_t n, int lines)
{
    if (s[0] >= 0x80) return nn_utf8_len(s, n);
    if (s[0] >= 0x20) return s[0] != 0x7F;
    return lines && (s[0] == '\n' || s[0] == '\t');
}

long nn_text_bad_byte(const char *s, size_t n)
{
    const unsigned char *u = (const unsigned char *)s;
    for (size_t i = 0; i < n;) {
        size_t len = plain_len(u + i, n - i, 0);
        if (!len) return (long)i;
        i += len;
    }
    return -1;
}

size_t nn_text_clean(char *out, size_t cap, const char *s, size_t n, int lines)
{
    const unsigned char *u = (const unsigned char *)s;
    size_t o = 0;
    if (cap == 0) return 0;
    for (size_t i = 0; i < n;) {
        size_t len = plain_len(u + i, n - i, lines), need = len ? len : 4;
        if (o + need >= cap) break;
        if (len) memcpy(out + o, u + i, len);
        else snprintf(out + o, 5, "\\x%02x", u[i]);
        o += need;
        i += len ? len : 1;
    }
    out[o] = '\0';
    return o;
}

int nn_text_distance(const char *a, const char *b)
{
    enum { M = NN_TEXT_DISTANCE_MAX };
    size_t n = strnlen(a, M), m = strnlen(b, M);
    int rows[3][M + 1]; /* rows i-2, i-1 and i of the table, in turn */
    for (size_t j = 0; j <= m; j++) rows[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++) {
        int *two = rows[(i + 1) % 3], *up = rows[(i + 2) % 3], *cur = rows[i % 3];
        cur[0] = (int)i;
        for (size_t j = 1; j <= m; j++) {
            int best = up[j - 1] + (a[i - 1] != b[j - 1]);
            if (up[j] + 1 < best) best = up[j] + 1;
            if (cur[j - 1] + 1 < best) best = cur[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && two[j - 2] + 1 < best)
                best = two[j - 2] + 1;
            cur[j] = best;
        }
    }
    return rows[n % 3][m];
}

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

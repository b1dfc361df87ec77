/* What every harness asserts about a failure: the message is one line of
 * printable ASCII (nothing a terminal would garble), not empty, and starts
 * with the name the input was given. A broken rule aborts, which libFuzzer
 * reports as a crash with the input that caused it. */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_REQUIRE(cond, ...)                                                                  \
    do {                                                                                         \
        if (!(cond)) {                                                                           \
            fprintf(stderr, "fuzz: %s:%d: %s: ", __FILE__, __LINE__, #cond);                     \
            fprintf(stderr, __VA_ARGS__);                                                        \
            fputc('\n', stderr);                                                                 \
            abort();                                                                             \
        }                                                                                        \
    } while (0)

/* `utf8`: bytes >= 0x80 are allowed (a Lua message may quote UTF-8 text). */
static inline void fuzz_check_message(const char *msg, const char *prefix, int utf8)
{
    size_t n = strlen(msg);
    FUZZ_REQUIRE(n > 0, "an empty message");
    FUZZ_REQUIRE(!prefix || strncmp(msg, prefix, strlen(prefix)) == 0, "'%s' does not start with '%s'", msg, prefix);
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)msg[i];
        FUZZ_REQUIRE(c >= 32 && c != 127 && (utf8 || c < 127), "byte %zu of '%s' is 0x%02x", i, msg, c);
    }
}

#endif

/* nn_text: bytes from files and scripts made safe to check and to show.
 *
 * Owns: UTF-8 well-formedness (no overlong forms, no surrogates, nothing above
 * U+10FFFF), the cleaning of text for a terminal, so that whatever bytes a
 * frame or a script holds, a message stays readable and on its line, and the
 * distance between two words by which a message suggests what was meant. */
#ifndef NN_TEXT_H
#define NN_TEXT_H

#include <stddef.h>

/* The length (2 to 4) of the well-formed multi-byte UTF-8 sequence at s, of at
 * most n bytes; 0 when there is none (an ASCII byte included). */
size_t nn_utf8_len(const unsigned char *s, size_t n);

/* The offset of the first byte of s[0..n) that is not part of well-formed
 * UTF-8 or is a control character (tabs and newlines included: a name or a
 * tag stays on its line), or -1 when the text is clean. */
long nn_text_bad_byte(const char *s, size_t n);

/* s[0..n) into out (cap bytes, NUL-terminated, whole characters only): valid
 * UTF-8 is kept, control characters and stray bytes become \xNN; newlines and
 * tabs are kept only when `lines`. Returns the length written. */
size_t nn_text_clean(char *out, size_t cap, const char *s, size_t n, int lines);

/* The optimal string alignment distance between a and b (insertions,
 * deletions, substitutions, and a swap of neighbours as one edit), over their
 * first NN_TEXT_DISTANCE_MAX bytes: what "did you mean" judges typos by. */
#define NN_TEXT_DISTANCE_MAX 128
int nn_text_distance(const char *a, const char *b);

#endif

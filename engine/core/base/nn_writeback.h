/* nn_writeback: how a big output leaves the page cache while it is written.
 *
 * Owns: sending each window of a file to the disk as soon as it is written,
 * rather than leaving it dirty in the page cache until the kernel's limits
 * are reached — there the writer stalls while gigabytes go out, instead of
 * computing while the disk works; and dropping from the cache what lies more
 * than a gigabyte behind the end once it is on disk, since an output larger
 * than memory would otherwise make every page it writes evict another. An
 * output of up to a gigabyte stays cached whole, for a preview that reads it
 * back. Hints only: a file system without them gets the same bytes.
 *
 * Measured on a 35 GB OBJ (10^6 sub-panels, one thread): 142 s without, 106 s
 * with the windows, 83 s with the drop as well. */
#ifndef NN_WRITEBACK_H
#define NN_WRITEBACK_H

#include <stddef.h>
#include <stdint.h>

typedef struct nn_writeback {
    uint64_t window;      /* bytes sent at a time; 0 for the default, 64 MiB */
    uint64_t keep_cached; /* bytes behind the end kept in the cache; 0: 1 GiB */
    uint64_t written;     /* bytes written to the file */
    uint64_t sent;        /* ... of which sent to the disk */
    uint64_t dropped;     /* ... of which dropped from the cache */
} nn_writeback;

/* After n more bytes were written to the regular file fd (at its end). A
 * zeroed nn_writeback starts with the defaults. */
void nn_writeback_wrote(nn_writeback *wb, int fd, size_t n);

#endif

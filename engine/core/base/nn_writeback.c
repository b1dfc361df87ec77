#define _GNU_SOURCE /* sync_file_range */
#include "nn_writeback.h"

#include <fcntl.h>

#define WINDOW ((uint64_t)64 << 20)
#define KEEP_CACHED ((uint64_t)1 << 30)

static void drop_behind(nn_writeback *wb, int fd)
{
    uint64_t keep = wb->keep_cached ? wb->keep_cached : KEEP_CACHED;
    if (wb->sent - wb->dropped <= keep) return;
    off_t from = (off_t)wb->dropped, len = (off_t)(wb->sent - keep - wb->dropped);
    /* Sent a gigabyte ago, so the wait is short; only clean pages can drop. */
    (void)sync_file_range(fd, from, len,
                          SYNC_FILE_RANGE_WAIT_BEFORE | SYNC_FILE_RANGE_WRITE | SYNC_FILE_RANGE_WAIT_AFTER);
    (void)posix_fadvise(fd, from, len, POSIX_FADV_DONTNEED);
    wb->dropped = wb->sent - keep;
}

void nn_writeback_wrote(nn_writeback *wb, int fd, size_t n)
{
    wb->written += n;
    if (wb->written - wb->sent < (wb->window ? wb->window : WINDOW)) return;
    (void)sync_file_range(fd, (off_t)wb->sent, (off_t)(wb->written - wb->sent), SYNC_FILE_RANGE_WRITE);
    wb->sent = wb->written;
    drop_behind(wb, fd);
}

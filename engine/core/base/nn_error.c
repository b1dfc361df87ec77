#include "nn_error.h"

#include <stdarg.h>
#include <stdio.h>

int nn_error_set(nn_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return -1;
}

int nn_error_at(nn_error *err, const char *path, const char *where, const char *fmt, ...)
{
    if (err) {
        int k = snprintf(err->msg, sizeof err->msg, "%s: %s", path, where);
        if (k >= 0 && (size_t)k < sizeof err->msg) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(err->msg + k, sizeof err->msg - (size_t)k, fmt, ap);
            va_end(ap);
        }
    }
    return -1;
}

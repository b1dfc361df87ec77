/* require.h: assertions for the Check suites' hot loops. Check's ck_assert
 * reports every passing assertion to the parent process through a pipe; in
 * loops of thousands or millions that is most of the run time, so these
 * report failures only. Header only: macros. */
#ifndef NN_TEST_REQUIRE_H
#define NN_TEST_REQUIRE_H

#include <check.h>

#define REQUIRE(expr)                                                                                                 \
    do {                                                                                                              \
        if (!(expr)) ck_abort_msg("Assertion '%s' failed", #expr);                                                    \
    } while (0)
#define REQUIRE_MSG(expr, ...)                                                                                        \
    do {                                                                                                              \
        if (!(expr)) ck_abort_msg(__VA_ARGS__);                                                                       \
    } while (0)
/* Compared as long long, both printed on failure. */
#define REQUIRE_CMP(a, op, b)                                                                                         \
    do {                                                                                                              \
        long long a_ = (long long)(a), b_ = (long long)(b);                                                           \
        if (!(a_ op b_)) ck_abort_msg("Assertion '%s %s %s' failed: %lld vs %lld", #a, #op, #b, a_, b_);              \
    } while (0)
#define REQUIRE_EQ(a, b) REQUIRE_CMP(a, ==, b)
#define REQUIRE_LE(a, b) REQUIRE_CMP(a, <=, b)
#define REQUIRE_GE(a, b) REQUIRE_CMP(a, >=, b)
#define REQUIRE_GT(a, b) REQUIRE_CMP(a, >, b)
#define REQUIRE_LT(a, b) REQUIRE_CMP(a, <, b)

#endif

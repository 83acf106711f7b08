/* The check harness of the C callers in tests/c/, written once: expect() counts a check and prints the
 * ones that fail; expect_report(planned) prints "N passed, M failed" (and ", P planned" when the caller
 * declares how many checks a complete run makes) and returns the exit status: non-zero if a check failed
 * or fewer or more than the planned ones ran.  For a caller that declares no plan (planned < 0), the
 * Python test that runs it counts the checks its source makes (tests/helpers.py, planned_checks) and
 * compares; either way a check that never ran -- an early return, a loop that ran short -- fails. */
#ifndef TWST_TESTS_EXPECT_H
#define TWST_TESTS_EXPECT_H

#include <stdio.h>

static int passed, failed;

static void expect(int ok, const char *what)
{
    if (ok) {
        ++passed;
    } else {
        ++failed;
        printf("FAIL: %s\n", what);
    }
}

static int expect_report(int planned)
{
    if (planned < 0) {
        printf("%d passed, %d failed\n", passed, failed);
        return failed != 0;
    }
    printf("%d passed, %d failed, %d planned\n", passed, failed, planned);
    return failed != 0 || passed != planned;
}

#endif /* TWST_TESTS_EXPECT_H */

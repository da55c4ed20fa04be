/*
 * frozen_time.c -- an LD_PRELOAD shim that makes wall-clock time deterministic, so a
 * program that animates by gettimeofday (glxgears) draws the same frames on every run
 * and on every GL.
 *
 * Each gettimeofday() call returns the virtual clock and then advances it by
 * FROZEN_TIME_STEP_US microseconds (default 100000): with one call per frame, frame k
 * sees t0 + k * step. clock_gettime(CLOCK_REALTIME) and time() read the virtual clock
 * without advancing it. Monotonic and CPU clocks stay real: libraries time their own
 * waits by them, and a frozen monotonic clock could stall them.
 *
 * Build: cc -shared -fPIC -O1 frozen_time.c -o frozen_time.so -ldl
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdlib.h>
#include <sys/time.h>
#include <time.h>

static long long now_us = 1000000000LL * 1000000LL; /* 2001-09-09, a round number */
static long long step_us = -1;

static long long step(void)
{
    if (step_us < 0) {
        const char *s = getenv("FROZEN_TIME_STEP_US");
        step_us = s && *s ? atoll(s) : 100000;
    }
    return step_us;
}

int gettimeofday(struct timeval *tv, void *tz)
{
    (void)tz;
    tv->tv_sec = (time_t)(now_us / 1000000);
    tv->tv_usec = (suseconds_t)(now_us % 1000000);
    now_us += step();
    return 0;
}

int clock_gettime(clockid_t id, struct timespec *ts)
{
    static int (*real)(clockid_t, struct timespec *);
    if (id == CLOCK_REALTIME || id == CLOCK_REALTIME_COARSE) {
        ts->tv_sec = (time_t)(now_us / 1000000);
        ts->tv_nsec = (long)(now_us % 1000000) * 1000;
        return 0;
    }
    if (!real)
        real = (int (*)(clockid_t, struct timespec *))dlsym(RTLD_NEXT, "clock_gettime");
    return real(id, ts);
}

time_t time(time_t *t)
{
    time_t v = (time_t)(now_us / 1000000);
    if (t)
        *t = v;
    return v;
}

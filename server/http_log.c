/* http_log.c - access log lines and the latency clock. */
#include "http_log.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

uint64_t http_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

void http_log_request(const char *method, const char *path, int status, size_t bytes,
                      uint64_t usec)
{
    char line[512];
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    struct tm tm;
    gmtime_r(&now.tv_sec, &tm);
    size_t n = strftime(line, sizeof line, "%Y-%m-%dT%H:%M:%S", &tm);
    n += (size_t)snprintf(line + n, sizeof line - n, ".%03ldZ %.16s ", now.tv_nsec / 1000000L,
                          method);
    /* the path as sent, bounded, with no byte that could forge a second log line */
    for (const char *p = path; *p && n < 300; p++)
        line[n++] = (*p < 0x20 || *p == 0x7f) ? '?' : *p;
    n += (size_t)snprintf(line + n, sizeof line - n, " %d %zu %lluus\n", status, bytes,
                          (unsigned long long)usec);
    if (n > sizeof line)
        n = sizeof line;
    ssize_t w = write(STDERR_FILENO, line, n);
    (void)w;   /* a lost log line must not fail the request */
}

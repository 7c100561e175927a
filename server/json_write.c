/* json_write.c - streaming JSON writer; see json_write.h for the number format. */
#include "json_write.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

void jw_init(jw *w, buf *out)
{
    w->out = out;
    w->depth = 0;
    w->has_item[0] = 0;
}

/* Write the separator and the key (if any) that precede a value. */
static void jw_pre(jw *w, const char *key)
{
    if (w->has_item[w->depth])
        buf_putc(w->out, ',');
    w->has_item[w->depth] = 1;
    if (key) {
        jw_escape(w->out, key);
        buf_putc(w->out, ':');
    }
}

static void jw_open(jw *w, const char *key, char c)
{
    jw_pre(w, key);
    buf_putc(w->out, c);
    /* Deeper than JW_MAX_DEPTH is a programming error in an encoder; clamp, never overflow. */
    if (w->depth + 1 < JW_MAX_DEPTH)
        w->depth++;
    w->has_item[w->depth] = 0;
}

static void jw_close(jw *w, char c)
{
    buf_putc(w->out, c);
    if (w->depth > 0)
        w->depth--;
}

void jw_object_begin(jw *w, const char *key) { jw_open(w, key, '{'); }
void jw_object_end(jw *w) { jw_close(w, '}'); }
void jw_array_begin(jw *w, const char *key) { jw_open(w, key, '['); }
void jw_array_end(jw *w) { jw_close(w, ']'); }

static const double pow10_tab[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,
                                   1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17};

size_t jw_format_double(char *dst, double x)
{
    if (!isfinite(x)) {
        memcpy(dst, "null", 5);
        return 4;
    }
    if (x == 0.0) {
        memcpy(dst, "0", 2);
        return 1;
    }
    double ax = fabs(x);
    if (ax < 1e-6 || ax >= 1e15) {
        int n = snprintf(dst, 32, "%.*g", JW_DIGITS, x);
        return (size_t)n;
    }
    /* Fixed-point path: scale to an integer of JW_DIGITS digits and print it with a decimal
     * point; one multiplication, so the rounding error is far below the last digit kept. */
    int e = (int)floor(log10(ax));
    int dec = JW_DIGITS - 1 - e;
    if (dec < 0)
        dec = 0;
    uint64_t m = (uint64_t)llround(ax * pow10_tab[dec]);
    char digits[24];
    int nd = 0;
    do {
        digits[nd++] = (char)('0' + m % 10);
        m /= 10;
    } while (m);
    /* strip trailing zeros of the fractional part */
    int lead = 0;
    while (dec > 0 && lead < nd && digits[lead] == '0') {
        lead++;
        dec--;
    }
    char *p = dst;
    if (x < 0)
        *p++ = '-';
    int int_digits = nd - lead - dec;   /* digits before the point */
    if (int_digits <= 0) {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -int_digits; i++)
            *p++ = '0';
        for (int i = nd - 1; i >= lead; i--)
            *p++ = digits[i];
    } else {
        for (int i = nd - 1; i >= lead; i--) {
            *p++ = digits[i];
            if (i - lead == dec && dec > 0)
                *p++ = '.';
        }
    }
    *p = '\0';
    return (size_t)(p - dst);
}

void jw_number(jw *w, const char *key, double x)
{
    char tmp[32];
    jw_pre(w, key);
    buf_append(w->out, tmp, jw_format_double(tmp, x));
}

void jw_int(jw *w, const char *key, long long x)
{
    jw_pre(w, key);
    buf_printf(w->out, "%lld", x);
}

void jw_bool(jw *w, const char *key, bool x)
{
    jw_pre(w, key);
    buf_puts(w->out, x ? "true" : "false");
}

void jw_null(jw *w, const char *key)
{
    jw_pre(w, key);
    buf_puts(w->out, "null");
}

void jw_string(jw *w, const char *key, const char *s)
{
    jw_pre(w, key);
    jw_escape(w->out, s);
}

void jw_numbers(jw *w, const char *key, const double *x, size_t n, size_t stride, double scale)
{
    jw_array_begin(w, key);
    /* Reserve the worst case once per array: 24 bytes a number covers "-0.000001234567891,". */
    char *dst = buf_reserve(w->out, n * 26 + 2);
    if (!dst) {
        jw_array_end(w);
        return;
    }
    char *p = dst;
    for (size_t i = 0; i < n; i++) {
        if (i)
            *p++ = ',';
        p += jw_format_double(p, x[i * stride] * scale);
    }
    w->out->len += (size_t)(p - dst);
    w->out->data[w->out->len] = '\0';
    w->has_item[w->depth] = n > 0;
    jw_array_end(w);
}

void jw_escape(buf *out, const char *s)
{
    buf_putc(out, '"');
    const char *run = s;
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c >= 0x20 && c != '"' && c != '\\')
            continue;
        buf_append(out, run, (size_t)(s - run));
        switch (c) {
        case '"': buf_puts(out, "\\\""); break;
        case '\\': buf_puts(out, "\\\\"); break;
        case '\n': buf_puts(out, "\\n"); break;
        case '\t': buf_puts(out, "\\t"); break;
        case '\r': buf_puts(out, "\\r"); break;
        default: buf_printf(out, "\\u%04x", c); break;
        }
        run = s + 1;
    }
    buf_append(out, run, (size_t)(s - run));
    buf_putc(out, '"');
}

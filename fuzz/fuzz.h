/*
 * fuzz.h - what the libFuzzer harnesses (fuzz/fuzz_*.c) share. Each harness defines
 * FUZZ_ENTRY: LLVMFuzzerTestOneInput in the fuzz build (clang -fsanitize=fuzzer), or a
 * harness-named function in the replay build (fuzz/replay.c, the normal compiler), so the
 * corpora and regression inputs run in `make check` through the same code.
 */
#ifndef HS_FUZZ_H
#define HS_FUZZ_H

#include <stddef.h>
#include <stdint.h>

#include <jansson.h>

#ifndef FUZZ_ENTRY
#define FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

int FUZZ_ENTRY(const uint8_t *data, size_t size);

/* Keep one simulate input cheap: a library cycle is swapped for a 12-second trace, and a
 * request is skipped when its custom trace, solver step and coupled runs would need more
 * than FUZZ_SIM_BUDGET steps. Returns the body to decode (malloc'd, *len set; the input
 * itself when it is not a JSON object) or NULL to skip. */
#define FUZZ_SIM_BUDGET 20000.0
char *fuzz_sim_budget(const uint8_t *data, size_t size, size_t *len);

#endif

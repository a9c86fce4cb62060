/* The capturing fmi2CallbackLogger of the tests: a real variadic C function, as a
 * master has, that formats with vsnprintf and hands the result to a sink in Rust
 * through the componentEnvironment pointer (no global state). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*castfmu_test_sink)(void *context, const char *instance_name, int status,
                                  const char *category, const char *format,
                                  const char *message);

/* What componentEnvironment points to. */
typedef struct {
    castfmu_test_sink sink;
    void *context;
} castfmu_test_environment;

void castfmu_test_logger(void *environment, const char *instance_name, int status,
                         const char *category, const char *format, ...) {
    va_list args, copy;
    va_start(args, format);
    va_copy(copy, args);
    int n = vsnprintf(NULL, 0, format, copy);
    va_end(copy);
    char *buffer = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (buffer) {
        vsnprintf(buffer, (size_t)n + 1, format, args);
    }
    va_end(args);
    castfmu_test_environment *env = environment;
    if (env && env->sink) {
        env->sink(env->context, instance_name, status, category, format,
                  buffer ? buffer : "(vsnprintf failed)");
    }
    free(buffer);
}

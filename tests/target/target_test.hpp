// A minimal test runner for the emulated targets (GoogleTest is not built for
// them): TARGET_TEST registers a function, CHECK and CHECK_NEAR count
// failures, main() runs everything and prints "N tests run, M failed". The
// ctest check matches that line with the expected N, so a runner that runs
// fewer tests than written does not pass silently.
#ifndef CHUTEDYN_TESTS_TARGET_TEST_HPP
#define CHUTEDYN_TESTS_TARGET_TEST_HPP

#include <cmath>
#include <cstdio>

namespace target_test {

struct Case {
  const char* name;
  void (*run)();
};

inline Case g_cases[64];
inline int g_count = 0;
inline int g_failed_checks = 0;

struct Registrar {
  Registrar(const char* name, void (*run)()) {
    if (g_count < 64) g_cases[g_count++] = Case{name, run};
  }
};

inline void check(bool ok, const char* what, const char* file, int line) {
  if (ok) return;
  ++g_failed_checks;
  std::printf("  %s:%d: CHECK failed: %s\n", file, line, what);
}

inline void check_near(double a, double b, double tol, const char* what, const char* file,
                       int line) {
  const bool ok = std::fabs(a - b) <= tol;
  if (ok) return;
  ++g_failed_checks;
  std::printf("  %s:%d: CHECK_NEAR failed: %s: %.9g vs %.9g (tolerance %.3g)\n", file, line, what,
              a, b, tol);
}

inline int run_all() {
  int failed = 0;
  for (int i = 0; i < g_count; ++i) {
    const int before = g_failed_checks;
    g_cases[i].run();
    const bool ok = g_failed_checks == before;
    std::printf("[%s] %s\n", ok ? "  OK  " : " FAIL ", g_cases[i].name);
    failed += ok ? 0 : 1;
  }
  std::printf("%d tests run, %d failed\n", g_count, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace target_test

#define TARGET_TEST(name)                                             \
  static void name();                                                 \
  static const target_test::Registrar name##_registrar(#name, &name); \
  static void name()

#define CHECK(cond) target_test::check((cond), #cond, __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tol)                                                                  \
  target_test::check_near(static_cast<double>(a), static_cast<double>(b), (tol), #a, __FILE__, \
                          __LINE__)

#endif  // CHUTEDYN_TESTS_TARGET_TEST_HPP

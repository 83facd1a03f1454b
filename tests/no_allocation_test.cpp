// Zero heap allocations in the core: every malloc and operator new of the
// process is counted while a window is open, around initialisation and
// 10^5 steps, for both scalars.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "test_support.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
volatile bool g_counting = false;
volatile long g_allocations = 0;
void note() {
  if (g_counting) g_allocations = g_allocations + 1;
}
}  // namespace

// glibc lets a program replace malloc and friends; these count and forward.
extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note();
  *out = __libc_memalign(alignment, n);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* p) {
  __libc_free(p);
}
}

void* operator new(std::size_t n) {
  note();
  void* p = __libc_malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  void* p = __libc_memalign(static_cast<std::size_t>(a), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}

namespace chutedyn::test {
namespace {

// Opens the counting window for its lifetime. No gtest macro may run inside
// it (a failing assertion allocates its message).
class CountingWindow {
 public:
  CountingWindow() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountingWindow() { g_counting = false; }
  long count() const { return g_allocations; }
};

TEST(NoAllocationTest, TheCounterSeesAllocations) {
  long seen = 0;
  {
    CountingWindow w;
    int* p = new int(3);
    void* q = std::malloc(16);
    seen = w.count();
    std::free(q);
    delete p;
  }
  EXPECT_GE(seen, 2);
}

template <typename Scalar>
class NoAllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(NoAllocationTest, Scalars, );

TYPED_TEST(NoAllocationTest, InitialisationAndOneHundredThousandSteps) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-gust.json");  // read before the window
  const auto gust = HalfSineGust<S>::make(S(12.192), S(4), S(10), Vector3<S>(0, 1, 0));
  long allocations = -1;
  int failures = 0;
  S final_y1 = 0;
  {
    CountingWindow window;
    Simulator<S, HalfSineGust<S>> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, S(0.01), gust) == Status::ok ? 0 : 1;
    for (int i = 0; i < 100000; ++i)
      failures += sim.step().ok() ? 0 : 1;
    failures += sim.reset() == Status::ok ? 0 : 1;
    failures += sim.set_state(sim.state()) == Status::ok ? 0 : 1;
    final_y1 = sim.state()(state::y1);
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(d(final_y1), 0.0);  // after reset
}

TYPED_TEST(NoAllocationTest, VariableStepMode) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  VariableStepOptions<S> o;
  o.absolute_tolerance = is_float<S> ? S(1e-5) : S(1e-8);
  long allocations = -1;
  int failures = 0;
  {
    CountingWindow window;
    VariableStepSimulator<S> sim;
    failures += sim.init(ref.params, ref.table, ref.initial, o) == Status::ok ? 0 : 1;
    for (int k = 1; k <= 200; ++k)
      failures += sim.advance_to(S(k) * S(0.1)) == Status::ok ? 0 : 1;
    allocations = window.count();
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace chutedyn::test

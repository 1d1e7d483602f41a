#pragma once
// A global operator new that counts allocations while armed, for the tests that a hot path
// allocates nothing. Include it in exactly one source file of a test program (it defines the
// replaceable allocation functions); arm with `test::alloc::armed = true`.
#include <atomic>
#include <cstdlib>
#include <new>

namespace pkm::test::alloc {
inline std::atomic<bool> armed{false};
inline std::atomic<long> count{0};
}  // namespace pkm::test::alloc

// GCC pairs the builtin new with our free() after inlining and warns; the pair is ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (pkm::test::alloc::armed) ++pkm::test::alloc::count;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (pkm::test::alloc::armed) ++pkm::test::alloc::count;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
// every form of delete pairs with the malloc above (AddressSanitizer checks the pairs)
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

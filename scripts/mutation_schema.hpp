// Mutant schemata for scripts/mutate.py: every mutation site of the numeric core compiled into
// one build, the active one chosen at run time by PKM_MUTANT=K (none when unset). Written into
// the mutated tree by the script; never part of the library.
//   a + b  ->  a + pkm_mut::Sign<K>{} * b      (-b when K is active)
//   a - b  ->  a - pkm_mut::Sign<K>{} * b
//   a * b  ->  a * pkm_mut::Flip<K, '*'>{} * b  (a / b when K is active)
//   a / b  ->  a / pkm_mut::Flip<K, '/'>{} * b  ... see below
#pragma once
#include <cstdlib>
#include <cstdio>
#include <unistd.h>
#include <type_traits>
#include <utility>

namespace pkm_mut {

inline int active() {
  static const int k = [] {
    const char* s = std::getenv("PKM_MUTANT");
    return s ? std::atoi(s) : -1;
  }();
  return k;
}

// The flipped operator does not compile for these operand types: in text form the mutant would
// not build ("stillborn"). Registered at start-up (variable template initialisation); a test
// program run with such a mutant active exits 77 before any test.
inline bool note_invalid(int k) {
  if (k == active()) {
    std::fprintf(stderr, "pkm_mut: mutant %d does not compile in text form\n", k);
    std::fflush(stderr);
    _exit(77);
  }
  return true;
}
template <int K>
inline const bool invalid_site = note_invalid(K);

template <class T>
decltype(auto) plain(T&& x) {
  if constexpr (requires { x.eval(); }) {
    return x.eval();
  } else {
    return std::forward<T>(x);
  }
}

template <class T>
using plain_t = std::decay_t<decltype(plain(std::declval<T>()))>;

template <int K>
struct Sign {};

template <int K, class B>
auto operator*(Sign<K>, const B& b) -> plain_t<const B&> {
  using R = plain_t<const B&>;
  if constexpr (requires { R(-b); }) {
    if (active() == K) return R(-b);
  } else {
    (void)invalid_site<K>;
  }
  return R(b);
}

template <int K, char Op>
struct Flip {};

template <int K, char Op, class L>
struct Pending {
  L l;
};

template <int K, char Op, class L>
Pending<K, Op, L> operator*(const L& l, Flip<K, Op>) {
  return {l};
}

template <int K, char Op, class L, class B>
auto operator*(const Pending<K, Op, L>& p, const B& b) {
  if constexpr (Op == '*') {
    using R = plain_t<decltype(p.l * b)>;
    if constexpr (requires { R(p.l / b); }) {
      if (active() == K) return R(p.l / b);
    } else {
      (void)invalid_site<K>;
    }
    return R(p.l * b);
  } else {
    using R = plain_t<decltype(p.l / b)>;
    if constexpr (requires { R(p.l * b); }) {
      if (active() == K) return R(p.l * b);
    } else {
      (void)invalid_site<K>;
    }
    return R(p.l / b);
  }
}

}  // namespace pkm_mut

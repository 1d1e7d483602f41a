// io::round_significant (include/pkm/io/grid.hpp), in a file of its own: grid.cpp also holds the
// HDF5 writer, and the Python module, which rounds its axes the same way, must not pull Debian's
// static libhdf5.a (not position-independent code) into a shared object.
// io layer: outputs
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "pkm/io/grid.hpp"

namespace pkm::io {

double round_significant(double v, int digits) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  double r = v;
  std::from_chars(buf, buf + std::strlen(buf), r);
  return r;
}

}  // namespace pkm::io

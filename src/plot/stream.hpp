#pragma once
// Private RAII wrapper of one PLplot output stream (plinit in the constructor, plend1 in the
// destructor through plstream's own destructor). Only src/plot/ includes PLplot.
#include <plplot/plstream.h>

#include <filesystem>
#include <memory>

namespace pkm::plot::detail {

/// A pngcairo stream writing to `png`, white background, pkm's colour map 0:
/// 0 white, 1 black, 2..9 curve colours, 10 light grey.
class PngStream {
 public:
  PngStream(const std::filesystem::path& png, int width_px, int height_px, int sub_rows = 1);
  ~PngStream();
  PngStream(const PngStream&) = delete;
  PngStream& operator=(const PngStream&) = delete;
  plstream& operator*() { return *pls_; }
  plstream* operator->() { return pls_.get(); }

  static constexpr int kBlack = 1;
  static constexpr int kGrey = 10;
  /// Colour index of curve i (cycles through 8 colours).
  static int curve_colour(std::size_t i) { return 2 + static_cast<int>(i % 8); }

 private:
  std::unique_ptr<plstream> pls_;
};

/// Throws InvalidInput unless `png` can be created (PLplot would otherwise exit the process).
void check_writable(const std::filesystem::path& png);

}  // namespace pkm::plot::detail

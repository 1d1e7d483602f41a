#include "stream.hpp"

#include <fmt/format.h>

#include <fstream>

#include "pkm/core/error.hpp"

namespace pkm::plot::detail {

void check_writable(const std::filesystem::path& png) {
  std::ofstream f(png, std::ios::binary);
  if (!f)
    throw InvalidInput(
        fmt::format("cannot write the figure {}: check the folder exists and is writable", png.string()));
}

PngStream::PngStream(const std::filesystem::path& png, int width_px, int height_px, int sub_rows) {
  check_writable(png);
  pls_ = std::make_unique<plstream>();
  pls_->sdev("pngcairo");
  pls_->sfnam(png.string().c_str());
  pls_->spage(0, 0, width_px, height_px, 0, 0);
  static const PLINT r[] = {255, 0, 31, 255, 44, 214, 148, 140, 227, 23, 200};
  static const PLINT g[] = {255, 0, 119, 127, 160, 39, 103, 86, 119, 190, 200};
  static const PLINT b[] = {255, 0, 180, 14, 44, 40, 189, 75, 194, 207, 200};
  pls_->scmap0(r, g, b, 11);
  pls_->setopt("verbose", "0");
  if (sub_rows > 1) pls_->ssub(1, sub_rows);
  pls_->init();
  pls_->schr(0, sub_rows > 2 ? 0.9 : 1.0);
}

PngStream::~PngStream() = default;

}  // namespace pkm::plot::detail

// PoseData's owner of its buffers: a deep copy (Work's own copy: every buffer is a value), so
// a copied PoseData, and the warm-start memory in it, is independent of its source.
#include "work.hpp"

namespace pkm::mechanism {

PoseData::Buffers::Buffers() noexcept = default;
PoseData::Buffers::Buffers(std::unique_ptr<Work> w) noexcept : w_(std::move(w)) {}
PoseData::Buffers::~Buffers() = default;
PoseData::Buffers::Buffers(const Buffers& o) : w_(o.w_ ? std::make_unique<Work>(*o.w_) : nullptr) {}
PoseData::Buffers& PoseData::Buffers::operator=(const Buffers& o) {
  if (this == &o) return *this;
  if (!o.w_)
    w_.reset();
  else if (w_)
    *w_ = *o.w_;  // element-wise: buffers of the same sizes keep their storage
  else
    w_ = std::make_unique<Work>(*o.w_);
  return *this;
}
PoseData::Buffers::Buffers(Buffers&& o) noexcept = default;
PoseData::Buffers& PoseData::Buffers::operator=(Buffers&& o) noexcept = default;

}  // namespace pkm::mechanism

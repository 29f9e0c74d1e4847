// Bandwidth-limited playback of a .swg file (see stream_demo.h).
#include "stream_demo.h"

#include <algorithm>
#include <cmath>

namespace sww::viewer {

void StreamDemo::reset(std::shared_ptr<const std::vector<uint8_t>> file) {
  file_ = std::move(file);
  rewind();
}

void StreamDemo::rewind() {
  decoder_ = StreamDecoder(options_);
  status_ = Status::ok();
  elapsed_ = 0.0;
  budget_ = 0.0;
  fed_ = 0;
  playing_ = false;
}

double StreamDemo::duration_seconds() const {
  if (!(bandwidth_ > 0.0)) return 0.0;
  return static_cast<double>(total_bytes()) / bandwidth_;
}

void StreamDemo::feed_to(size_t target) {
  target = std::min(target, total_bytes());
  if (target <= fed_ || !status_) return;
  status_ = decoder_.feed(file_->data() + fed_, target - fed_);
  fed_ = target;
  if (!status_) playing_ = false;
}

size_t StreamDemo::advance(double dt_seconds) {
  if (!playing_ || file_ == nullptr || !(dt_seconds > 0.0)) return 0;
  elapsed_ += dt_seconds;
  budget_ += dt_seconds * std::max(bandwidth_, 0.0);
  const double whole = std::floor(budget_);
  budget_ -= whole;
  const size_t before = fed_;
  const double room = static_cast<double>(total_bytes() - fed_);
  feed_to(fed_ + static_cast<size_t>(std::min(whole, room)));
  if (finished()) playing_ = false;
  return fed_ - before;
}

void StreamDemo::seek_fraction(double fraction) {
  rewind();
  if (file_ == nullptr) return;
  const double f = std::clamp(fraction, 0.0, 1.0);
  feed_to(static_cast<size_t>(std::floor(f * static_cast<double>(file_->size()))));
  elapsed_ = bandwidth_ > 0.0 ? static_cast<double>(fed_) / bandwidth_ : 0.0;
}

}  // namespace sww::viewer

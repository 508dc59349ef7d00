#include "audio/resampler.hpp"

#include <soxr.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace dancevo::audio {

struct Resampler::Soxr {
  soxr_t handle = nullptr;
  ~Soxr() {
    if (handle != nullptr) soxr_delete(handle);
  }
};

Resampler::Resampler(double input_rate, double output_rate) : ratio_(output_rate / input_rate) {
  if (input_rate == output_rate) return;
  soxr_error_t error = nullptr;
  const soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  // Low quality (16-bit precision, passband to 90%) is far beyond what band
  // energies need and several times faster than the default.
  const soxr_quality_spec_t quality = soxr_quality_spec(SOXR_LQ, 0);
  soxr_ = std::make_unique<Soxr>();
  soxr_->handle = soxr_create(input_rate, output_rate, 1, &error, &io, &quality, nullptr);
  if (error != nullptr || soxr_->handle == nullptr)
    throw std::runtime_error(std::string("cannot create the resampler: ") +
                             (error != nullptr ? error : "unknown error"));
}

Resampler::~Resampler() = default;
Resampler::Resampler(Resampler&&) noexcept = default;
Resampler& Resampler::operator=(Resampler&&) noexcept = default;

std::span<const float> Resampler::process(std::span<const float> input) {
  if (!soxr_) {
    output_.assign(input.begin(), input.end());
    return output_;
  }
  const bool flushing = input.empty();
  output_.clear();
  std::size_t consumed = 0;
  // Flushing may return the tail in several pieces: loop until soxr gives nothing.
  for (;;) {
    const std::size_t room =
        static_cast<std::size_t>(std::ceil(static_cast<double>(input.size() - consumed) * ratio_)) +
        1024;
    const std::size_t start = output_.size();
    output_.resize(start + room);
    std::size_t used = 0;
    std::size_t made = 0;
    const soxr_error_t error =
        soxr_process(soxr_->handle, flushing ? nullptr : input.data() + consumed,
                     input.size() - consumed, &used, output_.data() + start, room, &made);
    if (error != nullptr) throw std::runtime_error(std::string("resampling failed: ") + error);
    consumed += used;
    output_.resize(start + made);
    if (flushing ? made == 0 : (consumed == input.size() && made < room)) break;
  }
  return output_;
}

}  // namespace dancevo::audio

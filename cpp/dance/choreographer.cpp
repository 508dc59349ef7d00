#include "dance/choreographer.hpp"

#include <stdexcept>
#include <string>

#include "common/parallel.hpp"
#include "neat/network.hpp"

namespace dancevo::dance {

Choreographer::Choreographer(const motion::ChannelMap& map) : map_(map) {}

std::size_t Choreographer::frames(const InputMatrix& song, double fps) const {
  return motion::frame_count(song.steps(), song.step_seconds, fps);
}

void Choreographer::perform_into(std::span<const neat::Genome> dancers, const InputMatrix& song,
                                 double fps, std::span<double> degrees) {
  perform_into(dancers, song, Rhythm{}, motion::Motion{}, fps, degrees);
}

motion::Performance Choreographer::perform(const neat::Genome& dancer, const InputMatrix& song,
                                           double fps) {
  return perform(dancer, song, Rhythm{}, motion::Motion{}, fps);
}

void Choreographer::perform_into(std::span<const neat::Genome> dancers, const InputMatrix& song,
                                 const Rhythm& rhythm, const motion::Motion& motion, double fps,
                                 std::span<double> degrees) {
  const std::size_t frames_per_dancer = frames(song, fps);
  const std::size_t channels = map_.channels.size();
  if (degrees.size() != dancers.size() * frames_per_dancer * channels)
    throw std::invalid_argument("the output holds " + std::to_string(degrees.size()) +
                                " angles, expected " +
                                std::to_string(dancers.size() * frames_per_dancer * channels));
  if (outputs_.size() < dancers.size()) outputs_.resize(dancers.size());
  // Checked in order (the first dancer that does not fit is the one named),
  // then heard over the cores, each into its own buffer.
  std::vector<neat::Network> networks;
  networks.reserve(dancers.size());
  for (std::size_t d = 0; d < dancers.size(); ++d) {
    networks.emplace_back(dancers[d]);
    check_fits(networks.back(), d, song);
  }
  std::vector<std::span<const float>> outputs(dancers.size());
  for_each_in_parallel(dancers.size(),
                       [&](std::size_t d) { outputs[d] = hear(networks[d], d, song); });
  motion::perform_all_into(outputs, song.steps(), song.step_seconds, fps, map_, motion, rhythm,
                           degrees);
}

void Choreographer::check_fits(const neat::Network& network, std::size_t slot,
                               const InputMatrix& song) const {
  const std::size_t channels = map_.channels.size();
  if (network.output_count() != channels)
    throw std::invalid_argument("dancer " + std::to_string(slot + 1) + " drives " +
                                std::to_string(network.output_count()) + " joints, the body has " +
                                std::to_string(channels));
  if (network.input_count() != song.channels())
    throw std::invalid_argument("dancer " + std::to_string(slot + 1) + " hears " +
                                std::to_string(network.input_count()) + " inputs, the song gives " +
                                std::to_string(song.channels()));
}

std::span<const float> Choreographer::hear(const neat::Network& network, std::size_t slot,
                                           const InputMatrix& song) {
  const std::size_t channels = map_.channels.size();
  if (outputs_.size() <= slot) outputs_.resize(slot + 1);
  outputs_[slot].resize(song.steps() * channels);
  neat::evaluate_into(network, song, outputs_[slot]);
  return outputs_[slot];
}

motion::Performance Choreographer::perform(const neat::Network& network, const InputMatrix& song,
                                           const Rhythm& rhythm, const motion::Motion& motion,
                                           double fps) {
  motion::Performance result;
  result.frames = frames(song, fps);
  result.channels = map_.channels.size();
  result.fps = fps;
  result.degrees.resize(result.frames * result.channels);
  check_fits(network, 0, song);
  const std::span<const float> outputs = hear(network, 0, song);
  motion::perform_all_into(std::span<const std::span<const float>>(&outputs, 1), song.steps(),
                           song.step_seconds, fps, map_, motion, rhythm, result.degrees);
  return result;
}

motion::Performance Choreographer::perform(const neat::Genome& dancer, const InputMatrix& song,
                                           const Rhythm& rhythm, const motion::Motion& motion,
                                           double fps) {
  return perform(neat::Network(dancer), song, rhythm, motion, fps);
}

}  // namespace dancevo::dance

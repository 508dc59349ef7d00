#pragma once
// From dancers and a song to joint angles: each network hears the song step by
// step (neat), and its outputs drive the 34 joints (motion). One object keeps
// its scratch buffers between calls, so that re-dancing a generation after
// every click touches no fresh memory (page faults cost more than the maths).
#include <span>
#include <vector>

#include "common/input_matrix.hpp"
#include "common/rhythm.hpp"
#include "motion/channel_map.hpp"
#include "motion/motion_model.hpp"
#include "motion/perform.hpp"
#include "neat/genome.hpp"
#include "neat/network.hpp"

namespace dancevo::dance {

class Choreographer {
 public:
  explicit Choreographer(const motion::ChannelMap& map);

  // Frames for a song at `fps` (see motion::frame_count).
  std::size_t frames(const InputMatrix& song, double fps) const;

  // Angles in degrees of every dancer, dancers x frames x 34, row-major, into
  // `degrees` (size dancers.size() * frames(song, fps) * 34). Throws
  // std::invalid_argument when a genome does not hear this kind of song (its
  // input count differs from the song's channels) or the sizes do not fit.
  void perform_into(std::span<const neat::Genome> dancers, const InputMatrix& song, double fps,
                    std::span<double> degrees);
  motion::Performance perform(const neat::Genome& dancer, const InputMatrix& song, double fps);

  // The same with a motion model (motion/motion_model.hpp); `musical` needs the
  // rhythm of the same song (song::Heard::rhythm).
  void perform_into(std::span<const neat::Genome> dancers, const InputMatrix& song,
                    const Rhythm& rhythm, const motion::Motion& motion, double fps,
                    std::span<double> degrees);
  motion::Performance perform(const neat::Genome& dancer, const InputMatrix& song,
                              const Rhythm& rhythm, const motion::Motion& motion, double fps);

  // One network built once (neat::Network of a genome) dancing one song: for
  // callers that dance the same dancer to many short songs (the clips of
  // measure/), where building the network would cost more than hearing.
  // Throws as perform().
  motion::Performance perform(const neat::Network& network, const InputMatrix& song,
                              const Rhythm& rhythm, const motion::Motion& motion, double fps);

  const motion::ChannelMap& channel_map() const noexcept { return map_; }

 private:
  // Throws std::invalid_argument when the dancer `slot` does not hear this song
  // or drive this body.
  void check_fits(const neat::Network& network, std::size_t slot, const InputMatrix& song) const;
  // The evaluation of one dancer that check_fits passed into outputs_[slot]
  // (safe for different slots at once when outputs_ holds them all).
  std::span<const float> hear(const neat::Network& network, std::size_t slot,
                              const InputMatrix& song);

  motion::ChannelMap map_;
  std::vector<std::vector<float>> outputs_;  // one steps x 34 buffer per dancer, reused
};

}  // namespace dancevo::dance

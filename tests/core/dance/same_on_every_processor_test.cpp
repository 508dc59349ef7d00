// A dance is the same doubles on every processor. The motion's inner loop is
// built for several x86-64 processors and the loader picks one (perform.cpp);
// a farm node, CI and the animator's machine must still bake the same keys from
// the same files. The digests below are of the portable build's doubles (the
// ThreadSanitizer build, which has no clones, gives them too): a processor
// whose build rounds differently, or a change that moves any angle by a bit,
// fails here.
#include <filesystem>

#include <gtest/gtest.h>

#include "../common/bit_digest.hpp"
#include "dance/choreographer.hpp"
#include "formats/dancer_file.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/motion_model.hpp"
#include "song/song.hpp"

namespace dancevo::dance {
namespace {

const std::filesystem::path kData(DANCEVO_TEST_DATA);
const std::filesystem::path kSamples = kData / ".." / ".." / "samples";

unsigned long long digest_of_dance(motion::MotionModel model, double fps) {
  const auto dancer = formats::read_dancer_file(kData / "neat" / "audio_dancer.json");
  const auto heard = song::listen(kSamples / "demo_dnb.wav");
  Choreographer choreographer(motion::humanoid_34());
  const auto performance = choreographer.perform(dancer.genome, heard.inputs, heard.rhythm,
                                                 motion::motion_with_defaults(model), fps);
  test::BitDigest digest;
  digest.add(performance.degrees);
  return digest.value();
}

TEST(SameOnEveryProcessor, ThePapersMotion) {
  EXPECT_EQ(digest_of_dance(motion::MotionModel::paper, 30.0), 0x3e58f61e144ed59bull);
  EXPECT_EQ(digest_of_dance(motion::MotionModel::paper, 24.0), 0x1ef044c414177f7full);
}

TEST(SameOnEveryProcessor, TheMusicalMotion) {
  EXPECT_EQ(digest_of_dance(motion::MotionModel::musical, 30.0), 0xa089f34bb2890db8ull);
  EXPECT_EQ(digest_of_dance(motion::MotionModel::musical, 60.0), 0x35ee14fb9b30deb9ull);
}

}  // namespace
}  // namespace dancevo::dance

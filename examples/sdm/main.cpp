// A robot's route as a sequence of views in Kanerva's sparse distributed memory (Kanerva 1988; used for robot
// navigation by Mendes, Crisóstomo & Coimbra 2008): each view is a small grey-level image (8 × 8 bytes, a corridor
// whose pattern drifts as the robot moves), Gray-coded into a 512-bit address; the memory stores view t → view t+1.
// The robot then starts from a noisy view in the middle of the route and follows it to the end, and a view it has
// never seen gets it "lost"; noisy views of every place are read in one batch. The memory is saved and loaded back, and
// the loaded copy follows the same route.
#include <cairn/sdm.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

namespace {

// View t of the corridor: a stripe pattern whose phase moves 3 pixels a step, plus seeded sensor noise.
std::vector<int> corridor_view(int t, cairn::Rng& rng) {
  std::vector<int> pixels(64);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const int stripe = ((x * 16 + y * 5 + 3 * t * 8) / 24) % 2;
      const int noise = static_cast<int>(cairn::uniform_index(rng, 9)) - 4;
      pixels[static_cast<std::size_t>(y * 8 + x)] = std::clamp(60 + 120 * stripe + 11 * t % 50 + noise, 0, 255);
    }
  }
  return pixels;
}

}  // namespace

int main() {
  cairn::Rng rng(42);
  const cairn::GrayCode gray(8);
  std::vector<cairn::BitVector> route;
  for (int t = 0; t < 50; ++t) route.push_back(cairn::encode_values(gray, corridor_view(t, rng)));

  cairn::SdmParameters parameters;
  parameters.address_bits = route.front().size();  // 64 pixels × 8 bits
  parameters.locations = 20000;
  parameters.radius = cairn::radius_for_activation(512, 20000, 40.0);  // about 40 active locations per view
  parameters.seed = 7;
  cairn::SequenceMemory<> memory(parameters, 1);
  memory.store(route);
  std::printf("stored %zu views of %zu bits in %zu hard locations, radius %zu\n", memory.views().size(), memory.bits(),
              parameters.locations, parameters.radius);

  cairn::BitVector cue = route[20];
  for (int i = 0; i < 40; ++i) cue.flip(static_cast<std::size_t>(cairn::uniform_index(rng, cue.size())));
  const auto followed = memory.follow(cue);
  std::printf("from view 20 with 40 flipped bits: %zu steps, last view matched %zu, stopped: %s\n", followed.steps(),
              followed.matched.back(),
              followed.stop == cairn::FollowStop::end_of_sequence ? "end of the route" : "other");

  const auto unknown = memory.follow(cairn::BitVector::random(512, rng));
  std::printf("from a view never seen (%zu bits from the nearest view): %s\n", unknown.distance.front(),
              unknown.stop == cairn::FollowStop::too_far ? "lost (too far from every stored view)" : "other");

  // Where is the robot? Noisy views of every place but the last, read in one batch: read_many scans the hard
  // locations once for all 49 cues (instead of 49 scans), and each read predicts the view after the cue's place.
  std::vector<cairn::BitVector> noisy;
  for (std::size_t t = 0; t + 1 < route.size(); ++t) {
    cairn::BitVector v = route[t];
    for (int i = 0; i < 40; ++i) v.flip(static_cast<std::size_t>(cairn::uniform_index(rng, v.size())));
    noisy.push_back(v);
  }
  const std::vector<cairn::SdmRead> reads = memory.memory().read_many(noisy);
  std::size_t recognised = 0;
  for (std::size_t t = 0; t < reads.size(); ++t) recognised += memory.nearest_view(reads[t].bits).first == t + 1;
  std::printf("49 noisy views read in one batch: the next place recognised for %zu of them\n", recognised);

  std::stringstream file;
  cairn::save_sdm(file, memory);
  const auto loaded = cairn::load_sequence_sdm<>(file);
  const bool same = loaded.follow(cue).views == followed.views;
  std::printf("saved (%zu bytes) and loaded: the loaded memory follows the same route: %s\n", file.str().size(),
              same ? "yes" : "no");
  return followed.stop == cairn::FollowStop::end_of_sequence && same ? 0 : 1;
}

// A sample + update of a network, and a learner's step, allocate nothing once the activity is built: counted by
// replacing the global operator new for this test executable (it forwards to malloc and only counts). Not under
// AddressSanitizer, whose own operator new/delete pairing check the replacement would trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <cairn/core/random.hpp>
#include <cairn/reinforce/codec.hpp>
#include <cairn/reinforce/update.hpp>

#include "support/catch.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define CAIRN_REINFORCE_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAIRN_REINFORCE_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef CAIRN_REINFORCE_COUNT_ALLOCATIONS
#define CAIRN_REINFORCE_COUNT_ALLOCATIONS 1
#endif

#if CAIRN_REINFORCE_COUNT_ALLOCATIONS
namespace {
std::size_t g_allocations = 0;
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("sample, update, step, greedy into an activity and decode do not allocate", "[reinforce][update]") {
  for (std::size_t hidden : {std::size_t{3}, std::size_t{8}}) {
    cairn::BernoulliNetwork net(cairn::NetworkShape{.hidden = hidden});
    cairn::Rng rng(5);
    net.randomize(rng, 0.5);
    cairn::ReinforceLearner learner(net, {.rule = cairn::ReinforceRule::trace_eligibility,
                                          .learning_rate = 0.2,
                                          .trace_decay = 0.85,
                                          .weight_decay = 0.005});
    const cairn::ParameterCodec codec = cairn::phoenix_codec();
    cairn::NetworkActivity activity(learner.shape());
    std::vector<double> values(codec.group_count());
    const Eigen::Vector4d x(0.2, 0.4, 0.6, 0.8);
    const std::vector<double> xs = {0.2, 0.4, 0.6, 0.8};
    const std::size_t before = g_allocations;
    double total = 0.0;
    for (int t = 0; t < 100; ++t) {
      learner.sample(x, rng, activity);
      learner.update(activity, 0.5);
      total += learner.step(xs, rng, [&](std::span<const std::uint8_t> y) {
        codec.decode(y, values);
        return values[0] / 63.0;
      });
      learner.greedy(x, activity);
    }
    CHECK(g_allocations == before);
    CHECK(total > 0.0);
  }
}
#endif  // CAIRN_REINFORCE_COUNT_ALLOCATIONS

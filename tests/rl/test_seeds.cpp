#include <catch2/catch.hpp>

#include "rl/seeds.hpp"

#include <set>

using namespace shm::rl;

TEST_CASE("derived seeds are deterministic and distinct across streams and indices", "[rl]") {
  CHECK(deriveSeed(1, Stream::Episode, 3) == deriveSeed(1, Stream::Episode, 3));
  std::set<std::uint64_t> seen;
  for (std::uint64_t base : {0ULL, 1ULL, 2ULL})
    for (Stream s : {Stream::Init, Stream::Episode, Stream::Rollout, Stream::Minibatch, Stream::Eval})
      for (std::uint64_t i = 0; i < 50; ++i) seen.insert(deriveSeed(base, s, i));
  CHECK(seen.size() == 3 * 5 * 50);
  CHECK(deriveSeed(1, Stream::Episode, 3) == shm::core::mixSeed(1, 2, 3));  // the stream's number is part of the seed
}

TEST_CASE("rank 0 keeps the run seed; other ranks get their own", "[rl]") {
  CHECK(rankSeed(42, 0) == 42);
  CHECK(rankSeed(42, 1) != 42);
  CHECK(rankSeed(42, 1) != rankSeed(42, 2));
  CHECK(rankSeed(42, 1) == deriveSeed(42, Stream::Rank, 1));
}

TEST_CASE("the seed ranges are disjoint, in order, and each seed lies in one at most", "[rl]") {
  for (size_t i = 0; i < kSeedRanges.size(); ++i) {
    CHECK(kSeedRanges[i].first <= kSeedRanges[i].last);
    if (i > 0) CHECK(kSeedRanges[i - 1].last < kSeedRanges[i].first);
    CHECK(seedRange(kSeedRanges[i].name) == &kSeedRanges[i]);
    CHECK(rangeOf(kSeedRanges[i].first) == &kSeedRanges[i]);
    CHECK(rangeOf(kSeedRanges[i].last) == &kSeedRanges[i]);
  }
  CHECK(seedRange("test")->contains(seedRange("test")->first));
  CHECK_FALSE(seedRange("test")->contains(seedRange("validation")->last));
  CHECK(seedRange("holdout") == nullptr);
  CHECK(rangeOf(kSeedRanges.back().last + 1) == nullptr);
  // The shipped policy's training seed and the seeds its changes were judged on.
  CHECK(rangeOf(1)->name == "training");
  CHECK(rangeOf(1001)->name == "validation");
  CHECK(rangeOf(2002)->name == "validation");
}

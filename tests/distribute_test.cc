// The work-distribution layer in one process (TBB threads, no MPI): every index evaluated and
// delivered exactly once, results independent of the thread count, failures propagated, and
// results carried bit for bit by the byte codec. tests/mpi_test.cc runs it under mpirun.
#include <gtest/gtest.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "verify/distribute/byte_codec.h"
#include "verify/distribute/mpi_session.h"
#include "verify/distribute/work_distribution.h"

namespace {

using dynlift::ByteReader;
using dynlift::ByteWriter;

// A deterministic item of uneven cost: the result depends on the index only.
std::string work(std::size_t i) {
  double v = 0;
  for (std::size_t k = 0; k < (i % 7) * 200; ++k) v += std::sin(static_cast<double>(i * 31 + k));
  ByteWriter w;
  w.put<std::uint64_t>(i).put(v).putString(std::string(i % 5, static_cast<char>('a' + i % 26)));
  return w.take();
}

std::map<std::size_t, std::string> collect(const std::vector<std::size_t>& todo, int threads, int* calls = nullptr) {
  std::map<std::size_t, std::string> got;
  int n = 0;
  const bool root = dynlift::runDistributed(
      todo, work,
      [&](std::size_t i, const std::string& bytes) {
        ++n;  // one thread at a time: a data race here would be a failure of the contract (TSan, ASan)
        EXPECT_TRUE(got.emplace(i, bytes).second) << "index " << i << " delivered twice";
      },
      dynlift::WorkOptions{threads});
  EXPECT_TRUE(root);
  if (calls) *calls = n;
  return got;
}

TEST(Distribute, NoMpiWithoutLauncher) {
  // ctest does not start this under mpirun: MPI stays untouched and this process is rank 0 of 1.
  EXPECT_FALSE(dynlift::mpiActive());
  EXPECT_TRUE(dynlift::isRootRank());
  EXPECT_EQ(dynlift::worldSize(), 1);
}

TEST(Distribute, EveryIndexDeliveredExactlyOnce) {
  std::vector<std::size_t> todo(1000);
  std::iota(todo.begin(), todo.end(), 0);
  int calls = 0;
  const auto got = collect(todo, 2, &calls);
  EXPECT_EQ(calls, 1000);
  ASSERT_EQ(got.size(), 1000u);
  for (std::size_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(got.count(i), 1u) << i;
    EXPECT_EQ(got.at(i), work(i)) << i;
  }
}

TEST(Distribute, ASubsetInAnyOrderGivesExactlyThatSubset) {
  // A resumed study passes only the missing indices, in any order.
  std::vector<std::size_t> todo;
  for (std::size_t i = 3; i < 5000; i += 7) todo.push_back(i);
  std::shuffle(todo.begin(), todo.end(), std::mt19937(20070410));
  const auto got = collect(todo, 3);
  ASSERT_EQ(got.size(), todo.size());
  for (std::size_t i : todo) EXPECT_EQ(got.at(i), work(i));
}

TEST(Distribute, ResultsDoNotDependOnTheThreadCount) {
  std::vector<std::size_t> todo(777);
  std::iota(todo.begin(), todo.end(), 0);
  const auto one = collect(todo, 1);
  for (int threads : {2, 4, 8}) EXPECT_EQ(collect(todo, threads), one) << threads << " threads";
}

TEST(Distribute, NothingToDoDeliversNothing) {
  int calls = -1;
  EXPECT_TRUE(collect({}, 2, &calls).empty());
  EXPECT_EQ(calls, 0);
}

TEST(Distribute, AFailingItemPropagatesItsOwnException) {
  std::vector<std::size_t> todo(200);
  std::iota(todo.begin(), todo.end(), 0);
  const auto failing = [](std::size_t i) -> std::string {
    if (i == 123) throw std::invalid_argument("item 123 is bad");
    return work(i);
  };
  try {
    dynlift::runDistributed(todo, failing, [](std::size_t, const std::string&) {}, dynlift::WorkOptions{2});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "item 123 is bad");
  }
}

TEST(Distribute, AFailingConsumerPropagatesItsOwnException) {
  std::vector<std::size_t> todo(50);
  std::iota(todo.begin(), todo.end(), 0);
  EXPECT_THROW(dynlift::runDistributed(
                   todo, work, [](std::size_t i, const std::string&) { if (i == 7) throw std::length_error("disk"); },
                   dynlift::WorkOptions{2}),
               std::length_error);
}

TEST(Distribute, CheckOnRootWithoutMpiIsTheCheckItself) {
  EXPECT_THROW(dynlift::checkOnRoot([] { throw std::out_of_range("folder"); }), std::out_of_range);
  bool ran = false;
  dynlift::checkOnRoot([&] { ran = true; });
  EXPECT_TRUE(ran);
}

TEST(Distribute, WorkThreadsIsTheOptionOrTheCores) {
  // An explicit count, clamped to what TBB may run (a larger arena makes TBB warn on stderr).
  EXPECT_EQ(dynlift::workThreads(dynlift::WorkOptions{3}), std::min(3, tbb::info::default_concurrency()));
  EXPECT_EQ(dynlift::workThreads(dynlift::WorkOptions{1024}), tbb::info::default_concurrency());
  EXPECT_GE(dynlift::workThreads(dynlift::WorkOptions{}), 1);
}

TEST(ByteCodec, CarriesEveryBitOfADouble) {
  const double values[] = {0.0, -0.0, 1.0 / 3.0, std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(),
                           6.02214076e23};
  ByteWriter w;
  for (double v : values) w.put(v);
  w.putString(std::string("a\0b,\n", 5)).put(true).put<std::int32_t>(-7);
  const std::string bytes = w.bytes();
  ByteReader r(bytes);
  for (double v : values) {
    const double back = r.get<double>();
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0);
  }
  EXPECT_EQ(r.getString(), std::string("a\0b,\n", 5));
  EXPECT_TRUE(r.get<bool>());
  EXPECT_EQ(r.get<std::int32_t>(), -7);
  EXPECT_TRUE(r.atEnd());
}

TEST(ByteCodec, TruncatedBytesAreRefused) {
  ByteWriter w;
  w.putString("twelve bytes");
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 1);
  ByteReader r(cut);
  EXPECT_THROW(r.getString(), std::runtime_error);
  const std::string tiny = "abc";
  ByteReader r2(tiny);
  EXPECT_THROW(r2.get<double>(), std::runtime_error);
}

}  // namespace

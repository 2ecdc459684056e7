// LatencyHistogram, HistogramsCsv and MonotonicNs (transport/timing_stats.h): 1 µs bins,
// exact percentiles to the bin, the last bin for everything beyond 100 ms, the CSV's rows.
#include "transport/timing_stats.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>

namespace augtask {
namespace {

TEST(LatencyHistogram, CountsMaxAndPercentilesToTheMicrosecondBin) {
  auto h = std::make_unique<LatencyHistogram>();
  EXPECT_EQ(h->PercentileNs(0.5), 0);  // empty
  for (int us = 1; us <= 100; ++us) h->Add(us * 1000 + 500);  // one sample in each bin 1..100
  EXPECT_EQ(h->count(), 100);
  EXPECT_EQ(h->max_ns(), 100500);
  EXPECT_EQ(h->PercentileNs(0.5), 51000);   // the 50th sample sits in bin 50: edge 51 µs
  EXPECT_EQ(h->PercentileNs(0.07), 8000);   // rank 7 exactly, not one off
  EXPECT_EQ(h->PercentileNs(1.0), 100500);  // capped at the exact maximum
  EXPECT_EQ(h->CountAbove(90000), 11);      // bins 90..100
  EXPECT_EQ(h->CountAbove(0), 100);
}

TEST(LatencyHistogram, NegativeCountsAsZeroHugeGoesToTheLastBinClearEmpties) {
  auto h = std::make_unique<LatencyHistogram>();
  h->Add(-5);
  h->Add(int64_t{5} * 1000 * 1000 * 1000);  // 5 s
  EXPECT_EQ(h->bins()[0], 1);
  EXPECT_EQ(h->bins()[LatencyHistogram::kBins - 1], 1);
  EXPECT_EQ(h->max_ns(), int64_t{5} * 1000 * 1000 * 1000);
  h->Clear();
  EXPECT_EQ(h->count(), 0);
  EXPECT_EQ(h->max_ns(), 0);
  EXPECT_EQ(h->CountAbove(0), 0);
}

TEST(HistogramsCsv, OneRowPerNonEmptyBin) {
  auto a = std::make_unique<LatencyHistogram>();
  auto b = std::make_unique<LatencyHistogram>();
  a->Add(2500);
  a->Add(2700);
  b->Add(7000);
  // (Written by the processes with WriteWholeFile: tests/core/bounded_file_test.cc.)
  EXPECT_EQ(HistogramsCsv({{"a", a.get()}, {"b", b.get()}}), "name,bin_us,count\na,2,2\nb,7,1\n");
}

TEST(MonotonicNs, NeverGoesBackAndAgreesWithMicroseconds) {
  const int64_t t0 = MonotonicNs();
  usleep(2000);
  const int64_t t1 = MonotonicNs();
  EXPECT_GE(t1 - t0, 2000000);  // slept at least 2 ms (a lower bound holds on any machine)
  EXPECT_GE(MonotonicUs(), t1 / 1000);
}

}  // namespace
}  // namespace augtask

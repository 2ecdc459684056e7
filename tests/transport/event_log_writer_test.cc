#include "transport/event_log_writer.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "transport/event_log.h"

namespace augtask {
namespace {

using Bytes = std::vector<uint8_t>;

struct Event {
  std::string channel;
  Bytes data;
  int64_t utime;
};

// Events of several shapes: no data, a typical message, one near a datagram's size.
std::vector<Event> SampleEvents() {
  std::vector<Event> events = {{"augtask/state", Bytes(300, 1), 1797317885418293},
                               {"augtask/command", Bytes(), 1797317885418300},
                               {"x", Bytes(65000, 0), 1797317885418250}};
  for (std::size_t i = 0; i < events[2].data.size(); ++i) events[2].data[i] = i * 31 % 251;
  return events;
}

// The format written out by hand (independent of the writer): big-endian fields.
void Put(Bytes* out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}
Bytes Expected(const std::vector<Event>& events) {
  Bytes out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    Put(&out, 0xEDA1DA01u, 4);
    Put(&out, i, 8);
    Put(&out, static_cast<uint64_t>(events[i].utime), 8);
    Put(&out, events[i].channel.size(), 4);
    Put(&out, events[i].data.size(), 4);
    out.insert(out.end(), events[i].channel.begin(), events[i].channel.end());
    out.insert(out.end(), events[i].data.begin(), events[i].data.end());
  }
  return out;
}

Bytes ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string Write(const std::string& name, const std::vector<Event>& events) {
  const std::string path = ::testing::TempDir() + "event_log_writer_test_" + name + ".lcm";
  EventLogWriter w(path);
  for (const Event& e : events) {
    EXPECT_TRUE(w.Append(e.channel.data(), static_cast<int>(e.channel.size()), e.data.data(),
                         static_cast<int>(e.data.size()), e.utime));
  }
  EXPECT_TRUE(w.Close()) << w.error();
  EXPECT_EQ(w.events_written(), static_cast<int64_t>(events.size()));
  return path;
}

TEST(EventLogWriter, WritesLcmLoggerFormatByteForByte) {
  const auto events = SampleEvents();
  EXPECT_EQ(ReadAll(Write("bytes", events)), Expected(events));
}

TEST(EventLogWriter, LcmsOwnReaderReadsItBack) {
  const auto events = SampleEvents();
  lcm::LogFile log(Write("lcm", events), "r");
  ASSERT_TRUE(log.good());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const lcm::LogEvent* e = log.readNextEvent();
    ASSERT_NE(e, nullptr) << "event " << i;
    EXPECT_EQ(e->eventnum, static_cast<int64_t>(i));
    EXPECT_EQ(e->timestamp, events[i].utime);
    EXPECT_EQ(e->channel, events[i].channel);
    const auto* data = static_cast<const uint8_t*>(e->data);
    EXPECT_EQ(Bytes(data, data + e->datalen), events[i].data);
  }
  EXPECT_EQ(log.readNextEvent(), nullptr);
}

TEST(EventLogWriter, ProjectReaderReadsEveryEventAcrossBufferFlushes) {
  // 20 events of 60 kB: more than four buffers' worth, flushed as the buffer fills.
  std::vector<Event> events;
  for (int i = 0; i < 20; ++i) events.push_back({"augtask/state", Bytes(60000, i), 1000 + i});
  EventLogReader reader(Write("flushes", events));
  LogEvent e;
  for (const Event& want : events) {
    ASSERT_TRUE(reader.Next(&e));
    EXPECT_EQ(e.channel, want.channel);
    EXPECT_EQ(e.data, want.data);
    EXPECT_EQ(e.utime, want.utime);
  }
  EXPECT_FALSE(reader.Next(&e));
}

TEST(EventLogWriter, RefusesAnEventLargerThanItsBufferAndGoesOn) {
  const std::string path = ::testing::TempDir() + "event_log_writer_test_large.lcm";
  EventLogWriter w(path);
  const Bytes big(EventLogWriter::kBufferBytes, 0);
  EXPECT_FALSE(w.Append("a", 1, big.data(), static_cast<int>(big.size()), 1));
  EXPECT_FALSE(w.Append("", 0, big.data(), 1, 1));  // no channel
  EXPECT_TRUE(w.Append("a", 1, big.data(), 10, 2));
  EXPECT_TRUE(w.Close());
  EXPECT_EQ(w.too_large(), 2);
  EXPECT_EQ(w.events(), 1);
  EXPECT_EQ(CheckEventLog(path), 1);
}

TEST(EventLogWriter, FullDiskIsANamedErrorAndEverythingAfterIsRefused) {
  EventLogWriter w("/dev/full");
  const Bytes data(100, 3);
  EXPECT_TRUE(w.Append("a", 1, data.data(), 100, 1));  // buffered
  EXPECT_FALSE(w.Flush());
  EXPECT_EQ(w.error(),
            "/dev/full: error while writing the LCM log at byte 0: No space left on device");
  EXPECT_FALSE(w.Append("a", 1, data.data(), 100, 2));
  EXPECT_FALSE(w.Close());
  EXPECT_EQ(w.events(), 1);
  EXPECT_EQ(w.events_written(), 0);
}

TEST(EventLogWriter, UnwritablePathsThrowNamingThePath) {
  const std::string missing = ::testing::TempDir() + "no_such_dir/log.lcm";
  try {
    EventLogWriter w(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              missing + ": cannot write the LCM log: No such file or directory");
  }
  // A FIFO with no reader: an error at once, not a wait in open().
  const std::string fifo = ::testing::TempDir() + "event_log_writer_test_fifo";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(EventLogWriter w(fifo), std::runtime_error);
  ::unlink(fifo.c_str());
}

}  // namespace
}  // namespace augtask

#include "transport/event_log.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

namespace augtask {
namespace {

using Bytes = std::vector<uint8_t>;

// A timestamp like lcm-logger's (wall time, µs).
constexpr int64_t kT0 = 1797317885418293;

void Put(Bytes* out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// One event as lcm-logger writes it, with every field settable.
struct RawEvent {
  uint32_t sync = kLogSyncWord;
  int64_t number = 0;
  int64_t utime = 0;
  std::string channel = "augtask/state";
  Bytes data = Bytes(40, 7);
  int64_t channel_length = -1;  // -1: the channel's size
  int64_t data_length = -1;     // -1: the data's size

  void AppendTo(Bytes* out) const {
    Put(out, sync, 4);
    Put(out, static_cast<uint64_t>(number), 8);
    Put(out, static_cast<uint64_t>(utime), 8);
    Put(out, static_cast<uint64_t>(channel_length < 0 ? channel.size() : channel_length), 4);
    Put(out, static_cast<uint64_t>(data_length < 0 ? data.size() : data_length), 4);
    out->insert(out->end(), channel.begin(), channel.end());
    out->insert(out->end(), data.begin(), data.end());
  }
  int64_t size() const { return kLogHeaderSize + channel.size() + data.size(); }
};

std::string WriteLog(const std::string& name, const Bytes& bytes) {
  const std::string path = ::testing::TempDir() + "event_log_test_" + name + ".lcm";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Three good events, then `bad` as event 3 (at byte 3 * good size).
std::string LogWithBadEvent(const std::string& name, const RawEvent& bad) {
  Bytes bytes;
  for (int i = 0; i < 3; ++i) {
    RawEvent e;
    e.number = i;
    e.utime = kT0 + 1000 * (i + 1);
    e.AppendTo(&bytes);
  }
  bad.AppendTo(&bytes);
  return WriteLog(name, bytes);
}

// The message of reading `path` to its end.
std::string ReadError(const std::string& path) {
  try {
    CheckEventLog(path);
  } catch (const LogFormatError& e) {
    return e.what();
  }
  return "no error";
}

RawEvent Good4th() {
  RawEvent e;
  e.number = 3;
  e.utime = kT0 + 4000;
  return e;
}

const int64_t kBad = 3 * RawEvent().size();  // byte of event 3

std::string At3(const std::string& path, const std::string& problem) {
  return path + ": event 3 at byte " + std::to_string(kBad) + ": " + problem;
}

TEST(EventLog, ReadsWhatLiblcmWrites) {
  const std::string path = ::testing::TempDir() + "event_log_test_liblcm.lcm";
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    for (int i = 0; i < 5; ++i) {
      std::vector<uint8_t> data(static_cast<std::size_t>(10 * i), static_cast<uint8_t>(i));
      lcm::LogEvent event;
      event.eventnum = 0;  // liblcm numbers the events itself
      event.timestamp = 100 + i;
      event.channel = "augtask/ch" + std::to_string(i);
      event.datalen = static_cast<int32_t>(data.size());
      event.data = data.data();
      ASSERT_EQ(log.writeEvent(&event), 0);
    }
  }
  EventLogReader reader(path);
  LogEvent event;
  int64_t offset = 0;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(reader.Next(&event));
    EXPECT_EQ(event.index, i);
    EXPECT_EQ(event.offset, offset);
    EXPECT_EQ(event.event_number, i);
    EXPECT_EQ(event.utime, 100 + i);
    EXPECT_EQ(event.channel, "augtask/ch" + std::to_string(i));
    EXPECT_EQ(event.data, Bytes(static_cast<std::size_t>(10 * i), static_cast<uint8_t>(i)));
    offset += kLogHeaderSize + static_cast<int64_t>(event.channel.size() + event.data.size());
  }
  EXPECT_FALSE(reader.Next(&event));
  EXPECT_EQ(reader.events(), 5);
}

TEST(EventLog, EmptyFileHasNoEvents) { EXPECT_EQ(CheckEventLog(WriteLog("empty", {})), 0); }

TEST(EventLog, MissingFileNamesIt) {
  const std::string path = ::testing::TempDir() + "event_log_test_none.lcm";
  std::remove(path.c_str());
  EXPECT_EQ(ReadError(path), path + ": cannot open the file: No such file or directory (LCM log)");
}

TEST(EventLog, GoodEventsThenOneMoreAreRead) {
  EXPECT_EQ(CheckEventLog(LogWithBadEvent("good", Good4th())), 4);
}

TEST(EventLog, DataLengthInt32MaxIsRejectedBeforeAnyAllocation) {
  RawEvent e = Good4th();
  e.data_length = 0x7FFFFFFF;
  const std::string path = LogWithBadEvent("int32max", e);
  EXPECT_EQ(ReadError(path), At3(path, "data length 2147483647 is not in 0..1048576"));
}

TEST(EventLog, NegativeAndOversizedLengthsAreRejected) {
  RawEvent e = Good4th();
  e.data_length = 0xFFFFFFFF;
  std::string path = LogWithBadEvent("negative_data", e);
  EXPECT_EQ(ReadError(path), At3(path, "data length -1 is not in 0..1048576"));
  e.data_length = kMaxLogDataLength + 1;
  path = LogWithBadEvent("big_data", e);
  EXPECT_EQ(ReadError(path), At3(path, "data length 1048577 is not in 0..1048576"));
  e = Good4th();
  e.channel_length = 0xFFFFFFFB;
  path = LogWithBadEvent("negative_channel", e);
  EXPECT_EQ(ReadError(path), At3(path, "channel length -5 is not in 1..255"));
  e.channel_length = 0;
  path = LogWithBadEvent("empty_channel", e);
  EXPECT_EQ(ReadError(path), At3(path, "channel length 0 is not in 1..255"));
  e = Good4th();
  e.channel = std::string(256, 'a');
  path = LogWithBadEvent("long_channel", e);
  EXPECT_EQ(ReadError(path), At3(path, "channel length 256 is not in 1..255"));
}

TEST(EventLog, MaximalLengthsAreAccepted) {
  RawEvent e = Good4th();
  e.channel = std::string(kMaxLogChannelLength, 'a');
  e.data = Bytes(kMaxLogDataLength, 1);
  EXPECT_EQ(CheckEventLog(LogWithBadEvent("max", e)), 4);
}

TEST(EventLog, BadSyncWordIsRejected) {
  RawEvent e = Good4th();
  e.sync = 0xEDA1DA02;
  const std::string path = LogWithBadEvent("sync", e);
  EXPECT_EQ(ReadError(path), At3(path, "bad sync word 0xEDA1DA02 (expected 0xEDA1DA01)"));
}

TEST(EventLog, ChannelWithNulOrControlByteIsRejected) {
  RawEvent e = Good4th();
  e.channel[3] = '\0';
  std::string path = LogWithBadEvent("nul", e);
  EXPECT_EQ(ReadError(path), At3(path, "channel name has a NUL byte at position 3"));
  e = Good4th();
  e.channel[0] = '\x7f';
  path = LogWithBadEvent("del", e);
  EXPECT_EQ(ReadError(path),
            At3(path, "channel name has the non-printable byte 0x7F at position 0"));
  e = Good4th();
  e.channel.back() = '\xc3';
  path = LogWithBadEvent("utf8", e);
  EXPECT_EQ(ReadError(path),
            At3(path, "channel name has the non-printable byte 0xC3 at position 12"));
}

TEST(EventLog, TruncatedTailIsRejectedWhereverItEnds) {
  Bytes full;
  for (int i = 0; i < 4; ++i) {
    RawEvent e;
    e.number = i;
    e.utime = kT0 + 1000 * (i + 1);
    e.AppendTo(&full);
  }
  const std::size_t event3 = static_cast<std::size_t>(kBad);
  const std::size_t channel = event3 + kLogHeaderSize;
  const std::size_t data = channel + RawEvent().channel.size();
  struct Cut {
    std::size_t size;
    std::string problem;
  };
  for (const Cut& cut : std::vector<Cut>{
           {event3 + 1, "truncated: the file ends inside the event header (1 of 28 bytes)"},
           {channel - 1, "truncated: the file ends inside the event header (27 of 28 bytes)"},
           {channel, "truncated: the file ends inside the channel name (0 of 13 bytes)"},
           {data - 1, "truncated: the file ends inside the channel name (12 of 13 bytes)"},
           {data, "truncated: the file ends inside the data (0 of 40 bytes)"},
           {full.size() - 1, "truncated: the file ends inside the data (39 of 40 bytes)"}}) {
    const std::string path =
        WriteLog("cut" + std::to_string(cut.size), Bytes(full.begin(), full.begin() + cut.size));
    EXPECT_EQ(ReadError(path), At3(path, cut.problem));
  }
  EXPECT_EQ(CheckEventLog(WriteLog("uncut", full)), 4);
}

TEST(EventLog, EventNumbersMustIncreaseAndTimestampsNotGoBack) {
  RawEvent e = Good4th();
  e.number = 2;
  std::string path = LogWithBadEvent("number_same", e);
  EXPECT_EQ(ReadError(path), At3(path, "event number 2 does not increase (previous 2)"));
  e.number = INT64_MIN;  // an overflowed count
  path = LogWithBadEvent("number_negative", e);
  EXPECT_EQ(ReadError(path), At3(path, "event number -9223372036854775808 is negative"));
  e = Good4th();
  e.utime = kT0 + 3000 - kMaxLogTimestampStepBack - 1;
  path = LogWithBadEvent("time_back", e);
  EXPECT_EQ(ReadError(path), At3(path, "timestamp " + std::to_string(e.utime) +
                                           " us goes back more than 1000000 us (previous " +
                                           std::to_string(kT0 + 3000) + " us)"));
  e.utime = -1;
  path = LogWithBadEvent("time_negative", e);
  EXPECT_EQ(ReadError(path), At3(path, "timestamp -1 us is negative"));
  e.utime = kT0 + 3000;  // equal timestamps are fine (one receive time for two messages)
  EXPECT_EQ(CheckEventLog(LogWithBadEvent("time_same", e)), 4);
  e.utime = kT0 + 3000 - kMaxLogTimestampStepBack;  // so are small steps back (see the constant)
  EXPECT_EQ(CheckEventLog(LogWithBadEvent("time_back_1s", e)), 4);
  e.number = 100;  // gaps in the numbering are fine (a logger that dropped events)
  EXPECT_EQ(CheckEventLog(LogWithBadEvent("number_gap", e)), 4);
}

TEST(EventLog, FailNamesTheEvent) {
  const std::string path = LogWithBadEvent("fail", Good4th());
  EventLogReader reader(path);
  LogEvent event;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(reader.Next(&event));
  try {
    reader.Fail(event, "too late");
    FAIL();
  } catch (const LogFormatError& e) {
    EXPECT_EQ(std::string(e.what()), At3(path, "too late"));
  }
}

}  // namespace
}  // namespace augtask

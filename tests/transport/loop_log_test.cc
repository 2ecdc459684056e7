// LoopLog: the loop's lines come out whole and in order, a full ring drops (and counts) the
// newest, a long line is cut to one slot with its newline.
#include "transport/loop_log.h"

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace augtask {
namespace {

std::vector<std::string> Lines(std::FILE* f) {
  std::rewind(f);
  std::vector<std::string> lines;
  char buf[1024];
  while (std::fgets(buf, sizeof buf, f)) lines.emplace_back(buf);
  return lines;
}

TEST(LoopLog, LinesComeOutInOrder) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    LoopLog log(f, 1);
    for (int i = 0; i < 1000; ++i) {
      while (!log.Printf("line %d", i)) {
      }  // the printer keeps up; retry only if it was behind
    }
    log.Flush();
  }
  const std::vector<std::string> lines = Lines(f);
  ASSERT_EQ(lines.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(lines[i], "line " + std::to_string(i) + "\n");
  std::fclose(f);
}

TEST(LoopLog, AFullRingDropsTheNewestAndCountsIt) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  int64_t dropped = 0;
  {
    LoopLog log(f, 60000);  // the printer sleeps for a minute: nothing is taken meanwhile
    for (int i = 0; i < LoopLog::kSlots + 5; ++i) log.Printf("event %d\n", i);
    dropped = log.dropped();
  }  // the destructor prints what is queued
  EXPECT_EQ(dropped, 5);
  const std::vector<std::string> lines = Lines(f);
  ASSERT_EQ(lines.size(), static_cast<size_t>(LoopLog::kSlots));
  EXPECT_EQ(lines.back(), "event " + std::to_string(LoopLog::kSlots - 1) + "\n");
  std::fclose(f);
}

TEST(LoopLog, ALongLineIsCutToOneSlot) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    LoopLog log(f, 1);
    log.Printf("%s", std::string(1000, 'x').c_str());
    log.Printf("next");
  }
  const std::vector<std::string> lines = Lines(f);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], std::string(LoopLog::kLineBytes - 2, 'x') + "\n");
  EXPECT_EQ(lines[1], "next\n");
  std::fclose(f);
}

}  // namespace
}  // namespace augtask

// The timeline recorder (vp/common/src/timeline.cpp): tracks, the trace text, writing it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <systemc>

#include "arborist/vp/common/timeline.hpp"

namespace {

using arborist::vp::Timeline;
using sc_core::SC_NS;
using sc_core::SC_PS;
using sc_core::sc_time;

TEST(Timeline, SameNamesSameTrack) {
  Timeline tl;
  const Timeline::Track a = tl.track("kd.search", "TTU 0"), b = tl.track("kd.search", "BU 0");
  EXPECT_NE(a, b);
  EXPECT_EQ(tl.track("kd.search", "TTU 0"), a);
  EXPECT_EQ(tl.tracks(), 2u);
}

TEST(Timeline, EmptyAndReversedSlicesAreNotKept) {
  Timeline tl;
  const Timeline::Track t = tl.track("dma", "dma");
  tl.slice(t, sc_time(5, SC_NS), sc_time(5, SC_NS), "empty");
  tl.slice(t, sc_time(6, SC_NS), sc_time(5, SC_NS), "reversed");
  EXPECT_EQ(tl.slices(), 0u);
  tl.slice(t, sc_time(5, SC_NS), sc_time(7, SC_NS), "copy in");
  EXPECT_EQ(tl.slices(), 1u);
}

TEST(Timeline, TimesInMicrosecondsFromPicoseconds) {
  Timeline tl;
  const Timeline::Track t = tl.track("control", "phases");
  tl.slice(t, sc_time(1234567, SC_PS), sc_time(1234567 + 2000, SC_PS), "LOAD");
  tl.counter(t, "expansions", sc_time(3, SC_NS), 42);
  tl.set_end(sc_time(10, SC_NS));
  const std::string s = tl.text();
  EXPECT_NE(s.find("{\"name\": \"LOAD\", \"ph\": \"X\", \"ts\": 1.234567, \"dur\": 0.002000, \"pid\": 1, \"tid\": 1}"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("{\"name\": \"expansions\", \"ph\": \"C\", \"ts\": 0.003000, \"pid\": 1, \"args\": {\"value\": 42}}"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("\"thread_name\", \"ph\": \"M\", \"pid\": 1, \"tid\": 1, \"args\": {\"name\": \"phases\"}"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("\"end_us\": 0.010000"), std::string::npos) << s;
  EXPECT_EQ(s, tl.text());
}

TEST(Timeline, WriteRefusesAMissingFolderAndWritesWhole) {
  Timeline tl;
  tl.track("dma", "dma");
  const std::string why = tl.write("/no/such/folder/t.json");
  EXPECT_NE(why.find("does not exist"), std::string::npos) << why;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "arborist_timeline_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.json").string();
  EXPECT_EQ(tl.write(path), "");
  EXPECT_EQ(std::filesystem::file_size(path), tl.text().size());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace

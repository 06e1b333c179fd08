// common/io: the atomic write (temporary file, fsync, rename), the record-file format of every
// checkpoint and steady-start file (round trip bitwise; every flipped byte, every cut-off length,
// an appended byte and the old formats refused with the file named), the restart truncation of
// per-step text files, whole-line writing and the JSON files (text, non-finite numbers, bad UTF-8). A full disk is a small tmpfs that the test
// mounts (skipped only where the machine does not let it mount one: no root).
// References: CRC-32 check value 0xCBF43926 of "123456789" (the CRC catalogue's CRC-32/ISO-HDLC);
// the other expectations are the bytes and values written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "common/io/atomic_file.hpp"
#include "common/io/crc32.hpp"
#include "common/io/json_file.hpp"
#include "common/io/line_file.hpp"
#include "common/io/record_file.hpp"
#include "common/io/step_lines.hpp"
#include "tests/common/file_faults.hpp"

namespace fs = std::filesystem;
using namespace aero::io;
using aero::test::message_of;
using aero::test::SmallDisk;

namespace {

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_io_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& b) { std::ofstream(p, std::ios::binary | std::ios::trunc) << b; }

void write_sample(const std::string& path) {
  RecordWriter w(path, "test_checkpoint");
  w.put("step", std::int64_t{42});
  w.put("time", 0.125);
  w.put_text("config_hash", "0123456789abcdef");
  w.put_array("U", std::vector<double>{1.0, -2.5, 1e-300, 3.0});
  w.commit();
}

}  // namespace

TEST(Crc32, CheckValueAndContinuation) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u);
  EXPECT_EQ(crc32("", 0), 0u);
}

TEST(AtomicFile, WritesWholeOrNothingAndLeavesNoTemporaryFile) {
  const fs::path d = fresh_dir("atomic");
  const std::string path = (d / "out.txt").string();
  write_file_atomic(path, "first\n");
  write_file_atomic(path, [](std::ostream& o) { o << "second " << 2 << "\n"; });
  EXPECT_EQ(slurp(path), "second 2\n");
  {
    AtomicFile f(path);
    f.write("never committed");
  }  // destroyed without commit: the old file stays
  EXPECT_EQ(slurp(path), "second 2\n");
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "out.txt") << "left behind";
  const std::string m = message_of([&] { write_file_atomic("/proc/aero_no_such/x.txt", "x"); });
  EXPECT_NE(m.find("/proc/aero_no_such/x.txt: cannot create the temporary file"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(AtomicFile, AFullDiskLeavesTheOldFileAndNamesIt) {
  const fs::path d = fresh_dir("full");
  SmallDisk disk(d / "disk", 64);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): no full-disk test";
  const std::string path = (d / "disk" / "summary.json").string();
  write_file_atomic(path, "{\"status\": \"running\"}\n");
  const std::string big(1 << 20, 'x');
  const std::string m = message_of([&] { write_file_atomic(path, big); });
  EXPECT_NE(m.find(path + ": cannot write: No space left on device"), std::string::npos) << m;
  EXPECT_EQ(slurp(path), "{\"status\": \"running\"}\n");
  for (const auto& e : fs::directory_iterator(d / "disk")) EXPECT_EQ(e.path().filename(), "summary.json");
  // A record file likewise.
  const std::string ck = (d / "disk" / "ck.bin").string();
  const std::string m2 = message_of([&] {
    RecordWriter w(ck, "test_checkpoint");
    w.put_array("U", std::vector<double>(1 << 17, 1.0));
    w.commit();
  });
  EXPECT_NE(m2.find(ck + ": cannot write"), std::string::npos) << m2;
  EXPECT_FALSE(fs::exists(ck));
}

TEST(RecordFile, RoundTripsBitwise) {
  const fs::path d = fresh_dir("round");
  const std::string path = (d / "a.bin").string();
  write_sample(path);
  const RecordFile f = RecordFile::read(path, "test_checkpoint", "run it again");
  EXPECT_EQ(f.kind(), "test_checkpoint");
  EXPECT_EQ(f.integer("step"), 42);
  EXPECT_EQ(f.real("time"), 0.125);
  EXPECT_EQ(f.text("config_hash"), "0123456789abcdef");
  EXPECT_EQ(f.reals("U", 4), (std::vector<double>{1.0, -2.5, 1e-300, 3.0}));
  EXPECT_EQ(RecordFile::read_any(path, "").kind(), "test_checkpoint");
  EXPECT_NE(message_of([&] { (void)f.reals("U", 5); }).find("array 'U' has 4 entries, this case needs 5"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)f.real("step"); }).find("record 'step' is an integer, not a number"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)f.integer("nope"); }).find(path + ": no record 'nope'"), std::string::npos);
  EXPECT_NE(message_of([] { RecordWriter w("/dev/null/x", "k"); }).find("cannot create"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)RecordFile::read(path, "fluid_checkpoint", "r"); })
                .find("a test_checkpoint file, not a fluid_checkpoint; r"),
            std::string::npos);
  fs::remove_all(d);
}

TEST(RecordFile, EveryFlippedByteEveryCutAndAnAppendedByteAreRefusedNamingTheFile) {
  const fs::path d = fresh_dir("damage");
  const std::string good = (d / "good.bin").string(), bad = (d / "bad.bin").string();
  write_sample(good);
  const std::string b = slurp(good);
  const std::string remedy = "restart from another checkpoint step";
  int refused = 0;
  for (std::size_t at = 0; at < b.size(); ++at) {
    std::string c = b;
    c[at] = static_cast<char>(c[at] ^ 0x20);
    spit(bad, c);
    const std::string m = message_of([&] { (void)RecordFile::read(bad, "test_checkpoint", remedy); });
    refused += m.rfind(bad + ": ", 0) == 0 && m.find(remedy) != std::string::npos;
  }
  EXPECT_EQ(refused, static_cast<int>(b.size())) << "every flipped byte refused, naming the file";
  refused = 0;
  for (std::size_t n = 0; n < b.size(); ++n) {
    spit(bad, b.substr(0, n));
    const std::string m = message_of([&] { (void)RecordFile::read(bad, "test_checkpoint", remedy); });
    refused += m.rfind(bad + ": ", 0) == 0;
  }
  EXPECT_EQ(refused, static_cast<int>(b.size())) << "every cut-off length refused";
  spit(bad, b + "x");
  EXPECT_NE(message_of([&] { (void)RecordFile::read(bad, "test_checkpoint", remedy); }).find(bad + ": cut off or damaged"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)RecordFile::read((d / "none.bin").string(), "test_checkpoint", remedy); })
                .find("none.bin: no such file; " + remedy),
            std::string::npos);
  fs::remove_all(d);
}

TEST(RecordFile, TheFormatsBeforeRecordFilesAreRefusedWithHowToRegenerate) {
  const fs::path d = fresh_dir("old");
  const std::string p = (d / "steady_flow.bin").string();
  for (const char* mark : {"AEFLCKP1", "AEFLCKP2", "AEROCPL1", "RTSHCKP1"}) {
    spit(p, std::string(mark) + std::string(300, '\1'));
    const std::string m = message_of([&] { (void)RecordFile::read(p, "fluid_steady_flow", "r"); });
    EXPECT_NE(m.find(p + ": a "), std::string::npos) << m;
    EXPECT_NE(m.find("in the format of an earlier version of this tool, without a checksum"), std::string::npos) << m;
    EXPECT_NE(m.find("Regenerate it with this version"), std::string::npos) << m;
  }
  spit(p, std::string(300, '\1') + "AEROSNC1" + std::string(48, '\0'));  // the old structure trailer
  EXPECT_NE(message_of([&] { (void)RecordFile::read(p, "k", "r"); }).find("structure_node checkpoint in the format"),
            std::string::npos);
  spit(p, "hello");
  EXPECT_NE(message_of([&] { (void)RecordFile::read(p, "k", "r"); }).find("not a file of this tool"), std::string::npos);
  fs::remove_all(d);
}

TEST(StepLines, KeepsHeadersAndStepsUpToTheRestartStep) {
  const fs::path d = fresh_dir("truncate");
  spit(d / "history.csv", "step,time_s,x\n1,0.1,5\n2,0.2,6\n3,0.3,7\n10,1.0,8\n");
  spit(d / "iterations.log", "# step subiteration\n1 1 a\n1 2 b\n2 1 c\n3 1 d\n3 2 e\n");
  const StepLines scan = scan_to_step((d / "history.csv").string(), 2);
  EXPECT_EQ(scan.lines_kept, 2);
  EXPECT_EQ(scan.header, "step,time_s,x");
  EXPECT_EQ(slurp(d / "history.csv"), "step,time_s,x\n1,0.1,5\n2,0.2,6\n3,0.3,7\n10,1.0,8\n") << "scan changes nothing";
  StepLines r = truncate_to_step((d / "history.csv").string(), 2);
  EXPECT_EQ(r.lines_kept, 2);
  EXPECT_EQ(r.lines_dropped, 2);
  EXPECT_EQ(r.last_step, 2);
  EXPECT_EQ(slurp(d / "history.csv"), "step,time_s,x\n1,0.1,5\n2,0.2,6\n");
  r = truncate_to_step((d / "iterations.log").string(), 2);
  EXPECT_EQ(r.lines_kept, 3);
  EXPECT_EQ(slurp(d / "iterations.log"), "# step subiteration\n1 1 a\n1 2 b\n2 1 c\n");
  const std::string m = message_of([&] { (void)truncate_to_step((d / "nothing.csv").string(), 2); });
  EXPECT_NE(m.find("nothing.csv: not found"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(StepLines, DropsALineCutOffByAKill) {
  const fs::path d = fresh_dir("torn");
  spit(d / "history.csv", "step,x\n1,5\n2,6\n3,7\n1");  // "1" of "14,..." written when the node was killed
  const StepLines r = truncate_to_step((d / "history.csv").string(), 3);
  EXPECT_EQ(r.lines_kept, 3);
  EXPECT_EQ(r.lines_dropped, 1);
  EXPECT_EQ(slurp(d / "history.csv"), "step,x\n1,5\n2,6\n3,7\n");
  fs::remove_all(d);
}

TEST(LineFile, WritesWholeLinesAndOnAFullDiskEndsWithTheLastWholeLine) {
  const fs::path d = fresh_dir("lines");
  {
    LineFile f((d / "a.log").string(), LineFile::Mode::fresh);
    f.line("# header");
    f.line("1 a");
    f.flush();
    EXPECT_EQ(slurp(d / "a.log"), "# header\n1 a\n");
  }
  {
    LineFile f((d / "a.log").string(), LineFile::Mode::append);
    f.line("2 b");
  }
  EXPECT_EQ(slurp(d / "a.log"), "# header\n1 a\n2 b\n");
  SmallDisk disk(d / "disk", 16);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): no full-disk test";
  const std::string path = (d / "disk" / "iterations.log").string();
  LineFile f(path, LineFile::Mode::fresh);
  f.line("# header");
  f.flush();
  std::string m;
  for (int k = 0; k < 100000 && m.empty(); ++k) {
    f.line(std::to_string(k) + " " + std::string(97, 'y'));
    m = message_of([&] { f.flush(); });
    if (m == "(no exception)") m.clear();
  }
  EXPECT_NE(m.find(path + ": cannot write: No space left on device"), std::string::npos) << m;
  const std::string b = slurp(path);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b.back(), '\n') << "the file ends with a whole line";
}

TEST(JsonFile, WritesOneMemberALineNonFiniteAsNullAndBadUtf8Replaced) {
  const fs::path d = fresh_dir("json");
  const std::string path = (d / "out.json").string();
  Json j;
  j["cl"] = 0.25;
  j["iterations"] = 12;
  j["drop"] = std::numeric_limits<double>::infinity();
  j["name"] = std::string("wing \xff");  // not UTF-8: written as U+FFFD, not an exception
  write_json_atomic(path, j);
  EXPECT_EQ(slurp(path), "{\n  \"cl\": 0.25,\n  \"iterations\": 12,\n  \"drop\": null,\n  \"name\": \"wing \xef\xbf\xbd\"\n}\n");
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "out.json");
  const Json back = read_json_object(path);
  EXPECT_EQ(back.at("iterations"), 12);
  EXPECT_EQ(json_string(back, "name"), "wing \xef\xbf\xbd");
  EXPECT_EQ(json_string(back, "cl"), "") << "not a string";
  EXPECT_EQ(json_string(back, "absent"), "");
  fs::remove_all(d);
}

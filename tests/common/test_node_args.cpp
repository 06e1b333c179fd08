// Command-line parsing shared by the three nodes.
#include <gtest/gtest.h>

#include "common/cli/node_main.hpp"

using namespace aero::cli;

namespace {
NodeArgs parse(std::vector<const char*> argv, const std::vector<FlagSpec>& extra = {{"modal", true, ""}}) {
  argv.insert(argv.begin(), "node");
  return parse_node_args("node", static_cast<int>(argv.size()), argv.data(), extra);
}
std::string usage_error(std::vector<const char*> argv) {
  try {
    parse(std::move(argv));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(NodeArgs, CommonAndNodeFlags) {
  const auto a = parse({"--config", "c.toml", "--set", "case.mach=0.5", "--set=coupler.steps=3", "--domain", "7",
                        "--modal", "6"});
  EXPECT_EQ(a.config_path, "c.toml");
  ASSERT_EQ(a.overrides.size(), 2u);
  EXPECT_EQ(a.overrides[1], "coupler.steps=3");
  EXPECT_EQ(*a.domain, 7);
  EXPECT_EQ(a.integer("modal"), 6);
}

TEST(NodeArgs, Errors) {
  EXPECT_EQ(usage_error({"--confg", "x"}), "unknown flag --confg (did you mean --config?)");
  EXPECT_EQ(usage_error({"--domain"}), "--domain needs a value");
  EXPECT_EQ(usage_error({"--domain", "x"}), "--domain x: not an integer");
  EXPECT_EQ(usage_error({"--domain", "999"}), "--domain must lie in [0, 230]");
  EXPECT_EQ(usage_error({"stray"}), "unexpected argument 'stray' (flags start with --)");
  // Strict: the whole value is the number.
  EXPECT_EQ(usage_error({"--domain", "5abc"}), "--domain 5abc: not an integer");
  EXPECT_EQ(usage_error({"--domain", " 5"}), "--domain  5: not an integer");
  EXPECT_EQ(usage_error({"--domain=7", "--modal"}), "--modal needs a value");
  EXPECT_EQ(usage_error({"--run-dir", "--config", "x"}), "--run-dir needs a value (got the flag --config)");
  EXPECT_EQ(usage_error({"--help=x"}), "--help takes no value");  // (=true / =false are CLI11's switch values)
  EXPECT_EQ(usage_error({"--confg=x"}), "unknown flag --confg (did you mean --config?)");
  EXPECT_EQ(usage_error({"-c", "x"}), "unexpected argument '-c' (flags start with --)");
}

TEST(NodeArgs, LastValueOfARepeatedFlagAndSwitches) {
  const auto a = parse({"--config", "a.toml", "--config=b.toml", "--help"});
  EXPECT_EQ(a.config_path, "b.toml");
  EXPECT_TRUE(a.has("help"));
  EXPECT_FALSE(a.has("modal"));
  EXPECT_THROW((void)a.value("modal"), UsageError);
}

TEST(NodeArgs, RunIdsAreCheckedBeforeTheyReachDds) {
  EXPECT_EQ(usage_error({"--run-id", std::string(70000, 'r').c_str()}),
            "--run-id: the run id has 70000 characters: give 1 to 200");
  EXPECT_NE(usage_error({"--run-id", "a b"}).find("printable ASCII characters other than a space"), std::string::npos);
  EXPECT_NE(usage_error({"--run-id", "run*"}).find("DDS partition wildcards"), std::string::npos);
  EXPECT_EQ(usage_error({"--run-id="}), "--run-id needs a value");
  EXPECT_EQ(parse({"--run-id", "cb-Test/0-123"}).run_id, "cb-Test/0-123");
}

TEST(NodeArgs, OneNumber) {
  const std::vector<FlagSpec> mach = {{"mach", true, ""}};
  EXPECT_EQ(parse({"--mach", "0.8"}, mach).number("mach"), 0.8);
  const auto error = [&](const char* v) {
    try {
      (void)parse({"--mach", v}, mach).number("mach", aero::config::Range{0.05, 10.0, false, true});
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("0.5,0.9"), "--mach 0.5,0.9: not a number (give one number, e.g. 0.8 or 1e-3)");
  EXPECT_EQ(error("inf"), "--mach inf: not a finite number: give a number in [0.05, 10)");
  EXPECT_EQ(error("1e-300"), "--mach 1e-300: out of range: give a number in [0.05, 10)");
  EXPECT_EQ(error(""), "--mach needs a value");
}

TEST(NodeArgs, NumberLists) {
  const auto a = parse({"--static", "100,2.5e3"}, {{"static", true, ""}});
  EXPECT_EQ(a.doubles("static"), (std::vector<double>{100.0, 2500.0}));
  const auto b = parse({"--static", "100,abc"}, {{"static", true, ""}});
  EXPECT_THROW((void)b.doubles("static"), UsageError);
  for (const char* bad : {"inf", "100,nan", "1,,2", "1,", "0.5x", "1e999"}) {
    const auto c = parse({"--static", bad}, {{"static", true, ""}});
    EXPECT_THROW((void)c.doubles("static"), UsageError) << bad;
  }
}

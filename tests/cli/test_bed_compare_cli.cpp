// biotill bed and biotill compare from the command line: a small bed with its
// progress and bed.json, settle options in a till deck, and input errors
// (exit 2, the option and value named, nothing written).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_bed_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(BedCli, PreparesABedWithProgressAndWritesBedJson) {
  const fs::path out = fresh("bed"), cache = fresh("cache");
  const std::string args = "bed --soil yrd-loam --bin 200x120x80 --seed 3 --cache " + cache.string() + " --out " +
                           out.string();
  auto r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("settling after trimming:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("p99 speed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle-steps/s"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("bytes per particle"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "bed.json"));
  EXPECT_GT(j["particles"].get<int>(), 100);
  EXPECT_FALSE(j["from_cache"].get<bool>());
  EXPECT_EQ(j["settle_mode"], "kinetic");
  auto again = run_cli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("from the cache"), std::string::npos) << again.out;
  // A fixed-time settle is another bed.
  auto fixed = run_cli(args + " --settle-mode time --settle-time 0.3");
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_NE(fixed.out.find("settled in 0.36 s simulated"), std::string::npos) << fixed.out;
  fs::remove_all(out);
  fs::remove_all(cache);
}

TEST(BedCli, BadSettleOptionsExit2AndWriteNothing) {
  const fs::path out = fresh("badbed");
  auto mode = run_cli("bed --settle-mode calm --no-cache --out " + out.string());
  EXPECT_EQ(mode.code, 2);
  EXPECT_NE(mode.err.find("--settle-mode = 'calm': must be kinetic, contacts or time"), std::string::npos) << mode.err;
  auto pct = run_cli("bed --settle-speed-percentile 0 --no-cache --out " + out.string());
  EXPECT_EQ(pct.code, 2);
  EXPECT_NE(pct.err.find("--settle-speed-percentile = '0' %: must be a number in (0, 100]"), std::string::npos)
      << pct.err;
  auto order = run_cli("bed --settle-min-time 2 --settle-max-time 1 --no-cache --out " + out.string());
  EXPECT_EQ(order.code, 2);
  EXPECT_NE(order.err.find("settle-max-time"), std::string::npos) << order.err;
  EXPECT_FALSE(fs::exists(out));
  // The same keys in a till deck.
  const fs::path deck = fresh("deck.yaml");
  { std::ofstream(deck) << "blade: it245\nsettle-mode: sometimes\n"; }
  auto d = run_cli("till " + deck.string() + " --no-cache --out " + out.string());
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("settle-mode = 'sometimes'"), std::string::npos) << d.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(deck);
}

TEST(CompareCli, InputErrorsBeforeAnyBed) {
  const fs::path out = fresh("cmp");
  auto one = run_cli("compare --blade it245 --no-cache --out " + out.string());
  EXPECT_EQ(one.code, 2);
  EXPECT_NE(one.err.find("compare needs at least 2"), std::string::npos) << one.err;
  auto unknown = run_cli("compare --blade it245 --blade it999 --no-cache --out " + out.string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("blade 'it999' is neither a mesh file nor a blade type"), std::string::npos)
      << unknown.err;
  auto conf = run_cli("compare --blade it245 --blade it225 --confidence 1.2 --no-cache --out " + out.string());
  EXPECT_EQ(conf.code, 2);
  EXPECT_NE(conf.err.find("--confidence = 1.2: must be in (0, 1)"), std::string::npos) << conf.err;
  auto beds = run_cli("compare --blade it245 --blade it225 --beds 0 --no-cache --out " + out.string());
  EXPECT_EQ(beds.code, 2);
  EXPECT_NE(beds.err.find("--beds"), std::string::npos) << beds.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliNumbers, ANonPositiveValueIsNamedPlainly) {
  const fs::path out = fresh("num");
  const std::vector<std::pair<std::string, std::string>> cases = {{"till --rpm 0", "--rpm"},
                                                                   {"till --speed -1", "--speed"},
                                                                   {"till --threads 0", "--threads"},
                                                                   {"compare --blade it245 --blade it225 --rpm nan", "--rpm"}};
  for (const auto& [args, name] : cases) {
    auto r = run_cli(args + " --no-cache --out " + out.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(name + ": "), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.err.find("is not > 0") != std::string::npos || r.err.find("is not a finite number") != std::string::npos)
        << args << ": " << r.err;
    EXPECT_EQ(r.err.find("1797693"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

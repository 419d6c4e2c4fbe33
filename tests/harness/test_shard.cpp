// Sharded sweeps (docs/scaling.md): --shard K/N and auto parsed with clear
// errors; the blocks partition the jobs; and, end to end, the 4 shards of
// tests/harness/data/shard_sweep.yaml merged by `crossdyn merge` give the
// unsharded run's results.json and JUnit, volatile fields stripped, byte
// for byte (docs/contract "Results that must repeat").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "crossdyn/engine.hpp"
#include "harness/shard.hpp"
#include "results/document.hpp"
#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

using harness::parse_shard;
using harness::Shard;
using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Json = results::Json;

const std::string kData = std::string(CROSSDYN_SOURCE_DIR) + "/tests/harness/data/";

harness::Getenv env(std::map<std::string, std::string> vars) {
  return [vars = std::move(vars)](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

std::string error_of(const std::string& spec, int count, const harness::Getenv& getenv) {
  try {
    parse_shard(spec, count, getenv);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Shard, ParsesKOfN) {
  const Shard s = parse_shard("3/4", 0, env({}));
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 4);
  EXPECT_TRUE(parse_shard("1/1", 0, env({})).whole());
}

TEST(Shard, BadSpecsAreClearErrors) {
  EXPECT_THAT(error_of("5/4", 0, env({})), HasSubstr("shard 5 of 4 is not in 1..4"));
  EXPECT_THAT(error_of("0/4", 0, env({})), HasSubstr("shard 0 of 4 is not in 1..4"));
  EXPECT_THAT(error_of("1/0", 0, env({})), HasSubstr("the shard count must be at least 1"));
  for (const char* bad : {"", "3", "a/b", "3/4x", "-1/4", "3 /4", "3/"})
    EXPECT_THAT(error_of(bad, 0, env({})), HasSubstr("expected K/N")) << bad;
  EXPECT_THAT(error_of("1/4", 3, env({})), HasSubstr("disagree"));
  EXPECT_THAT(error_of("auto", 0, env({})), HasSubstr("neither SLURM_ARRAY_TASK_ID"));
}

// Slurm: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT.
TEST(Shard, AutoFromASlurmArray) {
  const Shard s = parse_shard(
      "auto", 0,
      env({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  EXPECT_EQ(s.str(), "3/4");
  EXPECT_THAT(error_of("auto", 0, env({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})),
              HasSubstr("SLURM_ARRAY_TASK_MIN is not set"));
  // A stepped array (--array=0-6:2) leaves holes: task 6 of 4 is refused.
  EXPECT_THAT(error_of("auto", 0,
                       env({{"SLURM_ARRAY_TASK_ID", "6"},
                            {"SLURM_ARRAY_TASK_MIN", "0"},
                            {"SLURM_ARRAY_TASK_COUNT", "4"}})),
              HasSubstr("shard 7 of 4 is not in 1..4"));
  EXPECT_THAT(error_of("auto", 0,
                       env({{"SLURM_ARRAY_TASK_ID", "x"},
                            {"SLURM_ARRAY_TASK_MIN", "0"},
                            {"SLURM_ARRAY_TASK_COUNT", "4"}})),
              HasSubstr("SLURM_ARRAY_TASK_ID=x is not a whole number"));
}

// Kubernetes indexed Job: K = JOB_COMPLETION_INDEX + 1, N from --shard-count or CROSSDYN_SHARD_COUNT.
TEST(Shard, AutoFromAKubernetesIndexedJob) {
  EXPECT_EQ(parse_shard("auto", 4, env({{"JOB_COMPLETION_INDEX", "0"}})).str(), "1/4");
  EXPECT_EQ(parse_shard("auto", 0, env({{"JOB_COMPLETION_INDEX", "3"}, {"CROSSDYN_SHARD_COUNT", "4"}})).str(),
            "4/4");
  EXPECT_EQ(parse_shard("auto", 8, env({{"JOB_COMPLETION_INDEX", "3"}, {"CROSSDYN_SHARD_COUNT", "4"}})).str(),
            "4/8");  // --shard-count wins
  EXPECT_THAT(error_of("auto", 0, env({{"JOB_COMPLETION_INDEX", "3"}})),
              HasSubstr("CROSSDYN_SHARD_COUNT is not set"));
  EXPECT_THAT(error_of("auto", 3, env({{"JOB_COMPLETION_INDEX", "3"}})), HasSubstr("shard 4 of 3"));
}

// The blocks of 1..N cover 0..total once each, in order, sizes within one.
TEST(Shard, BlocksPartitionTheJobs) {
  for (std::size_t total : {0u, 1u, 3u, 22u, 240u})
    for (int n : {1, 2, 3, 4, 7, 30}) {
      std::size_t next = 0, smallest = total, largest = 0;
      for (int k = 1; k <= n; ++k) {
        const auto [first, last] = harness::shard_range({k, n}, total);
        EXPECT_EQ(first, next) << total << " " << k << "/" << n;
        next = last;
        smallest = std::min(smallest, last - first);
        largest = std::max(largest, last - first);
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(largest - smallest, 1u);
    }
}

struct Sharded {
  fs::path dir;
  CommandResult whole, merge_strip, whole_strip, merge;
  std::vector<CommandResult> shards;
  ~Sharded() {
    if (!dir.empty()) fs::remove_all(dir);
  }
};

// shard_sweep.yaml unsharded and in 4 shards, once per process.
const Sharded& sharded() {
  static Sharded s = [] {
    Sharded r;
    r.dir = fs::temp_directory_path() / ("crossdyn-shard-" + std::to_string(::getpid()));
    fs::remove_all(r.dir);
    const std::string d = r.dir.string(), suite = kData + "shard_sweep.yaml";
    r.whole = run_crossdyn("validate " + suite + " --out " + d + "/whole --junit " + d + "/whole.xml");
    std::string all;
    for (int k = 1; k <= 4; ++k) {
      const std::string out = d + "/shard" + std::to_string(k);
      r.shards.push_back(
          run_crossdyn("validate " + suite + " --shard " + std::to_string(k) + "/4 --out " + out));
      all = out + " " + all;  // any order
    }
    r.merge = run_crossdyn("merge " + all + "--out " + d + "/merged --junit " + d + "/merged.xml");
    r.merge_strip = run_crossdyn("merge " + all + "--out " + d + "/merged_strip --strip-volatile");
    r.whole_strip = run_crossdyn("merge " + d + "/whole --out " + d + "/whole_strip --strip-volatile");
    return r;
  }();
  return s;
}

TEST(ShardEndToEnd, FourShardsMergeToTheUnshardedRun) {
  const Sharded& s = sharded();
  ASSERT_EQ(s.whole.status, 0) << s.whole.err;
  for (const CommandResult& r : s.shards) ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(s.merge.status, 0) << s.merge.err;
  ASSERT_EQ(s.merge_strip.status, 0) << s.merge_strip.err;
  ASSERT_EQ(s.whole_strip.status, 0) << s.whole_strip.err;
  const std::string merged = slurp((s.dir / "merged_strip/results.json").string());
  ASSERT_FALSE(merged.empty());
  EXPECT_EQ(merged, slurp((s.dir / "whole_strip/results.json").string()));
  // The same through strip_volatile here, from the unstripped files.
  const Json a = Json::parse(slurp((s.dir / "merged/results.json").string()));
  const Json b = Json::parse(slurp((s.dir / "whole/results.json").string()));
  EXPECT_EQ(results::strip_volatile(a).dump(1), results::strip_volatile(b).dump(1));
  EXPECT_EQ(a["provenance"]["shard"], Json({{"merged", 4}}));
  // JUnit equal apart from its wall times. So is validate's table.
  EXPECT_EQ(results::strip_volatile_junit(slurp((s.dir / "merged.xml").string())),
            results::strip_volatile_junit(slurp((s.dir / "whole.xml").string())));
  EXPECT_EQ(s.merge.out, s.whole.out);
}

TEST(ShardEndToEnd, EachShardRunsItsBlockOnly) {
  const Sharded& s = sharded();
  std::size_t runs = 0;
  for (int k = 1; k <= 4; ++k) {
    const Json r = Json::parse(slurp((s.dir / ("shard" + std::to_string(k)) / "results.json").string()));
    EXPECT_EQ(r["provenance"]["shard"], Json({{"index", k}, {"count", 4}}));
    std::size_t mine = 0;
    for (const Json& sc : r["scenarios"]) mine += sc["runs"].size();
    EXPECT_TRUE(mine == 5 || mine == 6) << "shard " << k << ": " << mine << " of 22 jobs";
    runs += mine;
  }
  EXPECT_EQ(runs, 22u);
}

TEST(ShardEndToEnd, MergeRefusesAnIncompleteOrMixedSet) {
  const Sharded& s = sharded();
  const std::string d = s.dir.string();
  CommandResult r =
      run_crossdyn("merge " + d + "/shard1 " + d + "/shard2 " + d + "/shard4 --out " + d + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("shard 3/4 is missing"));
  r = run_crossdyn("merge " + d + "/shard1 " + d + "/shard1 --out " + d + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("shard 1/4 again"));
  r = run_crossdyn("merge " + d + "/shard1 " + d + "/whole --out " + d + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("but"));
  r = run_crossdyn("merge " + d + "/nowhere --out " + d + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("nowhere: cannot read"));
  EXPECT_FALSE(fs::exists(s.dir / "bad/results.json"));
}

TEST(ShardEndToEnd, BadShardOnTheCommandLine) {
  const CommandResult r = run_crossdyn("validate " + kData + "shard_sweep.yaml --shard 5/4");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard 5/4: shard 5 of 4 is not in 1..4"));
}

// More shards than jobs: the empty shards still merge.
TEST(ShardEndToEnd, MoreShardsThanJobs) {
  const fs::path d = fs::temp_directory_path() / ("crossdyn-shard-many-" + std::to_string(::getpid()));
  const std::string suite = kData + "one_model.yaml";
  std::string all;
  for (int k = 1; k <= 9; ++k) {
    const std::string out = (d / ("s" + std::to_string(k))).string();
    ASSERT_EQ(run_crossdyn("validate " + suite + " --shard " + std::to_string(k) + "/9 --out " + out).status,
              0);
    all += out + " ";
  }
  ASSERT_EQ(run_crossdyn("validate " + suite + " --out " + (d / "whole").string()).status, 0);
  ASSERT_EQ(run_crossdyn("merge " + all + "--strip-volatile --out " + (d / "m").string()).status, 0);
  ASSERT_EQ(run_crossdyn("merge " + (d / "whole").string() + " --strip-volatile --out " + (d / "w").string())
                .status,
            0);
  EXPECT_EQ(slurp((d / "m/results.json").string()), slurp((d / "w/results.json").string()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace crossdyn::testing

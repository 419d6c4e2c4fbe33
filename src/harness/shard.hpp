// Sharded sweeps (docs/scaling.md): which slice of a suite's engine x
// scenario x model jobs one shard runs, where `--shard auto` finds its place
// in a Slurm array or a Kubernetes indexed Job, and how the shards'
// results.json documents merge back into the one an unsharded run writes
// (volatile fields aside, docs/results-format.md).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "results/document.hpp"

namespace crossdyn::harness {

// Shard `index` of `count`, 1-based: 1/1 is the whole suite.
struct Shard {
  int index = 1;
  int count = 1;
  bool whole() const { return count == 1; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Reads an environment variable; nullptr when unset (std::getenv by default).
using Getenv = std::function<const char*(const char*)>;

// The variable giving N in a Kubernetes indexed Job when --shard-count is
// not given (a Job's completions are not in the pod's environment).
inline constexpr const char* kShardCountVariable = "CROSSDYN_SHARD_COUNT";

// `spec` is "K/N" (1 <= K <= N) or "auto": K and N from a Slurm array
// (K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1, N =
// SLURM_ARRAY_TASK_COUNT), else from a Kubernetes indexed Job (K =
// JOB_COMPLETION_INDEX + 1, N = `shard_count` if > 0, else
// $CROSSDYN_SHARD_COUNT). Throws InputError saying what is wrong.
Shard parse_shard(const std::string& spec, int shard_count, const Getenv& getenv);

// The jobs [first, last) of `total` that shard `s` runs: contiguous blocks in
// the suite's order (scenario, model, engine), sizes differing by at most
// one, so that a shard computes only the references of the few scenario x
// model pairs its block touches.
std::pair<std::size_t, std::size_t> shard_range(const Shard& s, std::size_t total);

// One results.json per shard (any order; a document without a shard is
// 1/1) merged into the document of the unsharded run: every shard of one
// count, once each, of the same suite file, models and engines; runs and
// checks concatenated in shard order, references taken from the shards
// that computed them, the summary recounted. `names` label the documents in
// errors. Throws InputError naming the document and what disagrees.
results::Json merge_shards(const std::vector<results::Json>& docs, const std::vector<std::string>& names);

}  // namespace crossdyn::harness

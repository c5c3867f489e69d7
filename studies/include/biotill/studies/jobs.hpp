#pragma once
// Independent simulation jobs run in parallel and cached on disk (docs/studies.md
// "Jobs and caching"). A job is a name (a label) and a parameter map; its
// result is a response map. The cache key is a content hash of the study's
// fingerprint (the virtual test and everything that defines it) and the
// parameter values, so a re-run or an interrupted study computes only the
// jobs whose result files are missing. Results do not depend on the number of
// workers: every job is computed alone (single-threaded) from its own inputs.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace biotill::studies {

using ParamMap = std::map<std::string, double>;     ///< parameter name -> value (actual units)
using ResponseMap = std::map<std::string, double>;  ///< response name -> value (unit in the name)

struct Job {
  std::string name;  ///< label for progress and reports ("pb-03"); not part of the key
  ParamMap params;
};

struct Progress {
  std::size_t done = 0, total = 0;       ///< jobs of this batch finished (computed or cached) / in it
  std::size_t computed = 0, cached = 0;  ///< of `done`
  std::size_t failed = 0;                ///< of `done`: threw (the batch stops starting jobs)
  std::size_t skipped = 0;               ///< not started after a failure (stop_on_failure)
  std::size_t other_build = 0;           ///< cached results of another build, computed again
  double elapsed_s = 0;                  ///< wall time since the batch started
  double rate_per_s = 0;                 ///< computed jobs per second of wall time (0 before the first)
  double eta_s = -1;                     ///< estimated wall time left, s (-1: unknown yet)
  std::string last;                      ///< name of the job that just finished
};

/// An expensive set-up that jobs share (chisel: the prepared bed, which only
/// the soil parameters change). Used only to order the work, never for the
/// results: the first job of a key that is not ready builds it, so those
/// jobs are the long ones and run first (longest first), and a worker takes
/// a job whose set-up another worker is still building only when nothing
/// else is left (it would wait for it).
struct SharedSetup {
  std::function<std::string(const ParamMap&)> key;  ///< "" = none
  std::function<bool(const std::string&)> ready;    ///< built already (memory or disk); may be empty
};

struct RunnerOptions {
  int workers = 1;                      ///< worker threads (>= 1)
  std::filesystem::path cache_dir;      ///< empty: no disk cache
  std::function<void(const Progress&)> progress;  ///< called after each job (from worker threads, serialised)
  SharedSetup setup;                    ///< optional; see SharedSetup
  /// After the first failed job no further job is started (the running ones
  /// finish and are cached); off: every job runs.
  bool stop_on_failure = true;
  /// Reuse cached results that another build of biotill computed (by default
  /// they are computed again: the code that made them may differ).
  bool reuse_other_builds = false;
};

struct RunnerStats {
  std::size_t computed = 0, cached = 0;  ///< over every run() of this runner
  std::size_t other_build = 0;           ///< cached results of another build computed again
  double compute_seconds = 0;            ///< summed wall time of the computed jobs
};

using JobFunction = std::function<ResponseMap(const ParamMap&)>;

/// The canonical text hashed into a job's key: "biotill-job v1", the
/// fingerprint, then "name=%.17g" lines of the parameters.
std::string job_key_text(const std::string& fingerprint, const ParamMap& params);
/// Hex FNV-1a-64 of job_key_text (the cache file is job-<key>.json).
std::string job_key(const std::string& fingerprint, const ParamMap& params);

class JobRunner {
 public:
  /// `fingerprint`: everything besides the parameters that defines a result
  /// (test name, preset, bin, engine version ...). `fn` must be thread-safe.
  JobRunner(std::string fingerprint, JobFunction fn, RunnerOptions opt = {});

  /// Runs the jobs (duplicates by key are computed once) and returns their
  /// responses in job order. After a job throws no new job is started
  /// (stop_on_failure; off: the others all run); once the running ones have
  /// finished, the error of the first failed job (in job order) is rethrown,
  /// with the finished ones cached. Cached results are read
  /// first; the rest run in schedule() order.
  std::vector<ResponseMap> run(const std::vector<Job>& jobs);

  /// Order in which the jobs (indices into `jobs`, all to be computed) are
  /// started: first the jobs that build a shared set-up (SharedSetup: the
  /// first of each key that is not ready), then the others, each group in
  /// job order. Without a SharedSetup: job order.
  std::vector<std::size_t> schedule(const std::vector<Job>& jobs) const;

  /// The canonical text hashed into the key: fingerprint + "name=%.17g" lines.
  std::string key_text(const ParamMap& params) const;
  /// Hex FNV-1a-64 of key_text.
  std::string key(const ParamMap& params) const;
  /// The cache file of a job (empty path without a cache).
  std::filesystem::path cache_file(const ParamMap& params) const;

  const RunnerStats& stats() const { return stats_; }
  const RunnerOptions& options() const { return opt_; }

 private:
  struct Plan {
    std::vector<std::size_t> order;  ///< indices, start order
    std::vector<std::string> keys;   ///< shared set-up key per job ("" none)
    std::vector<bool> builds;        ///< the job builds its set-up
  };
  Plan plan(const std::vector<Job>& jobs) const;
  enum class Lookup { hit, miss, other_build };  ///< other_build: a cached result of another build
  Lookup load(const ParamMap& params, ResponseMap& out) const;
  void store(const Job& job, const ResponseMap& r, double seconds) const;
  std::string fingerprint_;
  JobFunction fn_;
  RunnerOptions opt_;
  RunnerStats stats_;
};

}  // namespace biotill::studies

#pragma once
// The engine that runs a study's rotary-tillage jobs (docs/studies.md
// "Engines"): the bundled solver (tillage/rotary.hpp) or LIGGGHTS 3.8 under
// mpirun (tillage/rotary_liggghts.hpp), giving the same RotaryResult means.
// The engine is part of every job's fingerprint, so a cached result of one
// engine is never read for the other.
#include <filesystem>
#include <string>

#include "biotill/tillage/rotary.hpp"

namespace biotill::studies {

struct StudyEngine {
  std::string name = "bundled";  ///< bundled or liggghts
  int np = 1;                    ///< LIGGGHTS MPI processes per job
  /// LIGGGHTS: job k runs in case_dir/job-<key>/ (key = the job's cache key,
  /// so concurrent jobs never share a folder); empty: a folder per process
  /// under the system's temporary directory.
  std::filesystem::path case_dir;
  bool liggghts() const { return name == "liggghts"; }
};

/// InputError naming `what` (the option or deck key) and the value for an
/// engine other than bundled/liggghts, np < 1, or np != 1 with bundled.
void check_engine(const StudyEngine& e, const std::string& what_engine, const std::string& what_np);

/// Text appended to a test's fingerprint: "" for the bundled engine (its
/// keys stay what they were), " engine=liggghts-3.8" for LIGGGHTS. np is not
/// in it: like the worker count it only changes how a job is computed.
std::string engine_fingerprint(const StudyEngine& e);

/// Parallel jobs for `workers` asked: with LIGGGHTS each job takes np cores,
/// so workers x np is kept within `cores` by running fewer jobs at once
/// (at least one). `note` (may be null) gets a line saying what was
/// reduced, or that np alone exceeds the cores (mpirun --oversubscribe);
/// empty when nothing is.
int engine_workers(const StudyEngine& e, int workers, unsigned cores, std::string* note);

/// IoError naming the missing program when the engine is liggghts and
/// `liggghts` (or, for np > 1, `mpirun`) is not on PATH: a study checks it
/// before its first job instead of failing every job.
void check_engine_installed(const StudyEngine& e);

/// One rotary job: run_rotary, or run_rotary_liggghts into the job's case
/// folder (job_key: the job's cache key).
tillage::RotaryResult run_rotary_job(const StudyEngine& e, const tillage::SoilBed& bed, const tillage::RotarySpec& rs,
                                     const std::string& job_key);

}  // namespace biotill::studies

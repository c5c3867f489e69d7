// Engine of a study's rotary jobs (engine.hpp).
#include "biotill/studies/engine.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "biotill/common/error.hpp"
#include "biotill/dem/liggghts_run.hpp"
#include "biotill/tillage/rotary_liggghts.hpp"

namespace biotill::studies {

void check_engine(const StudyEngine& e, const std::string& what_engine, const std::string& what_np) {
  if (e.name != "bundled" && e.name != "liggghts")
    throw InputError(fmt::format("{} '{}' is not an engine (valid: bundled, liggghts)", what_engine, e.name));
  if (e.np < 1) throw InputError(fmt::format("{} = {}: must be >= 1", what_np, e.np));
  if (!e.liggghts() && e.np != 1)
    throw InputError(fmt::format("{} = {} applies to the liggghts engine ({} liggghts)", what_np, e.np, what_engine));
}

std::string engine_fingerprint(const StudyEngine& e) { return e.liggghts() ? " engine=liggghts-3.8" : ""; }

int engine_workers(const StudyEngine& e, int workers, unsigned cores, std::string* note) {
  if (note) note->clear();
  if (!e.liggghts()) return workers;
  const unsigned c = std::max(1u, cores);
  if (unsigned(e.np) > c) {
    if (note)
      *note = fmt::format("np = {} is more than the {} cores: one LIGGGHTS job at a time, oversubscribed "
                          "(mpirun --oversubscribe)",
                          e.np, c);
    return 1;
  }
  const int fit = std::max(1, int(c / unsigned(e.np)));
  if (workers <= fit) return workers;
  if (note)
    *note = fmt::format("{} workers x np {} = {} LIGGGHTS processes on {} cores: running {} job(s) at a time", workers,
                        e.np, workers * e.np, c, fit);
  return fit;
}

void check_engine_installed(const StudyEngine& e) {
  if (!e.liggghts()) return;
  for (const char* exe : {"liggghts", "mpirun"}) {
    if (std::string(exe) == "mpirun" && e.np == 1) continue;
    if (!dem::liggghts_available(exe))
      throw IoError(fmt::format("cannot run LIGGGHTS: '{}' is not on PATH (Debian: apt-get install liggghts "
                                "openmpi-bin)",
                                exe));
  }
}

tillage::RotaryResult run_rotary_job(const StudyEngine& e, const tillage::SoilBed& bed, const tillage::RotarySpec& rs,
                                     const std::string& job_key) {
  if (!e.liggghts()) return tillage::run_rotary(bed, rs);
  const std::filesystem::path root =
      e.case_dir.empty() ? std::filesystem::temp_directory_path() / fmt::format("biotill-liggghts-{}", ::getpid())
                         : e.case_dir;
  tillage::RotaryLiggghtsOptions lo;
  lo.np = e.np;
  return tillage::run_rotary_liggghts(bed, rs, root / ("job-" + job_key), lo);
}

}  // namespace biotill::studies

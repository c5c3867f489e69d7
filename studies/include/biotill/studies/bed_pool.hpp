#pragma once
// Prepared beds shared between concurrent jobs: one preparation per bed key,
// on disk in `dir` when it is not empty (tillage/soil_bin.hpp cache).
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

class BedPool {
 public:
  /// progress: bed preparation progress for specs without their own (may be
  /// called from several worker threads at once).
  /// reuse_other_builds: take beds another build cached (tillage::BinSpec).
  explicit BedPool(std::filesystem::path dir, std::function<void(const tillage::BedProgress&)> progress = {},
                   bool reuse_other_builds = false)
      : dir_(std::move(dir)), progress_(std::move(progress)), reuse_(reuse_other_builds) {}
  /// The bed of `spec`, prepared once; a failed preparation is not retried:
  /// later calls rethrow its error.
  tillage::SoilBed get(const tillage::BinSpec& spec);
  /// Prepared (in memory) or in the disk cache: a job on it costs only its run.
  bool ready(const std::string& key);

 private:
  std::filesystem::path dir_;
  std::function<void(const tillage::BedProgress&)> progress_;
  bool reuse_ = false;
  std::mutex mu_;
  std::map<std::string, std::shared_future<tillage::SoilBed>> beds_;
};

}  // namespace biotill::studies

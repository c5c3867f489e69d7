#include "biotill/studies/bed_pool.hpp"

#include <chrono>

namespace biotill::studies {

tillage::SoilBed BedPool::get(const tillage::BinSpec& spec) {
  const std::string key = tillage::bed_key(spec);
  std::shared_future<tillage::SoilBed> f;
  std::promise<tillage::SoilBed> mine;
  bool owner = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = beds_.find(key);
    if (it == beds_.end()) {
      f = mine.get_future().share();
      beds_.emplace(key, f);
      owner = true;
    } else {
      f = it->second;
    }
  }
  if (owner) {
    try {
      tillage::BinSpec s = spec;
      if (!s.progress) s.progress = progress_;
      s.reuse_other_builds = s.reuse_other_builds || reuse_;
      mine.set_value(tillage::prepare_bed(s, dir_));
    } catch (...) {
      // Kept: preparation is deterministic, so every later job of this bed
      // gets the same error at once instead of preparing it again.
      mine.set_exception(std::current_exception());
    }
  }
  return f.get();
}

bool BedPool::ready(const std::string& key) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = beds_.find(key);
    if (it != beds_.end()) return it->second.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  }
  return !dir_.empty() && std::filesystem::exists(dir_ / ("bed-" + key + ".bin"));  // prepare_bed's file name
}

}  // namespace biotill::studies

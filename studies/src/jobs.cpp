// Job runner: a shared queue served by worker threads, results by job index
// (so the order of completion never matters), one JSON file per result named
// by the content hash, written atomically (temp + rename).
#include "biotill/studies/jobs.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

JobRunner::JobRunner(std::string fingerprint, JobFunction fn, RunnerOptions opt)
    : fingerprint_(std::move(fingerprint)), fn_(std::move(fn)), opt_(std::move(opt)) {
  if (opt_.workers < 1) throw InputError(fmt::format("workers = {}: must be >= 1", opt_.workers));
  if (!fn_) throw std::logic_error("JobRunner without a job function");
}

std::string job_key_text(const std::string& fingerprint, const ParamMap& params) {
  std::string s = "biotill-job v1\n" + fingerprint + "\n";
  for (const auto& [k, v] : params) s += fmt::format("{}={:.17g}\n", k, v);
  return s;
}

std::string job_key(const std::string& fingerprint, const ParamMap& params) {
  return fmt::format("{:016x}", tillage::detail::fnv1a(job_key_text(fingerprint, params)));
}

std::string JobRunner::key_text(const ParamMap& params) const { return job_key_text(fingerprint_, params); }

std::string JobRunner::key(const ParamMap& params) const { return job_key(fingerprint_, params); }

fs::path JobRunner::cache_file(const ParamMap& params) const {
  return opt_.cache_dir.empty() ? fs::path{} : opt_.cache_dir / ("job-" + key(params) + ".json");
}

JobRunner::Lookup JobRunner::load(const ParamMap& params, ResponseMap& out) const {
  const fs::path f = cache_file(params);
  if (f.empty() || !fs::exists(f)) return Lookup::miss;
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  // A corrupt, foreign or colliding file is ignored and recomputed.
  const auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("key_text", std::string{}) != key_text(params) ||
      !j.contains("responses") || !j["responses"].is_object())
    return Lookup::miss;
  // Another build's result is computed again unless asked for.
  if (j.value("build", std::string{}) != build_id() && !opt_.reuse_other_builds) return Lookup::other_build;
  out.clear();
  for (const auto& [k, v] : j["responses"].items()) {
    if (!v.is_number()) return Lookup::miss;
    out[k] = v.get<double>();
  }
  return Lookup::hit;
}

void JobRunner::store(const Job& job, const ResponseMap& r, double seconds) const {
  const fs::path f = cache_file(job.params);
  if (f.empty()) return;
  nlohmann::json j;
  j["key_text"] = key_text(job.params);
  j["build"] = build_id();
  j["name"] = job.name;
  j["params"] = job.params;
  nlohmann::json resp = nlohmann::json::object();
  for (const auto& [k, v] : r) {
    if (!std::isfinite(v)) throw NumericalError(fmt::format("job {}: response {} is not finite", job.name, k));
    resp[k] = v;
  }
  j["responses"] = resp;
  j["seconds"] = seconds;
  write_file_atomic(f, j.dump(1) + "\n");
}

JobRunner::Plan JobRunner::plan(const std::vector<Job>& jobs) const {
  Plan p;
  p.keys.resize(jobs.size());
  p.builds.assign(jobs.size(), false);
  std::vector<std::size_t> others;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (opt_.setup.key) {
      try {
        p.keys[i] = opt_.setup.key(jobs[i].params);
      } catch (...) {
        p.keys[i].clear();  // the job itself raises the error
      }
    }
    const std::string& k = p.keys[i];
    p.builds[i] = !k.empty() && seen.insert(k).second && !(opt_.setup.ready && opt_.setup.ready(k));
    (p.builds[i] ? p.order : others).push_back(i);
  }
  p.order.insert(p.order.end(), others.begin(), others.end());
  return p;
}

std::vector<std::size_t> JobRunner::schedule(const std::vector<Job>& jobs) const { return plan(jobs).order; }

std::vector<ResponseMap> JobRunner::run(const std::vector<Job>& jobs) {
  // Unique keys: the first job with a key computes it, the others copy.
  std::vector<std::size_t> owner(jobs.size());
  std::map<std::string, std::size_t> first;
  std::vector<std::size_t> unique;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto [it, fresh] = first.emplace(key_text(jobs[i].params), i);
    owner[i] = it->second;
    if (fresh) unique.push_back(i);
  }
  std::vector<ResponseMap> result(jobs.size());
  std::vector<std::exception_ptr> error(jobs.size());
  Progress pr;
  pr.total = unique.size();
  const auto t0 = Clock::now();
  std::mutex mu;
  enum Kind { computed, cached, failed };
  auto report = [&](const Job& job, Kind kind, double seconds) {
    std::lock_guard<std::mutex> lock(mu);
    ++pr.done;
    if (kind == cached) ++pr.cached, ++stats_.cached;
    if (kind == computed) ++pr.computed, ++stats_.computed, stats_.compute_seconds += seconds;
    if (kind == failed) ++pr.failed;
    pr.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    pr.rate_per_s = pr.computed > 0 && pr.elapsed_s > 0 ? pr.computed / pr.elapsed_s : 0;
    pr.eta_s = pr.rate_per_s > 0 ? (pr.total - pr.done) / pr.rate_per_s : (pr.done == pr.total ? 0 : -1);
    pr.last = job.name;
    if (opt_.progress) opt_.progress(pr);
  };
  // Cached results first (cheap), so that only the jobs to compute are scheduled.
  std::vector<std::size_t> todo;
  std::vector<Job> todo_jobs;
  for (const std::size_t i : unique) {
    ResponseMap r;
    const Lookup found = load(jobs[i].params, r);
    if (found == Lookup::hit) {
      result[i] = std::move(r);
      report(jobs[i], cached, 0);
    } else {
      pr.other_build += found == Lookup::other_build;
      todo.push_back(i);
      todo_jobs.push_back(jobs[i]);
    }
  }
  stats_.other_build += pr.other_build;
  const Plan p = plan(todo_jobs);
  std::vector<std::size_t> queue = p.order;  // positions in todo
  std::set<std::string> building;            // shared set-ups being built by a running job
  std::mutex qmu;
  // The first queued job whose set-up is not being built by another worker;
  // the first one when every job left waits for one.
  bool stopped = false;  // a job failed and stop_on_failure: start no more
  auto take = [&](std::size_t& q) {
    std::lock_guard<std::mutex> lock(qmu);
    if (queue.empty()) return false;
    if (stopped) {
      std::lock_guard<std::mutex> l2(mu);
      pr.skipped = queue.size();
      queue.clear();
      if (pr.skipped > 0 && opt_.progress) opt_.progress(pr);
      return false;
    }
    auto it = std::find_if(queue.begin(), queue.end(),
                           [&](std::size_t c) { return p.keys[c].empty() || !building.count(p.keys[c]); });
    if (it == queue.end()) it = queue.begin();
    q = *it;
    queue.erase(it);
    if (p.builds[q]) building.insert(p.keys[q]);
    return true;
  };
  auto worker = [&]() {
    std::size_t q = 0;
    while (take(q)) {
      const std::size_t i = todo[q];
      const Job& job = jobs[i];
      try {
        const auto s0 = Clock::now();
        ResponseMap r = fn_(job.params);
        const double sec = std::chrono::duration<double>(Clock::now() - s0).count();
        store(job, r, sec);
        result[i] = std::move(r);
        report(job, computed, sec);
      } catch (...) {
        error[i] = std::current_exception();
        if (opt_.stop_on_failure) {
          std::lock_guard<std::mutex> lock(qmu);
          stopped = true;
        }
        report(job, failed, 0);
      }
      if (p.builds[q]) {
        std::lock_guard<std::mutex> lock(qmu);
        building.erase(p.keys[q]);
      }
    }
  };
  const int n = std::max(1, std::min<int>(opt_.workers, static_cast<int>(todo.size())));
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < n; ++w) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (error[owner[i]]) std::rethrow_exception(error[owner[i]]);
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (owner[i] != i) result[i] = result[owner[i]];
  return result;
}

}  // namespace biotill::studies

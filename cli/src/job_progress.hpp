#pragma once
// Progress lines of cached parallel job batches (calibrate, diagnose) on stderr.
#include <string>

#include "biotill/studies/jobs.hpp"

namespace biotill::cli {

/// "12 s", "3.5 min", "1.2 h" ("?" for a negative, unknown time).
std::string duration_text(double seconds);

/// Prints "done/total jobs (computed, cached), rate, ETA [last]" through
/// info(); quiet for instant jobs (every 10th while under 2 s).
void print_job_progress(const studies::Progress& p);

}  // namespace biotill::cli

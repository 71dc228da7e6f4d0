#pragma once
// A recorded experiment to fit a model to (docs/identification.md): at the control rate, the valve
// voltage u held over [t_k, t_k+1) and what the sensors read at t_k. From an LCM log of a run (a
// rig's or nhms's: the sensor and controller-state messages, u being what the valve was sent) or
// from a CSV with the columns t,u,y,p_a,p_b (s, V, m, Pa, Pa).

#include <string>
#include <vector>

#include "nhms/experiment/trace.h"

namespace nhms {

struct Record {
  std::string source;
  double period_s = 0;  // the samples' spacing
  std::vector<double> t, u, y, p_a, p_b;
  std::size_t size() const { return t.size(); }
};

// By the file's content: an LCM log (its first run on the default channels), else a CSV.
// InputError naming the file (and the line, for a CSV) for a missing column, a value that is not
// finite, fewer than 10 samples, or samples not evenly spaced (a log with lost periods).
Record ReadRecord(const std::string& path);

// A closed-loop run's record: each sample's measurement and the controller state's u (what the
// valve was sent). InputError as ReadRecord's for too few or unevenly spaced samples.
Record RecordFromTrace(const RunTrace& trace, const std::string& source);

// The samples with t in [from, to) (s), times kept. InputError if fewer than 10 remain.
Record Window(const Record& record, double from_s, double to_s);

}  // namespace nhms

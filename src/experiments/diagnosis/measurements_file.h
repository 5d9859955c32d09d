#pragma once
// The bench measurements a gap diagnosis reads (issue #6): a YAML file of test conditions, each with its
// runs (bench groups). The format, every key:
//
//   conditions:                     # required, a non-empty list
//     - name: speed_0.3             # required, unique among the conditions
//       chain_speed: 0.3            # m/s, required, > 0
//       forward_speed: 0.5          # m/s, optional, > 0
//       fill_level: 400             # potatoes in the seed box, optional, >= 0
//       lot: washed                 # optional: washed | with_soil
//       runs:                       # required, a non-empty list; a run is one bench group, the statistical unit
//         - outlet: [1, 1, 0, 2, 1] # seeds delivered per spoon, in passage order (stage IV), each >= 0
//           stages:                 # optional, per-stage counts (e.g. from a high-speed camera)
//             collecting: [1, 2, 1, 2, 1]     # seeds held after I collecting
//             bridging:   [1, 2, 1, 1, 1]     # after II bridging and clearing
//             carrying:   [-1, 2, 1, 1, 1]    # after III carrying; -1 = not seen for that spoon
//           spacings: [0.21, 0.19]  # m, drop spacings on the ground, optional, each >= 0
//           zone_velocity: {mean: 0.12, sd: 0.03}   # m/s, optional
//         - counts: {missing: 4, single: 155, multiple: 1}   # instead of `outlet`, when only totals are known
//
// Each run has exactly one of `outlet` and `counts`; `stages` needs `outlet`, and each of its lists has one
// entry per spoon of `outlet`. Seeds are only lost after collecting, so for every spoon the observed counts
// never increase from one stage to the next (collecting >= bridging >= carrying >= outlet).
//
// Every error is a SceneError (io/scene_error.h) naming the file, the line, the key path and what was
// expected, e.g.
//   measured.yaml: line 9: conditions[0].runs[1].stages.carrying[3]: spoon 3 holds 2 seeds after III carrying,
//   more than the 1 after II bridging (seeds are only lost after collecting)
#include <string>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct Measurements {
  std::string file;                       // as given
  std::vector<ConditionData> conditions;  // in file order
};

// Reads and checks a measurements file. Throws SceneError (also for a file that cannot be read).
Measurements read_measurements(const std::string& path);
// The same from text; `file` names it in messages.
Measurements parse_measurements(const std::string& text, const std::string& file);

}  // namespace spudsim

#include "environment/illustrative_airwake.hpp"

namespace bladesail::environment::illustrative {

AirwakeDataSet sample_data_set(const GridLayout& layout, const FlowModel& flow,
                               const std::string& label, const std::vector<std::string>& comments) {
  std::vector<AirwakeRecord> records;
  for (std::size_t s = 0; s < layout.spots.size(); ++s) {
    const Eigen::Vector2d& c = layout.spots[s];
    for (int d = 0; d < 360; d += layout.direction_step_deg) {
      for (double z : layout.heights_m) {
        for (int j = -5; j <= 5; ++j) {
          for (int i = -5; i <= 5; ++i) {
            AirwakeRecord r;
            r.spot = static_cast<int>(s) + 1;
            r.direction_deg = d;
            r.x = c.x() + 2.0 * i;
            r.y = c.y() + 2.0 * j;
            r.z = z;
            r.values = flow({r.x, r.y, r.z}, d);
            for (double& v : r.values) v = round4(v);
            records.push_back(r);
          }
        }
      }
    }
  }
  return build_data_set(records, label, true, true, comments);
}

}  // namespace bladesail::environment::illustrative

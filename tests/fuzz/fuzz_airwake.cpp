// libFuzzer harness: gridded airwake data, CSV (FUZZ_AIRWAKE_CSV) or Tecplot
// ASCII (environment::parse_airwake_csv / parse_airwake_tecplot). An accepted
// data set is sampled at a few points and directions of every spot.
#include <cmath>
#include <cstdlib>

#include "environment/airwake_grid.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bladesail;
  fuzz::expect_input_error_or_success([&] {
    const std::string text = fuzz::text_of(data, size);
#ifdef FUZZ_AIRWAKE_CSV
    const environment::AirwakeDataSet d = environment::parse_airwake_csv(text, "w.csv");
#else
    const environment::AirwakeDataSet d = environment::parse_airwake_tecplot(text, "w.dat");
#endif
    for (int spot : d.spots()) {
      for (double dir : {0.0, 33.3, 359.9}) {
        const std::vector<double> have = d.directions(spot);
        if (have.size() == 1) dir = have.front();
        const environment::AirwakeGrid g = d.for_direction(spot, dir);
        for (double s : {-1e3, 0.0, 0.5, 1e3}) {
          const Eigen::Vector3d p(s, -s, s);
          const auto v = g.sample(p, environment::OutOfGrid::kClamp, d.label);
          (void)v;
        }
      }
    }
  });
  return 0;
}

// Writes the Kalman filter's design for the paper's nominal car at 1 kHz (all six channels,
// and the four without wheel accelerometers) as JSON, for kalman_gain.py to check against
// scipy's Riccati solver: {"designs": [{"a": [[...]], "c", "q", "r", "p", "k"}, ...]}.
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <Eigen/Core>

#include "suspsim/estimation/kalman_design.h"

namespace {

std::string Json(const Eigen::MatrixXd& m) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out += i == 0 ? "[" : ",[";
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      out += fmt::format("{}{:.17g}", j == 0 ? "" : ",", m(i, j));
    out += "]";
  }
  return out + "]";
}

}  // namespace

int main() {
  std::string out = "{\"designs\": [";
  bool first = true;
  for (const bool wheels : {true, false}) {
    suspsim::VehicleSensorConfig sensors;
    sensors.wheel_accelerometers = wheels;
    const suspsim::KalmanDesign k =
        suspsim::DesignKalman(suspsim::HalfCarParams{}, sensors, suspsim::EstimatorConfig{}, 1e-3);
    out += fmt::format("{}{{\"a\": {}, \"c\": {}, \"q\": {}, \"r\": {}, \"p\": {}, \"k\": {}}}",
                       first ? "" : ", ", Json(k.a), Json(k.c), Json(k.q), Json(k.r),
                       Json(k.predicted_covariance), Json(k.gain));
    first = false;
  }
  out += "]}\n";
  std::fputs(out.c_str(), stdout);
  return 0;
}

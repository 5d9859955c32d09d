#include "device/chain_drive.h"

#include <cmath>
#include <stdexcept>

namespace spudsim {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

ChainDrive::ChainDrive(double mean_speed, ChainSpeedModel model, double pitch, int drive_teeth, double phase_teeth)
    : mean_speed_(mean_speed), model_(model), pitch_(pitch), teeth_(drive_teeth), phase_(phase_teeth) {
  if (!(mean_speed > 0.0)) throw std::invalid_argument("chain drive: speed must be > 0 m/s");
  if (!(pitch > 0.0)) throw std::invalid_argument("chain drive: pitch must be > 0 m");
  if (drive_teeth < 3) throw std::invalid_argument("chain drive: the drive sprocket needs at least 3 teeth");
  omega_ = 2.0 * kPi * mean_speed / (drive_teeth * pitch);
  radius_ = pitch / (2.0 * std::sin(kPi / drive_teeth));
  origin_ = 0.0;
  origin_ = chordal_coordinate(0.0);
}

double ChainDrive::chordal_phi(double t, double* whole_teeth) const {
  const double tooth = 2.0 * kPi / teeth_;
  const double theta = omega_ * t + phase_ * tooth;
  *whole_teeth = std::floor(theta / tooth);
  return theta - *whole_teeth * tooth - 0.5 * tooth;  // in [-pi/z, pi/z)
}

double ChainDrive::chordal_coordinate(double t) const {
  double k = 0.0;
  const double phi = chordal_phi(t, &k);
  // The integral of omega R cos(phi) dt over the current tooth, plus a pitch per whole tooth;
  // R sin(pi/z) = p/2 makes it continuous from tooth to tooth.
  return k * pitch_ + radius_ * std::sin(phi) + 0.5 * pitch_ - origin_;
}

double ChainDrive::coordinate(double t) const {
  if (model_ == ChainSpeedModel::kUniform) return mean_speed_ * t;
  return chordal_coordinate(t);
}

double ChainDrive::speed(double t) const {
  if (model_ == ChainSpeedModel::kUniform) return mean_speed_;
  double k = 0.0;
  return omega_ * radius_ * std::cos(chordal_phi(t, &k));
}

}  // namespace spudsim

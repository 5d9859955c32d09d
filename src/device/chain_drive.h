#pragma once
// How far the chain has moved along its path (the chain coordinate of chain_path.h) at time t.
//
// Uniform: s = v t. Chordal (the default, what a roller chain does): the drive sprocket turns at the
// constant rate omega = 2 pi v / (z p), and the chain leaving it is pulled by the tooth whose roller is
// at angle phi in [-pi/z, pi/z) from the span's normal, so the chain speed is omega R cos(phi) (the
// classical polygon or chordal action): it swings between omega R cos(pi/z) and omega R once per
// tooth, a relative variation of 1 - cos(pi/z) (3.4 % for z = 12), and its mean over a tooth is v.
//
// Every link follows this one chain coordinate (an inextensible chain), idlers included. What is left
// out: the rise and fall of the spans' lines (transverse chordal vibration) and the small difference
// between the links engaged on the drive sprocket (which turn uniformly) and the coordinate (which
// pulses): at most R (phi - sin phi) ~ R (pi/z)^3 / 6 of chain, 0.15 mm for z = 12.
#include <string>

namespace spudsim {

enum class ChainSpeedModel { kUniform, kChordal };

class ChainDrive {
 public:
  // mean_speed in m/s (> 0), pitch in m, drive_teeth z >= 3; phase_teeth: where the drive's teeth are
  // at t = 0, as a fraction of one tooth (0: a roller just engaging, slowest chain).
  ChainDrive(double mean_speed, ChainSpeedModel model, double pitch, int drive_teeth, double phase_teeth = 0.0);

  double coordinate(double t) const;  // m of chain moved since t = 0
  double speed(double t) const;       // m/s, d coordinate / dt
  double mean_speed() const { return mean_speed_; }
  ChainSpeedModel model() const { return model_; }
  double drive_rate() const { return omega_; }  // rad/s of the drive sprocket

 private:
  // Chain moved since the tooth phase origin, for the chordal model.
  double chordal_coordinate(double t) const;
  double chordal_phi(double t, double* whole_teeth) const;

  double mean_speed_;
  ChainSpeedModel model_;
  double pitch_;
  int teeth_;
  double phase_;
  double omega_;   // rad/s
  double radius_;  // m, pitch radius of the drive sprocket
  double origin_;  // chordal_coordinate(0), so that coordinate(0) = 0
};

}  // namespace spudsim

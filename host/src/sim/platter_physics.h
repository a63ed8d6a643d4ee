// Physics of the turntable's drive: what the L298N outputs do to the platter. A bipolar stepper
// (two coils, detent torque model, pull-out torque falling with speed, inertia, friction) or a
// DC gear motor (first-order speed response to PWM, quadrature encoder), then the gear pair with
// backlash, the home switch and the index mark. Time is in CPU cycles of the 16 MHz board.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "profile/machine_profile.h"

namespace sim {

constexpr uint32_t kCpuHz = 16000000;

// Numbers of the simulated mechanics that the machine profile does not hold.
struct PlatterParams {
  // Stepper (a 42 × 40 mm NEMA 17 with the platter on a 6:1 gear).
  double holding_torque_nm = 0.40;    // both coils at full current
  double torque_corner_rad_s = 25.0;  // pull-out torque halves at this motor speed (back-EMF)
  double rotor_inertia_kgm2 = 5.7e-6;
  double platter_inertia_kgm2 = 0.012;  // platter and object, about the platter axis
  double viscous_nm_s = 0.005;          // at the motor shaft
  double field_damping_nm_s = 0.04;     // back-EMF damping of motion relative to the stator field
  double coulomb_nm = 0.01;             // bearing and gear friction at the motor shaft
  double coil_tau_s = 0.001;            // coil current rise time (L/R)
  // DC gear motor: output shaft speed at full duty and no load, and its time constant.
  double dc_no_load_rpm = 40.0;
  double dc_tau_s = 0.08;
  double dc_friction_duty = -1;  // duty fraction eaten by friction and load; <0: 0.9 × pwm_min
  // Gears and switches, in platter degrees.
  double backlash_deg = 0.15;
  double home_deg = 0.0;  // platter angle at which the home switch closes
  double home_width_deg = 1.0;
  double index_deg = 0.0;  // the encoder's index mark, once per platter revolution
  double index_width_deg = 0.5;
};

// Faults of the mechanics.
struct MechanicalFaults {
  double lose_step_rate = 0;        // per step: the rotor slips one electrical cycle back
  std::optional<double> stall_deg;  // the platter jams when it reaches this angle (mod 360)...
  double stall_for_s = 1e9;         // ...for this long
  uint64_t seed = 1;
};

class Platter {
 public:
  Platter(const profile::MachineProfile& profile, const PlatterParams& params,
          const MechanicalFaults& faults = {});

  // The L298N inputs IN1..IN4 (bits 0..3) and enables (duty 0..255) from `cycle` on.
  void set_bridge(uint64_t cycle, uint8_t in1_to_in4);
  void set_duty(uint64_t cycle, uint8_t ena, uint8_t enb);
  // Integrates the motion up to `cycle` (never backwards).
  void advance_to(uint64_t cycle);
  uint64_t cycle() const { return cycle_; }

  // True platter angle in degrees, counter-clockwise from above, not wrapped.
  double platter_deg() const { return platter_deg_; }
  // Motor shaft angle in motor steps of the profile's step mode (half steps by default).
  double motor_steps() const;
  // Steps the coil patterns commanded (decoded as the firmware meant them), same unit.
  int64_t commanded_steps() const;
  // Steps the rotor lost: commanded minus where it truly is, whole electrical cycles.
  int64_t lost_steps() const;
  // Steps lost through the lose-steps fault alone.
  int64_t injected_lost_steps() const;
  bool stalled() const { return stall_active_; }
  double motor_speed_rad_s() const { return omega_; }

  bool home_active() const;
  bool index_active() const;
  // Quadrature counts of the DC motor's encoder (0 without one).
  int32_t encoder_count() const;

 private:
  void step(double dt);
  void step_stepper(double dt);
  void step_dc(double dt);
  void apply_gear_and_stall(double t);
  void decode_coils(uint8_t in);
  double half_step_rad() const;

  profile::MachineProfile profile_;
  PlatterParams params_;
  MechanicalFaults faults_;
  std::mt19937_64 rng_;
  double ratio_;      // motor turns per platter turn
  double direction_;  // +1, or -1 when the wiring turns the platter clockwise for + steps

  uint64_t cycle_ = 0;
  uint8_t bridge_ = 0;
  double duty_a_ = 0, duty_b_ = 0;        // commanded 0..1
  double current_a_ = 0, current_b_ = 0;  // coil currents, signed fractions of full
  double theta_ = 0, omega_ = 0;          // motor shaft, rad and rad/s
  double field_smooth_ = 0;  // the commanded angle, low-passed: its lag gives its speed
  double platter_deg_ = 0;
  int phase_ = -1;              // half-step phase 0..7 of the last energised pattern
  int64_t commanded_half_ = 0;  // half steps the coil patterns commanded
  int64_t injected_lost_half_ = 0;
  bool stall_active_ = false, stall_done_ = false;
  double stall_until_s_ = 0;
};

}  // namespace sim

#include "sim/platter_physics.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxDt = 25e-6;  // integration step: far below the rotor's ~30 Hz resonance

// Sign of one L298N bridge's output from its two inputs: +1, -1, or 0 (both equal: brake/off).
int bridge_sign(uint8_t in, int first_bit) {
  const bool a = in & (1u << first_bit), b = in & (1u << (first_bit + 1));
  return a == b ? 0 : (a ? 1 : -1);
}

// Half-step phase 0..7 of the coil signs (A leads B going forward), -1 with both coils off.
int phase_of(int a, int b) {
  static const int table[3][3] = {{5, 4, 3}, {6, -1, 2}, {7, 0, 1}};  // [a+1][b+1]
  return table[a + 1][b + 1];
}

// True within a switch's window around its angle, on every platter turn.
bool in_window(double deg, double centre, double width) {
  return std::abs(std::remainder(deg - centre, 360.0)) <= width / 2;
}

}  // namespace

Platter::Platter(const profile::MachineProfile& profile, const PlatterParams& params,
                 const MechanicalFaults& faults)
    : profile_(profile), params_(params), faults_(faults), rng_(faults.seed) {
  ratio_ = static_cast<double>(profile.gear_platter_teeth) / profile.gear_motor_teeth;
  direction_ = profile.invert_direction ? -1.0 : 1.0;
  if (params_.dc_friction_duty < 0) params_.dc_friction_duty = 0.9 * profile.dc_pwm_min / 255.0;
}

double Platter::half_step_rad() const {
  return 2 * kPi / (2.0 * profile_.steps_per_rev);
}

void Platter::set_bridge(uint64_t cycle, uint8_t in1_to_in4) {
  advance_to(cycle);
  bridge_ = in1_to_in4 & 0x0f;
  if (profile_.motor_type == profile::MotorType::kStepper) decode_coils(bridge_);
}

void Platter::set_duty(uint64_t cycle, uint8_t ena, uint8_t enb) {
  advance_to(cycle);
  duty_a_ = ena / 255.0;
  duty_b_ = enb / 255.0;
}

// Counts the commanded steps from the pattern's phase change; the lose-steps fault slips here.
void Platter::decode_coils(uint8_t in) {
  const int phase = phase_of(bridge_sign(in, 0), bridge_sign(in, 2));
  if (phase < 0) return;
  if (phase_ < 0) {
    commanded_half_ += phase >= 4 ? phase - 8 : phase;  // the rotor snaps to the nearest detent
  } else {
    int delta = (phase - phase_ + 8) % 8;
    if (delta >= 4) delta -= 8;
    commanded_half_ += delta;
    std::bernoulli_distribution lose(faults_.lose_step_rate);
    if (delta != 0 && faults_.lose_step_rate > 0 && lose(rng_)) {
      const int back = delta > 0 ? -8 : 8;  // one electrical cycle: four full steps
      theta_ += back * half_step_rad();
      injected_lost_half_ -= back;
    }
  }
  phase_ = phase;
}

void Platter::advance_to(uint64_t cycle) {
  while (cycle_ < cycle) {
    const uint64_t n = std::min<uint64_t>(cycle - cycle_, static_cast<uint64_t>(kMaxDt * kCpuHz));
    step(static_cast<double>(n) / kCpuHz);
    cycle_ += n;
  }
}

void Platter::step(double dt) {
  if (profile_.motor_type == profile::MotorType::kStepper) {
    step_stepper(dt);
  } else {
    step_dc(dt);
  }
  apply_gear_and_stall(static_cast<double>(cycle_) / kCpuHz + dt);
}

// Two-phase hybrid stepper: torque -i_a sin(Nθ) + i_b cos(Nθ), weakened by back-EMF at speed.
void Platter::step_stepper(double dt) {
  const double k = dt / params_.coil_tau_s;
  const double target_a = bridge_sign(bridge_, 0) * duty_a_,
               target_b = bridge_sign(bridge_, 2) * duty_b_;
  current_a_ += (target_a - current_a_) * std::min(1.0, k);
  current_b_ += (target_b - current_b_) * std::min(1.0, k);
  const double poles = profile_.steps_per_rev / 4.0;
  const double single_coil_nm = params_.holding_torque_nm / std::sqrt(2.0);
  const double falloff = 1.0 / (1.0 + std::abs(omega_) / params_.torque_corner_rad_s);
  const double e = poles * theta_;
  const double motor =
      single_coil_nm * falloff * (-current_a_ * std::sin(e) + current_b_ * std::cos(e));
  const double inertia =
      params_.rotor_inertia_kgm2 + params_.platter_inertia_kgm2 / (ratio_ * ratio_);
  // The field's speed from the commanded angle's lag behind its low-passed copy.
  constexpr double kFieldTau = 0.002;
  const double field = commanded_half_ * half_step_rad();
  field_smooth_ += (field - field_smooth_) * std::min(1.0, dt / kFieldTau);
  const double field_speed = (field - field_smooth_) / kFieldTau;
  const double excitation = std::max(std::abs(current_a_), std::abs(current_b_));
  double drive = motor - params_.viscous_nm_s * omega_ -
                 params_.field_damping_nm_s * excitation * (omega_ - field_speed);
  if (omega_ == 0 && std::abs(drive) <= params_.coulomb_nm) return;  // static friction holds
  drive -= std::copysign(params_.coulomb_nm, omega_ != 0 ? omega_ : drive);
  const double next = omega_ + dt * drive / inertia;
  omega_ =
      (omega_ != 0 && (next > 0) != (omega_ > 0)) ? 0 : next;  // friction stops, never reverses
  theta_ += dt * omega_;
}

// DC gear motor, first order: tau dω/dt = ω_ss - ω, with ω_ss from the duty less friction.
void Platter::step_dc(double dt) {
  const int sign = bridge_sign(bridge_, 0);
  const double no_load = params_.dc_no_load_rpm * 2 * kPi / 60;
  double target = 0, tau = params_.dc_tau_s;
  if (duty_a_ == 0) {
    tau *= 4;  // coasting: only friction slows it
  } else if (sign != 0 && duty_a_ > params_.dc_friction_duty) {
    target = sign * no_load * (duty_a_ - params_.dc_friction_duty);
  }
  omega_ += (target - omega_) * std::min(1.0, dt / tau);
  if (target == 0 && std::abs(omega_) < 1e-3) omega_ = 0;
  theta_ += dt * omega_;
}

// Gear output to platter through the backlash gap; the stall fault holds both still.
void Platter::apply_gear_and_stall(double t) {
  const double gear_deg = direction_ * theta_ / ratio_ * 180 / kPi;
  const double half_gap = params_.backlash_deg / 2;
  const double before = platter_deg_;
  double after = std::clamp(before, gear_deg - half_gap, gear_deg + half_gap);
  if (stall_active_ && t >= stall_until_s_) {
    stall_active_ = false;
    stall_done_ = true;
  }
  if (faults_.stall_deg && !stall_active_ && !stall_done_ && after != before) {
    const double s = *faults_.stall_deg;
    const double k0 = std::floor((before - s) / 360), k1 = std::floor((after - s) / 360);
    if (k0 != k1) {
      stall_active_ = true;
      stall_until_s_ = t + faults_.stall_for_s;
      after = s + 360 * std::max(k0, k1);
    }
  } else if (stall_active_) {
    after = before;
  }
  if (stall_active_) {
    // The jammed platter lets the motor move only inside the gap.
    const double lo = (after - half_gap) * kPi / 180 * ratio_,
                 hi = (after + half_gap) * kPi / 180 * ratio_;
    const double gear = direction_ * theta_;
    if (gear < lo || gear > hi) {
      theta_ = direction_ * std::clamp(gear, lo, hi);
      omega_ = 0;
    }
  }
  platter_deg_ = after;
}

double Platter::motor_steps() const {
  return theta_ / half_step_rad() * profile_.step_mode / 2;
}

int64_t Platter::commanded_steps() const {
  return commanded_half_ * profile_.step_mode / 2;
}

int64_t Platter::lost_steps() const {
  const double behind_half = commanded_half_ - theta_ / half_step_rad();
  return static_cast<int64_t>(std::lround(behind_half / 8)) * 8 * profile_.step_mode / 2;
}

int64_t Platter::injected_lost_steps() const {
  return injected_lost_half_ * profile_.step_mode / 2;
}

bool Platter::home_active() const {
  return in_window(platter_deg_, params_.home_deg, params_.home_width_deg);
}

bool Platter::index_active() const {
  return in_window(platter_deg_, params_.index_deg, params_.index_width_deg);
}

int32_t Platter::encoder_count() const {
  if (profile_.motor_type != profile::MotorType::kDc || profile_.encoder_cpr == 0) return 0;
  const double turns = theta_ / (2 * kPi);
  return static_cast<int32_t>(static_cast<int64_t>(std::floor(turns * profile_.encoder_cpr)));
}

}  // namespace sim

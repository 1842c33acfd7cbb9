#pragma once
// The gain tuner's first guess from the loop model (pole placement), before any simulation.
//
// Gains of the cascade act on accelerations (tau_d = J alpha_d, F_d = m a_d; planar tau = I_yy theta''_d),
// so mass and inertia cancel out of the linear loops, which are chains of integrators:
//   a pair (outer P k_o around inner P k_i around y'' = u):  y/r = k_i k_o / (s^2 + k_i s + k_i k_o);
//     placing its poles at -p and -ratio p:  k_i = p (1 + ratio),  k_o = ratio p / (1 + ratio),
//     and its 63 % time is c(ratio) / p, where c solves (ratio e^-c - e^-ratio c)/(ratio - 1) = e^-1;
//   one P loop k around a first-order inner loop (time constant tau_i) or around the motors:
//     t63 ~= 1/k + tau_i  ->  k = 1 / (tau - tau_i).
// What the model leaves out adds a lag: the motors (tau_M) and the controller's hold (half a period), at
// the innermost loop; an enclosed loop's own time constant around an outer pair. It is subtracted from the
// target: t63 ~= t63_ideal + lag. Saturation and the rest are left to the simulator (sim/tune_search.h).
namespace rotorlab {

// c(ratio) above: the 63 % time of the two-pole loop in units of 1/p (ratio >= 1; 1 is the double pole).
double two_pole_t63_per_pole(double ratio);

struct PairGuess {
  double inner_kp = 0.0, outer_kp = 0.0;
  double slow_pole_rad_s = 0.0, fast_pole_rad_s = 0.0;  // -p and -ratio p
};
// Gains placing the pair's poles so that t63 = tau_s - lag_s (tau_s > lag_s).
PairGuess place_pair(double tau_s, double ratio, double lag_s);

// One P loop around an enclosed first-order lag (tau_s > lag_s).
double place_single(double tau_s, double lag_s);

// The lag the model leaves out at the innermost loop: motor time constant + half the controller period.
double actuator_lag_s(double motor_time_constant_s, double controller_period_s);

}  // namespace rotorlab

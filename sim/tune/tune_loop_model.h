#pragma once
// The gain tuner's first guess from the loop model (pole placement), before any simulation.
//
// Gains of the cascade act on accelerations (tau_d = J alpha_d, F_d = m a_d; planar tau = I_yy theta''_d),
// so mass and inertia cancel out of the linear loops, which are chains of integrators:
//   a pair (outer P k_o around inner P k_i around y'' = u):  y/r = k_i k_o / (s^2 + k_i s + k_i k_o);
//     placing its poles at -p and -ratio p:  k_i = p (1 + ratio),  k_o = ratio p / (1 + ratio),
//     and its 63 % time is c(ratio) / p, where c solves (ratio e^-c - e^-ratio c)/(ratio - 1) = e^-1;
//   one P loop k around an integrator: t63 = 1/k.
// What the ideal loop leaves out is a first-order lag on its innermost input: the motors (tau_M) and the
// controller's hold (half a period) at the innermost loops, the enclosed loop's own time constant around
// an outer one (attitude inside position). With a lag the loop is third (pair) or second (single) order;
// its 63 % time is integrated numerically and the poles (or k) scaled until it is the target. Saturation
// and the rest are left to the simulator (sim/tune/tune_search.h).
namespace rotorlab {

// c(ratio) above: the 63 % time of the two-pole loop in units of 1/p (ratio >= 1; 1 is the double pole).
double two_pole_t63_per_pole(double ratio);

struct PairGuess {
  double inner_kp = 0.0, outer_kp = 0.0;
  double slow_pole_rad_s = 0.0, fast_pole_rad_s = 0.0;  // -p and -ratio p
};
// Gains with the pair's poles at -p and -ratio p (of the loop without the lag), p chosen so that the loop
// with the lag has t63 = tau_s.
PairGuess place_pair(double tau_s, double ratio, double lag_s);

// One P loop y' = lag(k (r - y)): k such that its t63 = tau_s (1/k without a lag; tau_s > lag_s).
double place_single(double tau_s, double lag_s);

// The linear models' 63 % times (numerical, for lag_s > 0): the pair y'' = lag(k_i (k_o (1 - y) - y')),
// and the single loop.
double pair_t63_s(double inner_kp, double outer_kp, double lag_s);
double single_t63_s(double kp, double lag_s);

// The lag the model leaves out at the innermost loop: motor time constant + half the controller period.
double actuator_lag_s(double motor_time_constant_s, double controller_period_s);

}  // namespace rotorlab

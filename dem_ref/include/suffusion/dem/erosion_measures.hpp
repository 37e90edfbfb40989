// What the suffusion test's series give (thesis §3.3.3 and §4.3.9):
//
// Critical hydraulic gradient (§3.3.3): the gradient at t1, the time from which the fines'
// surface velocity (their mean upward velocity near the sieve) stays positive and fines are
// being lost: t1 = the later of the first time with m_e > 0 and the start of the last run of
// positive surface velocities. NaN when no fines were lost or the surface velocity ends
// negative.
//
// Erosion-law constant by inverse analysis (Eq 4.6): lambda_e = n_hat / ((1 - phi)(f_c - f_c_inf) |q_w|),
// n_hat the volume of fines eroded per unit sample volume and time, q_w the superficial
// velocity, f_c_inf replaced by the final fines content (as the thesis does). With
// n_hat(t) = lambda_e X(t) for X = (1 - phi)(f_c - f_c_final)|q_w|, the least-squares fit over the
// rows from the critical time on is lambda_e = sum n_hat X / sum X^2 [1/m]; n_hat from central
// differences of the eroded volume.
#pragma once

#include <vector>

namespace suffusion::dem {

struct ErosionSeries {
  std::vector<double> time_s;
  std::vector<double> gradient;
  std::vector<double> mass_loss_ratio;
  std::vector<double> surface_velocity_m_s;
  std::vector<double> superficial_velocity_m_s;
  std::vector<double> porosity;
  std::vector<double> fines_content;
  std::vector<double> eroded_fines_volume_per_volume;  // eroded fines volume / sample volume
};

double critical_time_s(const ErosionSeries& series);       // NaN: none
double critical_gradient(const ErosionSeries& series);     // i at the critical time
double erosion_constant_1_m(const ErosionSeries& series);  // lambda_e of Eq 4.6; NaN: no erosion

}  // namespace suffusion::dem
